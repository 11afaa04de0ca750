// The one place a set-up is built: from a plain description (sphere types, templates as asked for, the start,
// the pressure as given) to the System and Params a Simulation starts from. The scene reader and the C ABI both
// fill a SetupDescription and call build_setup, so a scene and the same set-up through the C calls give the same
// bits by construction. Templates are only sized here, from the final n, n_pair overrides and kT: sizes depend on
// all three, which a caller may set in any order.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "math/error.h"
#include "model/params.h"
#include "model/reduced_pressure.h"
#include "model/components.h"
#include "model/system.h"
#include "model/template_spec.h"

namespace fpk {

// Where the bodies start.
struct StartSpec {
  enum class Kind {
    Lattice,  // simple cubic lattice (model/initial_config.h)
    Random,   // random non-overlapping drop (model/random_start.h)
    Given,    // bodies at the caller's centres and orientations
  } kind = Kind::Lattice;
  std::vector<int> counts;          // Lattice, Random: bodies per template, in template order
  double lattice_spacing = 0.0;     // Lattice: 0 = box / cells per side if box is given, else 2 x the largest size
  // Lattice: if > 0, the box side exactly, the spacing box / cells per side. Random: the box side; 0 = the box
  // that holds the bodies' particle volumes at packing_fraction. Given: the box side, must be > 0.
  double box = 0.0;
  double packing_fraction = 0.1;    // Random with no box
  uint64_t attempts_per_body = 1000;  // Random
  bool random_orientations = false;   // Lattice, Random
  std::vector<Body> bodies;           // Given: template, centre (wrapped into the box) and orientation
};

// The pressure as the caller gave it, in internal units.
struct GivenPressure {
  PressureKey key = PressureKey::PStar;
  double value = 0.0;
};

struct SetupDescription {
  std::vector<SphereType> types;
  std::vector<TemplateSpec> templates;
  VolumeConvention volume = VolumeConvention::Hull;  // of cube, shape and computed cluster templates
  // n, n_overrides and kT size the templates, kT and seed draw the start; constant_pressure and pressure are
  // set from `pressure`, everything else is passed through.
  Params params;
  std::optional<GivenPressure> pressure;  // none: constant volume
  StartSpec start;
  // Components with size distributions (model/components.h): their types, templates and counts follow the
  // ones above (start.counts gives only the templates above).
  BlendSpec blend;
};

struct BuiltSetup {
  System system;
  Params params;                        // constant_pressure and pressure set from the description's pressure
  double size_volume_mean = 0.0;        // <s> = sum_k x_k s_k over the bodies placed (NaN if a size is unknown)
  double p_star = 0.0;                  // the reduced pressure, however given; 0 at constant volume
  double lattice_spacing = 0.0;         // the lattice start's spacing; 0 for the other starts
  double start_packing_fraction = 0.0;  // of the lattice or random start; 0 for given bodies
  bool sizes_are_d3 = false;            // s_k = d_k^3 (only free spheres), else the particle volumes
  std::vector<ComponentPlan> components;  // what the blend's components became (empty without a blend)
  // A blend at constant pressure: the box side that its solids would fill at packing fraction 1, which the
  // largest pair's cutoff must stay below half of (minimum image); 0 otherwise.
  double blend_solid_side = 0.0;
  double blend_largest_cutoff = 0.0;
};

// Expands the blend (if any) into types, templates and counts, builds the templates in order (sized by the
// Barker-Henderson diameter of each type's own exponent at kT), sets their size volumes, places the bodies and
// converts the pressure. Throws Error on a set-up it cannot build (a blend at constant pressure whose solids
// could not keep its box above twice the largest cutoff included), RandomStartError (math/error.h) when the
// random start cannot place the bodies.
BuiltSetup build_setup(const SetupDescription& d);

}  // namespace fpk
