// The parameter of `fillerpack sweep`: how one value of it turns the sweep's scene into the scene of one
// point. Every point is a scene file of its own (written next to its outputs), so a point can be rerun or
// inspected with `fillerpack run` / `check` alone, and the scene parser checks every value as it would any
// scene's.
//
// Parameters (NAME of --param):
//   p_star            the reduced pressure; replaces whichever of p_star, beta_p, pressure the scene gives.
//                     The physical pressure follows from p* with the size volumes of SPEC section 3 of each
//                     point's own templates (so at fixed p* it changes with d/l).
//   d/l[:TYPE]        the diameter ratio d/l of free spheres of sphere type TYPE to the scene's one cube
//                     template: TYPE's sigma is scaled so that its BH diameter is value x l. TYPE defaults to
//                     the type of the scene's only 'body = sphere' line; it may not be part of a shaped body.
//   size_ratio:A:B    d_A / d_B of sphere types A and B (BH diameters): A's sigma is scaled.
//   x:K               the mole fraction of body line K (1 = the first body line); the other lines keep their
//                     proportions. A scene with counts is turned into mole fractions of their total.
//   count:K           the count of body line K (the scene must give counts).
//   KEY               any other single-valued scene key (kT, dt, seed, tau_p, start_packing_fraction, ...):
//                     set to the value.
#pragma once

#include <string>

namespace cli {

// The unit of a parameter's values for the sweep table's header: "1" for the dimensionless ones,
// "bodies" for a count, "scene units" for a scene key.
std::string sweep_param_unit(const std::string& param);

// Throws UsageError if the parameter name is not one of the forms above.
void check_sweep_param(const std::string& param);

// The scene text of one point: text (the sweep's scene, read from scene_path) with param set to value.
// A first comment line says what was set. Relative cluster files are made absolute, because the point's
// scene lives in another directory. steps > 0 sets the scene's 'steps' too. Throws fpk::Error naming the
// parameter and the value.
std::string point_scene_text(const std::string& text, const std::string& scene_path, const std::string& param,
                             const std::string& value, long long steps = -1);

}  // namespace cli
