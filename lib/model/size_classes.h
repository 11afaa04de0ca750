// A size distribution (model/size_distribution.h) turned into what a simulation can hold: a few size classes,
// each one body size and a whole number of bodies, chosen so that the sample's VOLUME distribution follows
// the PSD's (a datasheet's Q3), and a report of what it leaves out.
//
// The classes split [Q3^-1(fine_tail), Q3^-1(1 - coarse_tail)] evenly in ln d. A class's body size conserves
// both its volume and its number of particles: d_k^3 = (its volume share) / (its number of particles per unit
// volume, the integral of dQ3 / d^3 over the class). Counts n_k are proportional to share_k / d_k^3, scaled
// to the bodies asked for and rounded by largest remainders.
//
// Fine particles are many: a class ten times finer needs a thousand times the bodies for the same volume. When
// the bodies cannot hold one particle of the coarsest class, the fine cut moves up (bisection on the fine
// tail's share) until they can, since the coarse particles are the skeleton of a packing and the finest fill
// its smallest pores; the share dropped, and the bodies that would keep the asked tail, are reported. With
// keep_fine_tail the asked tails stay and the coarse classes that round to zero bodies are left out instead.
// Everything is deterministic: the same distribution and numbers give the same classes on every machine.
#pragma once

#include <cstddef>
#include <vector>

#include "model/size_distribution.h"

namespace fpk {

struct SizeSampling {
  double fine_tail = 0.005;    // volume share left out below the finest class
  double coarse_tail = 0.005;  // and above the coarsest
  int classes = 0;             // 0: as many as keep neighbouring sizes within a ratio of 1.12 (at most 64)
  bool keep_fine_tail = false; // true: never raise the fine cut (coarse classes may then get no body)
};

struct SizeClass {
  double d_lo = 0.0, d_hi = 0.0;  // the class's size bounds
  double diameter = 0.0;          // its bodies' size
  size_t count = 0;               // its bodies (0: rounded away)
  double share_asked = 0.0;       // Q3(d_hi) - Q3(d_lo) of the PSD
  double share_given = 0.0;       // count diameter^3 / sum over classes: the sample's volume share
};

struct SizeSample {
  std::vector<SizeClass> classes;  // finest first
  double fine_tail = 0.0;          // share of the PSD below the finest class (the asked one or more)
  double coarse_tail = 0.0;        // above the coarsest class
  double rounded_away = 0.0;       // share of the classes whose count rounded to zero (the coarsest ones)
  // About the fewest bodies with which the coarsest class would get one body at the ASKED fine tail (0 when
  // the bodies given do that): what a sample needs to keep the fine tail asked for.
  size_t bodies_for_asked_tails = 0;
  // max over the class edges of |Q3 of the PSD - Q3 of the sample|: the sample's volume distribution lies
  // within this of the datasheet's everywhere (a Kolmogorov-Smirnov distance on the volume-weighted CDF).
  double ks_distance = 0.0;
  size_t bodies() const;
};

// Throws fpk::Error for bodies < 1, tails outside [0, 0.2], or classes outside 0..256.
SizeSample sample_size_classes(const SizeDistribution& psd, size_t bodies, const SizeSampling& how = {});

}  // namespace fpk
