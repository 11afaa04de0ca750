// `fillerpack check` on a scene with components: what each size distribution became (size classes, body
// counts, the volume shares asked and given, the tails left out and why), whether the box can hold the
// sample, and what a step will cost.
#pragma once

#include <set>
#include <string>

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

// The plan as CSV (header: kind,component,class,d_lo,d_hi,d,bodies,share_asked,share_given,unit): a "class" row per
// size class, and "psd" rows of each distribution's Q3 at 200 sizes (d in d, Q3 in share_asked) for plots.
std::string blend_plan_csv(const fpk::Scene& sc, const Shown& u);

}  // namespace cli
