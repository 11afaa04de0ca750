#include "model/initial_config.h"

#include <cmath>

#include "math/det_math.h"
#include "math/error.h"
#include "rng/philox.h"

namespace fpk {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;
// Streams of the start-up generator; the DPD pair noise uses a different key layout.
constexpr uint32_t kStreamShuffle = 1, kStreamOrientation = 2, kStreamMomentum = 3;

double gaussian(uint64_t seed, uint32_t stream, uint64_t index) {
  const double u1 = start_uniform(seed, stream, 2 * index), u2 = start_uniform(seed, stream, 2 * index + 1);
  double s, c;
  det_sincos(kTwoPi * u2, &s, &c);
  return std::sqrt(-2.0 * det_log(u1)) * c;
}

}  // namespace

double start_uniform(uint64_t seed, uint32_t stream, uint64_t index) {
  const std::array<uint32_t, 4> ctr = {static_cast<uint32_t>(index), static_cast<uint32_t>(index >> 32), stream,
                                       0xFFFFFFFFu};
  const std::array<uint32_t, 2> key = {static_cast<uint32_t>(seed) ^ 0x5354u, static_cast<uint32_t>(seed >> 32) ^ 0x41525421u};
  const std::array<uint32_t, 4> out = philox4x32_10(ctr, key);
  const uint64_t bits = (static_cast<uint64_t>(out[0]) << 21) ^ (out[1] >> 11);  // 53 bits
  return (static_cast<double>(bits) + 0.5) * (1.0 / 9007199254740992.0);
}

Quat uniform_quaternion(double u1, double u2, double u3) {
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  double s2, c2, s3, c3;
  det_sincos(kTwoPi * u2, &s2, &c2);
  det_sincos(kTwoPi * u3, &s3, &c3);
  return normalized(Quat(b * c3, a * s2, a * c2, b * s3));
}

void draw_momenta(System& s, double kT, uint64_t seed) {
  Vec3 total_p;
  double total_m = 0.0;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    Body& b = s.bodies[i];
    const BodyTemplate& t = s.templates[b.templ];
    const double sm = std::sqrt(kT * t.mass);
    b.P = Vec3(sm * gaussian(seed, kStreamMomentum, 6 * i), sm * gaussian(seed, kStreamMomentum, 6 * i + 1),
               sm * gaussian(seed, kStreamMomentum, 6 * i + 2));
    Vec3 L;
    for (int k = 0; k < 3; ++k)
      L[k] = t.inertia[k] > 0.0 ? std::sqrt(kT * t.inertia[k]) * gaussian(seed, kStreamMomentum, 6 * i + 3 + k) : 0.0;
    b.pi = conjugate_momentum(b.q, L);
    total_p += b.P;
    total_m += t.mass;
  }
  // Remove the centre-of-mass drift: DPD conserves total momentum, so it would stay forever.
  for (Body& b : s.bodies) b.P -= (s.templates[b.templ].mass / total_m) * total_p;
}

void place_on_lattice(System& s, const LatticeStart& start) {
  if (start.counts.size() != s.templates.size())
    throw Error("lattice start: " + std::to_string(start.counts.size()) + " counts for " +
                std::to_string(s.templates.size()) + " templates");
  if (!(start.spacing > 0.0)) throw Error("lattice start: spacing must be > 0");
  std::vector<int> order;
  for (size_t t = 0; t < start.counts.size(); ++t) {
    if (start.counts[t] < 0) throw Error("lattice start: negative body count");
    order.insert(order.end(), start.counts[t], static_cast<int>(t));
  }
  if (order.empty()) throw Error("lattice start: no bodies");
  // Fisher-Yates with the counter-based generator: the same order on every platform.
  for (size_t i = order.size() - 1; i > 0; --i) {
    const size_t j = static_cast<size_t>(start_uniform(start.seed, kStreamShuffle, i) * (i + 1));
    std::swap(order[i], order[j < i + 1 ? j : i]);
  }
  int side = 1;
  while (static_cast<size_t>(side) * side * side < order.size()) ++side;
  s.box = side * start.spacing;
  s.bodies.clear();
  s.bodies.reserve(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    Body b;
    b.templ = order[i];
    const BodyTemplate& t = s.templates[b.templ];
    const size_t ix = i / (static_cast<size_t>(side) * side), iy = (i / side) % side, iz = i % side;
    b.R = Vec3((ix + 0.5) * start.spacing, (iy + 0.5) * start.spacing, (iz + 0.5) * start.spacing);
    if (start.random_orientations && t.rotates())
      b.q = uniform_quaternion(start_uniform(start.seed, kStreamOrientation, 3 * i),
                               start_uniform(start.seed, kStreamOrientation, 3 * i + 1),
                               start_uniform(start.seed, kStreamOrientation, 3 * i + 2));
    s.bodies.push_back(b);
  }
  draw_momenta(s, start.kT, start.seed);
  s.step = 0;
  s.eta = 0.0;
}

}  // namespace fpk
