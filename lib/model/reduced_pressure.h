// The reduced pressure of SPEC section 3: p* = beta p sum_k x_k s_k, with s_k = d_k^3 for
// sphere-only mixtures and the particle volume once any body has a shape.
#pragma once

#include "model/system.h"

namespace fpk {

// A template counts as a sphere when it is one sphere with no rotational freedom.
bool is_free_sphere(const BodyTemplate& t);

// Sets every template's size_volume by the SPEC rule; d_of_template[k] is the diameter used for a
// sphere template k (ignored for shapes).
void assign_size_volumes(std::vector<BodyTemplate>& templates, const std::vector<double>& d_of_template);

// sum_k x_k s_k over the bodies present, summed per template in template order (the scene parser's
// order, so both give the same bits); NaN if a present template has no size volume.
double mean_size_volume(const System& s);
// The same from the number of bodies of each template.
double mean_size_volume(const std::vector<BodyTemplate>& templates, const std::vector<long long>& counts);

}  // namespace fpk
