// Scene files: a line-oriented "key = value" text format (see docs/scene-format.md for every key).
// Every error is one line that names the file, the line and the key ("FILE:LINE: key 'KEY': what"),
// or the file alone for whole-file problems ("FILE: what"); unknown keys are errors.
// A scene is in reduced units (the default) or in real units (Angstrom, amu, ps, kcal/mol, kelvin);
// either way the System and Params it gives are in internal reduced units (io/units.h), and
// Scene::units says how to turn them back into the file's units.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "io/units.h"
#include "model/components.h"
#include "model/params.h"
#include "model/system.h"

namespace fpk {

struct Scene {
  System system;                 // internal units
  Params params;                 // internal units
  uint64_t steps = 1000;         // steps to run
  uint64_t report_every = 0;     // progress interval; steps / 10 (at least 1) unless given
  double p_star = 0.0;           // reduced pressure at constant pressure (however the pressure was given)
  double size_volume_mean = 0.0; // sum_k x_k s_k used to convert p* <-> beta p (internal length^3)
  std::string size_convention;   // "d^3" (sphere-only mixtures) or "particle volume"
  UnitSystem units;              // the file's unit system and its to-file-unit factors
  std::string pressure_key;      // "p_star", "beta_p" or "pressure": how the file gave the pressure; "" if none
  double lattice_spacing = 0.0;  // spacing of the initial simple cubic lattice (internal length); 0: random start
  bool random_orientations = false;
  std::string start = "lattice";  // "lattice" or "random" (model/random_start.h)
  double start_packing_fraction = 0.0;  // packing fraction of the start, either kind
  std::vector<ComponentPlan> components;  // what each 'component' line became (model/components.h)
  SizeSampling sampling;                  // how the components were sampled (the tails asked)
  double blend_solid_side = 0.0;          // with components at constant pressure: BuiltSetup's
  double blend_largest_cutoff = 0.0;
};

// Throws fpk::Error with a one-line message; name is used as FILE in messages.
Scene parse_scene(const std::string& text, const std::string& name);
// As parse_scene; throws fpk::IoError if the file cannot be read.
Scene load_scene_file(const std::string& path);

}  // namespace fpk
