// The velocity Verlet passes over free spheres (point_kernels.h) as plain loops, compiled once per
// instruction set (platform/isa_variant.h): everything here has internal linkage but point_loops_<level>(),
// and the header functions it calls are always inlined.
#include <initializer_list>
#include <limits>

#include "integrate/point_kernels.h"
#include "integrate/point_loops.h"
#include "platform/isa_variant.h"

namespace {

using fpk::ExactLimbs;
using fpk::PointArrays;
using fpk::Wrap;
using fpk::add_to_limbs;

// Blocks of this many spheres: a block with a sphere that left the box is wrapped again one coordinate at a
// time, which at a few crossings per step costs little next to the vector loop.
constexpr size_t kBlock = 128;

constexpr double kMaxFinite = std::numeric_limits<double>::max();  // |x| <= this: x is finite
inline bool is_finite(double x) { return std::fabs(x) <= kMaxFinite; }  // false for infinities and NaN

// The loops, without branches in their bodies (each variant of kick and templates is its own loop). Here the
// arrays are parameters: over restrict copies of the struct's members GCC 12 did not vectorise this loop (it
// reported no vector type for the loads), though it does the kinetic sum's below.
template <bool Kick, bool Clear, bool ManyTemplates>
inline uint32_t kick_drift_block(double* __restrict x, double* __restrict y, double* __restrict z,
                                 double* __restrict px, double* __restrict py, double* __restrict pz,
                                 int64_t* __restrict f, const int32_t* __restrict templ, size_t n, double c,
                                 double kick, double grow, double shrink, const double* __restrict flow_over_mass,
                                 double inside) {
  const double fm0 = flow_over_mass[0];
  uint32_t out = 0;
  for (size_t j = 0; j < n; ++j) {
    double qx = px[j], qy = py[j], qz = pz[j];
    if (Kick) {
      qx += kick * (static_cast<double>(f[3 * j]) * c);
      qy += kick * (static_cast<double>(f[3 * j + 1]) * c);
      qz += kick * (static_cast<double>(f[3 * j + 2]) * c);
    }
    if (Kick && Clear) {
      f[3 * j] = 0;
      f[3 * j + 1] = 0;
      f[3 * j + 2] = 0;
    }
    const double fm = ManyTemplates ? flow_over_mass[templ[j]] : fm0;
    const double rx = grow * x[j] + fm * qx, ry = grow * y[j] + fm * qy, rz = grow * z[j] + fm * qz;
    const double nx = shrink * qx, ny = shrink * qy, nz = shrink * qz;
    px[j] = nx;
    py[j] = ny;
    pz[j] = nz;
    x[j] = rx;
    y[j] = ry;
    z[j] = rz;
    // A position outside the box (or not finite: every comparison fails), or a momentum that is not finite.
    out |= static_cast<uint32_t>(!(rx > 0.0)) | static_cast<uint32_t>(!(rx < inside)) |
           static_cast<uint32_t>(!(ry > 0.0)) | static_cast<uint32_t>(!(ry < inside)) |
           static_cast<uint32_t>(!(rz > 0.0)) | static_cast<uint32_t>(!(rz < inside)) |
           static_cast<uint32_t>(!(std::fabs(nx) <= kMaxFinite)) | static_cast<uint32_t>(!(std::fabs(ny) <= kMaxFinite)) |
           static_cast<uint32_t>(!(std::fabs(nz) <= kMaxFinite));
  }
  return out;
}

template <bool Kick, bool Clear, bool ManyTemplates>
inline bool kick_drift_all(const PointArrays& a, double kick, double grow, double shrink, const double* flow_over_mass,
                           const Wrap& wrap) {
  bool finite = true;
  for (size_t lo = 0; lo < a.n; lo += kBlock) {
    const size_t m = lo + kBlock < a.n ? kBlock : a.n - lo;
    const uint32_t left = kick_drift_block<Kick, Clear, ManyTemplates>(
        a.x + lo, a.y + lo, a.z + lo, a.px + lo, a.py + lo, a.pz + lo, Kick ? a.f + 3 * lo : nullptr,
        ManyTemplates ? a.templ + lo : nullptr, m, a.fixed_to_force, kick, grow, shrink, flow_over_mass, wrap.inside);
    if (!left) continue;
    for (size_t j = lo; j < lo + m; ++j) {
      a.x[j] = wrap(a.x[j]);
      a.y[j] = wrap(a.y[j]);
      a.z[j] = wrap(a.z[j]);
      // Six tests by this file's own is_finite: std::isfinite and a std::initializer_list are inline functions
      // of external linkage, which a Debug build emits as weak symbols into this per-ISA object
      // (lib/platform/isa_variant.h; CTest isa_variants_share_no_symbols).
      finite = finite && is_finite(a.x[j]) && is_finite(a.y[j]) && is_finite(a.z[j]) && is_finite(a.px[j]) &&
               is_finite(a.py[j]) && is_finite(a.pz[j]);
    }
  }
  return finite;
}

template <bool ManyTemplates>
inline ExactLimbs kick_sum_loop(const PointArrays& a, double half, const double* __restrict mass, double to_fixed) {
  double* __restrict px = a.px;
  double* __restrict py = a.py;
  double* __restrict pz = a.pz;
  const int64_t* __restrict f = a.f;
  const int32_t* __restrict templ = a.templ;
  const double c = a.fixed_to_force, m0 = mass[0];
  uint64_t low = 0, mid = 0, high = 0;
  uint32_t bad = 0;
  for (size_t j = 0; j < a.n; ++j) {
    const double qx = px[j] + half * (static_cast<double>(f[3 * j]) * c);
    const double qy = py[j] + half * (static_cast<double>(f[3 * j + 1]) * c);
    const double qz = pz[j] + half * (static_cast<double>(f[3 * j + 2]) * c);
    px[j] = qx;
    py[j] = qy;
    pz[j] = qz;
    const double term = (qx * qx + qy * qy + qz * qz) / (ManyTemplates ? mass[templ[j]] : m0);
    add_to_limbs(term * to_fixed, low, mid, high, bad);
  }
  return ExactLimbs{low, mid, high, bad != 0};
}

bool kick_drift(const PointArrays& a, double kick, double grow, double shrink, const double* flow_over_mass,
                const Wrap& wrap, bool clear_forces) {
  if (a.f && clear_forces)
    return a.templ ? kick_drift_all<true, true, true>(a, kick, grow, shrink, flow_over_mass, wrap)
                   : kick_drift_all<true, true, false>(a, kick, grow, shrink, flow_over_mass, wrap);
  if (a.f && a.templ) return kick_drift_all<true, false, true>(a, kick, grow, shrink, flow_over_mass, wrap);
  if (a.f) return kick_drift_all<true, false, false>(a, kick, grow, shrink, flow_over_mass, wrap);
  if (a.templ) return kick_drift_all<false, false, true>(a, kick, grow, shrink, flow_over_mass, wrap);
  return kick_drift_all<false, false, false>(a, kick, grow, shrink, flow_over_mass, wrap);
}

ExactLimbs kick_sum(const PointArrays& a, double half, const double* mass, double to_fixed) {
  return a.templ ? kick_sum_loop<true>(a, half, mass, to_fixed) : kick_sum_loop<false>(a, half, mass, to_fixed);
}

// |x| <= DBL_MAX fails for infinities and NaN, and unlike std::isfinite it lets GCC vectorise the loop.
bool all_finite(const double* __restrict x, size_t n) {
  uint32_t bad = 0;
  for (size_t k = 0; k < n; ++k) bad |= static_cast<uint32_t>(!(std::fabs(x[k]) <= kMaxFinite));
  return bad == 0;
}

}  // namespace

namespace fpk {
// Qualified: the public dispatchers of point_kernels.h share some of these names.
PointLoops FPK_ISA_NAME(point_loops)() { return {::kick_drift, ::kick_sum, ::all_finite}; }
}  // namespace fpk
