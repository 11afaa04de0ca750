// `fillerpack check` on a scene with components: what each size distribution became (size classes, body
// counts, the volume shares asked and given, the tails left out and why), whether the box can hold the
// sample, and what a step will cost.
#pragma once

#include <set>

#include "io/scene_file.h"
#include "sim/simulation.h"
#include "units_display.h"

namespace cli {

// The sphere types and templates the components' size classes made: listed by the plan, not one by one.
struct BlendMembers {
  std::set<int> types, templates;
};
BlendMembers blend_members(const fpk::Scene& sc);

// listed_pairs: the neighbour list's pairs at a packed state (print_neighbours_and_memory's estimate).
void print_blend_plan(const fpk::Scene& sc, const fpk::Simulation& sim, const Shown& u, double listed_pairs);

}  // namespace cli
