// The reduced pressure of SPEC section 3: p* = beta p sum_k x_k s_k, with s_k = d_k^3 for
// sphere-only mixtures and the particle volume once any body has a shape.
#pragma once

#include "model/system.h"

namespace fpk {

// A template counts as a sphere when it is one sphere with no rotational freedom.
bool is_free_sphere(const BodyTemplate& t);
// Whether every template is a free sphere: then s_k = d_k^3, else s_k is the particle volume.
bool only_free_spheres(const std::vector<BodyTemplate>& templates);

// Sets every template's size_volume by the SPEC rule; d_of_template[k] is the diameter used for a
// sphere template k (ignored for shapes).
void assign_size_volumes(std::vector<BodyTemplate>& templates, const std::vector<double>& d_of_template);

// sum_k x_k s_k over the bodies present, summed per template in template order (the scene parser's
// order, so both give the same bits); NaN if a present template has no size volume.
double mean_size_volume(const System& s);
// The same from the number of bodies of each template.
double mean_size_volume(const std::vector<BodyTemplate>& templates, const std::vector<long long>& counts);

// The three ways a pressure is given: the reduced p*, beta p (1 / length^3) or p itself (energy / length^3).
enum class PressureKey { PStar, BetaP, Pressure };

struct PressureValues {
  double p_star = 0.0;
  double beta_p = 0.0;
  double pressure = 0.0;  // p = beta p kT, what the barostat holds
};

// The pressure given as `value` under `key`, in all three conventions, with <s> = size_volume_mean. The given one
// is kept exactly; the others follow from it, each by one multiplication or division in a fixed order
// (p* -> beta p = p* / <s> -> p = beta p kT; beta p -> p* = beta p <s>, p = beta p kT; p -> beta p = p / kT ->
// p* = beta p <s>), so every caller that converts gets the same bits.
PressureValues convert_pressure(PressureKey key, double value, double size_volume_mean, double kT);

}  // namespace fpk
