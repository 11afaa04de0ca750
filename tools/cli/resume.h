// Continuing a run from its checkpoint.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/scene_file.h"
#include "sim/simulation.h"

namespace cli {

// Loads the checkpoint and makes sure it was written from this scene: a
// checkpoint of another scene would continue the wrong system without a word.
std::unique_ptr<fpk::Simulation> load_checkpoint_for(const std::string& checkpoint, const fpk::Scene& scene,
                                                     const std::string& scene_path, int threads);

// The start of `run --initial-state`: the checkpoint's bodies (positions, orientations, momenta), box and
// eta, with the scene's sphere types and templates, at step 0. The checkpoint must hold the same bodies
// (count and template of each, spheres per template); its dt, integrator, seed and pressure may differ, which
// is the point: an equilibrated state continued under other settings.
fpk::System initial_state_for(const std::string& checkpoint, const fpk::Scene& scene, const std::string& scene_path);

// The command line that resumes a run: the same arguments plus --resume, quoted for a POSIX shell.
std::string resume_command(const std::vector<std::string>& args);

}  // namespace cli
