// Random non-overlapping start at low density: bodies dropped one at a time at uniform random positions
// (and, if asked, uniform random orientations) in a cubic periodic box, each attempt rejected when any
// of its spheres comes closer than the clearance to a sphere of a body already placed.
//
// Deterministic on every platform: every draw comes from the counter-based start-up generator
// (model/initial_config.h, Philox) keyed by the seed, and the geometry uses only + - * / sqrt and floor
// of doubles, so the same scene and seed give the same bits everywhere.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/system.h"

namespace fpk {

struct RandomStart {
  std::vector<int> counts;            // bodies per template, in template order
  double box = 0.0;                   // side of the cubic periodic box
  // Per sphere type: the diameter that sets the clearance. Spheres i, j of different bodies end at least
  // (d_i + d_j) / 2 apart (the scene passes the Barker-Henderson diameters).
  std::vector<double> type_diameters;
  bool random_orientations = false;   // else every body keeps the identity orientation (aligned)
  uint64_t attempts_per_body = 1000;  // give up after this many rejected positions for one body
  double kT = 1.0;                    // temperature of the initial momenta (model/initial_config.h)
  uint64_t seed = 1;
};

// What a random start reached; place_randomly() throws instead when it fails.
struct RandomStartReport {
  size_t placed = 0;
  uint64_t attempts = 0;               // in all, successful ones included
  double packing_fraction = 0.0;       // of the bodies placed (particle volumes / box volume)
};

// Fills s.bodies and sets s.box. Bodies are placed largest first (by their bounding radius, the
// templates interleaved in a seeded shuffle among bodies of equal size): small bodies then fill the gaps
// between big ones, where the reverse order would jam at far lower densities. Throws fpk::Error naming
// the body, its template, the attempts and the packing fraction reached against the one asked for
// when a body cannot be placed within attempts_per_body tries.
RandomStartReport place_randomly(System& s, const RandomStart& start);

// Smallest r / ((d_i + d_j) / 2) over sphere pairs of different bodies (minimum image), by brute force;
// +infinity with fewer than two bodies. For tests and checks of a start; O(spheres^2).
double min_clearance_ratio(const System& s, const std::vector<double>& type_diameters);

}  // namespace fpk
