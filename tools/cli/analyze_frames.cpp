#include "analyze_frames.h"

#include <algorithm>
#include <cmath>

#include "math/error.h"

namespace cli {

FrameSource::FrameSource(const std::string& path, const fpk::System& scene, const std::string& scene_path,
                         const std::vector<bool>& is_cube)
    : path_(path), scene_path_(scene_path), reader_(path), species_(fpk::template_species(scene)),
      is_cube_(is_cube) {}

bool FrameSource::next(Frame& f) {
  fpk::XyzFrame x;
  try {
    if (!reader_.next(x)) return false;
  } catch (const fpk::Error& e) {
    throw fpk::Error(std::string(e.what()) + " (frame " + std::to_string(index_) + ")");
  }
  f.index = index_++;
  f.step = x.step;
  f.time = x.time;
  f.box = x.box;
  if (!(x.box > 0.0) || !std::isfinite(x.box)) fail(f, "no positive box side (Lattice=)");
  const size_t n = x.size();
  if (n == 0) fail(f, "no bodies");
  const int nt = static_cast<int>(species_.size());
  f.templ.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!x.templ.empty()) {
      const int k = x.templ[i];
      if (k < 0 || k >= nt)
        fail(f, "body " + std::to_string(i) + ": template index " + std::to_string(k) + " is out of range (the scene '" +
                    scene_path_ + "' has " + std::to_string(nt) + " template(s))");
      if (!x.species.empty() && x.species[i] != species_[k])
        fail(f, "body " + std::to_string(i) + ": species '" + x.species[i] + "' but template " + std::to_string(k) +
                    " of the scene '" + scene_path_ + "' is '" + species_[k] + "' (is it this run's scene?)");
      f.templ[i] = k;
    } else {
      const std::string s = x.species.empty() ? std::string() : x.species[i];
      const auto it = std::find(species_.begin(), species_.end(), s);
      if (it == species_.end())
        fail(f, "body " + std::to_string(i) + ": species '" + s + "' is no template of the scene '" + scene_path_ +
                    "' and the frame has no template column (a sphere trajectory? analyze the body trajectory)");
      f.templ[i] = static_cast<int>(it - species_.begin());
    }
  }
  f.pos = x.pos;
  f.q.clear();
  if (!x.orientation.empty()) {
    f.q.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const double len = fpk::norm(x.orientation[i]);
      if (!(len > 0.5 && len < 2.0)) fail(f, "body " + std::to_string(i) + ": orientation is not a unit quaternion");
      f.q.push_back(fpk::normalized(x.orientation[i]));
    }
  }
  std::vector<size_t> count(species_.size(), 0);
  for (int k : f.templ) ++count[k];
  for (size_t k = 0; k < count.size(); ++k)
    if (count[k] > 0 && is_cube_[k] && f.q.empty())
      fail(f, "no orientation column, needed for the cubes' order parameters");
  if (f.index == 0) composition_ = count;
  else if (count != composition_) fail(f, "the composition (bodies per template) differs from frame 0's");
  return true;
}

void FrameSource::fail(const Frame& f, const std::string& what) const {
  throw fpk::Error("trajectory '" + path_ + "': frame " + std::to_string(f.index) + " (step " +
                   std::to_string(f.step) + "): " + what);
}

}  // namespace cli
