#include "live_order.h"

namespace cli {

LiveOrder::LiveOrder(const fpk::System& s, uint64_t every, uint64_t total_steps)
    : every_(every), total_(total_steps), is_cube_(s.templates.size(), 0), axes_(s.templates.size()) {
  for (size_t t = 0; t < s.templates.size(); ++t) is_cube_[t] = fpk::template_edge_axes(s.templates[t], &axes_[t]);
  for (const fpk::Body& b : s.bodies) cubes_ += is_cube_[b.templ] ? 1 : 0;
}

double LiveOrder::p2(const fpk::System& s) const {
  std::vector<fpk::CubeAxes> cubes;
  cubes.reserve(cubes_);
  for (const fpk::Body& b : s.bodies)
    if (is_cube_[b.templ]) cubes.push_back(fpk::rotate_axes(axes_[b.templ], b.q));
  return fpk::cube_p2(cubes).value;
}

}  // namespace cli
