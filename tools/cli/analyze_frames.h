// The frames of a saved body trajectory (`run`'s extended XYZ, io/trajectory_xyz.h), each checked against the
// scene it came from, for `fillerpack analyze`.
#pragma once

#include <string>
#include <vector>

#include "io/trajectory_xyz.h"
#include "math/quat.h"
#include "math/vec3.h"
#include "model/system.h"

namespace cli {

// One body frame, checked against the scene.
struct Frame {
  size_t index = 0;  // 0-based position in the file
  uint64_t step = 0;
  double time = 0.0, box = 0.0;  // file units
  std::vector<fpk::Vec3> pos;    // file units
  std::vector<fpk::Quat> q;      // unit, body -> space; empty when the file has none
  std::vector<int> templ;
};

// Reads frames of a body trajectory and checks each against the scene: a positive box, template indices
// in range, species that match the scene's templates, orientations where there are cubes, and the same
// composition in every frame. Every error names the file and the frame.
// Reads frames of a body trajectory and checks each against the scene: a positive box, template indices
// in range, species that match the scene's templates, orientations where there are cubes, and the same
// composition in every frame. Every error names the file and the frame.
class FrameSource {
 public:
  FrameSource(const std::string& path, const fpk::System& scene, const std::string& scene_path,
              const std::vector<bool>& is_cube);

  // The next frame into f; false at the end of the file. Throws fpk::Error naming the file and the frame.
  bool next(Frame& f);
  // Bodies per template, as frame 0 has them (every later frame is checked against it).
  const std::vector<size_t>& composition() const { return composition_; }
  [[noreturn]] void fail(const Frame& f, const std::string& what) const;

 private:
  std::string path_, scene_path_;
  fpk::XyzReader reader_;
  std::vector<std::string> species_;
  std::vector<bool> is_cube_;
  std::vector<size_t> composition_;
  size_t index_ = 0;
};

}  // namespace cli
