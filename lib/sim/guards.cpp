#include "sim/guards.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "force/pair_law.h"
#include "integrate/point_kernels.h"
#include "model/sizes.h"
#include "sim/compression.h"
#include "neighbor/distance_kernels.h"
#include "parallel/thread_pool.h"

namespace fpk {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string at_step(uint64_t step) { return "step " + std::to_string(step) + ": "; }

bool finite3(double a, double b, double c) { return std::isfinite(a) && std::isfinite(b) && std::isfinite(c); }

// True if pair (i, j) comes before (k, l): the deterministic tie-break.
bool before(uint32_t i, uint32_t j, uint32_t k, uint32_t l) { return i < k || (i == k && j < l); }

std::string remedy(const System& s, const Params& p) {
  std::string r = "use a smaller dt (now " + num(p.dt) + "; recommended ";
  try {
    r += num(recommended_dt(s, p));
  } catch (const Error&) {
    r += "?";
  }
  r += ")";
  if (p.constant_pressure)
    r += ", a larger tau_p (now " + num(p.tau_p) + "), a longer compression ramp ('compression = ramp STEPS'; now " +
         compression_mode_name(p.compression) +
         (p.compression_steps ? " " + std::to_string(p.compression_steps) : std::string()) + ")";
  return r + " or a start without overlaps (start-up relaxation on)";
}

// Fills the type pair (a, c), a <= c, from its closest r^2 (if any) and picks the largest force and omega.
void fill_closest(ContactScan& out, int a, int c, double r2, uint32_t i, uint32_t j, const PairForces& forces,
                  const std::vector<SphereType>& types, double epsilon_scale, double& max_f, double& max_w) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!(r2 < inf)) return;
  const int nt = out.ntypes;
  const PairCoeff& pc = forces.coeff(a, c);
  ContactScan::Closest& cl = out.pair[a * nt + c];
  cl.r = std::sqrt(r2);
  cl.i = i;
  cl.j = j;
  const double inv_r = 1.0 / cl.r;
  PairCoeff scaled = pc;  // the relaxation's softened epsilon, if any
  scaled.epsilon = pc.epsilon * epsilon_scale;
  cl.force = pair_terms(scaled, cl.r, inv_r, 0.0, 0.0, 0.0, 0.0).conservative;  // n eps sigma^n / r^(n+1)
  const double k = (pc.n + 1) * cl.force * inv_r;                                // n (n+1) eps sigma^n / r^(n+2)
  const double ma = types[a].mass, mc = types[c].mass;
  cl.omega = std::sqrt(k * (ma + mc) / (ma * mc));
  const int idx = a * nt + c;
  // NaN counts as the largest; the first type pair wins a tie (a fixed order).
  const double f = std::isnan(cl.force) ? inf : cl.force, w = std::isnan(cl.omega) ? inf : cl.omega;
  if (f > max_f) max_f = f, out.max_force = idx;
  if (w > max_w) max_w = w, out.max_omega = idx;
}

}  // namespace

ContactScan contacts_from_minima(const std::vector<double>& min_r2, const PairForces& forces,
                                 const std::vector<SphereType>& types, double epsilon_scale) {
  ContactScan out;
  out.ntypes = static_cast<int>(types.size());
  out.ids_known = false;
  const int nt = out.ntypes;
  out.pair.assign(nt * nt, ContactScan::Closest());
  if (min_r2.size() != static_cast<size_t>(nt) * nt) return out;
  double max_f = -1.0, max_w = -1.0;
  for (int a = 0; a < nt; ++a)
    for (int c = a; c < nt; ++c)
      fill_closest(out, a, c, min_r2[a * nt + c], 0, 0, forces, types, epsilon_scale, max_f, max_w);
  return out;
}

bool time_step_too_large(const ContactScan& scan, const Params& p) {
  const ContactScan::Closest* c = scan.stiffest();
  return c && !(c->omega * p.dt <= kOmegaDtMax);
}

ContactScan scan_contacts(const SphereCoords& coords, double box, const VerletList& list, const PairForces& forces,
                          const std::vector<SphereType>& types, ThreadPool& pool, double epsilon_scale) {
  const int nt = static_cast<int>(types.size());
  const int nthreads = pool.size();
  const std::vector<size_t> bounds = list.partition(nthreads);
  const uint32_t* offsets = list.offsets().data();
  const double inv_box = 1.0 / box;
  const double inf = std::numeric_limits<double>::infinity();

  struct Best {
    double r2;
    uint32_t i, j;
  };
  std::vector<std::vector<Best>> best(nthreads, std::vector<Best>(nt * nt, Best{inf, 0, 0}));
  std::vector<size_t> inside(nthreads, 0);
  pool.run([&](int t) {
    std::vector<Best>& b = best[t];
    std::vector<double> d2;
    size_t count = 0;
    for (size_t i = bounds[t]; i < bounds[t + 1]; ++i) {
      const int ti = coords.type[i];
      const size_t len = offsets[i + 1] - offsets[i];
      if (d2.size() < len) d2.resize(2 * len);
      const uint32_t* js = list.neighbours_of(i);
      list_distances(coords.x, coords.y, coords.z, i, js, len, box, inv_box, d2.data());
      for (size_t k = 0; k < len; ++k) {
        const uint32_t j = js[k];
        const int tj = coords.type[j];
        const double r2 = d2[k];
        if (!(r2 < forces.coeff(ti, tj).r_cut2)) continue;
        ++count;
        const int a = ti < tj ? ti : tj, c = ti < tj ? tj : ti;
        const uint32_t idi = coords.id ? coords.id[i] : static_cast<uint32_t>(i);
        const uint32_t idj = coords.id ? coords.id[j] : j;
        const uint32_t lo = idi < idj ? idi : idj, hi = idi < idj ? idj : idi;
        Best& e = b[a * nt + c];
        if (r2 < e.r2 || (r2 == e.r2 && before(lo, hi, e.i, e.j))) e = Best{r2, lo, hi};
      }
    }
    inside[t] = count;
  });

  ContactScan out;
  out.ntypes = nt;
  out.pair.assign(nt * nt, ContactScan::Closest());
  for (int t = 0; t < nthreads; ++t) out.pairs_inside += inside[t];
  double max_f = -1.0, max_w = -1.0;
  for (int a = 0; a < nt; ++a)
    for (int c = a; c < nt; ++c) {
      Best m{inf, 0, 0};
      for (int t = 0; t < nthreads; ++t) {
        const Best& e = best[t][a * nt + c];
        if (e.r2 < m.r2 || (e.r2 == m.r2 && e.r2 < inf && before(e.i, e.j, m.i, m.j))) m = e;
      }
      fill_closest(out, a, c, m.r2, m.i, m.j, forces, types, epsilon_scale, max_f, max_w);
    }
  return out;
}

namespace {

// What is not finite about body i, or "" if nothing is.
std::string body_fault(size_t i, const Vec3& R, const Vec3& P, const Quat& q, const Quat& pi) {
  const std::string body = "body " + std::to_string(i) + ": ";
  if (!finite3(R.x, R.y, R.z)) return body + "position is not finite (" + num(R.x) + ", " + num(R.y) + ", " + num(R.z) + ")";
  if (!finite3(P.x, P.y, P.z)) return body + "momentum is not finite (" + num(P.x) + ", " + num(P.y) + ", " + num(P.z) + ")";
  if (!(std::isfinite(q.w) && finite3(q.x, q.y, q.z))) return body + "orientation is not finite";
  if (!(std::isfinite(pi.w) && finite3(pi.x, pi.y, pi.z))) return body + "angular momentum is not finite";
  return "";
}

// The shared end of both state guards: find_fault names the first body (by id) that is not finite.
template <class FindFault>
void judge_state(bool nonfinite, const System& s, const Params& p, double max_cut, const FindFault& find_fault) {
  if (nonfinite || !std::isfinite(s.box) || !std::isfinite(s.eta)) {
    std::string what;
    if (!std::isfinite(s.box)) what = "the box side is " + num(s.box);
    else if (!std::isfinite(s.eta)) what = "the barostat variable eta is " + num(s.eta);
    else what = find_fault();
    if (what.empty()) what = "the state is not finite";
    throw GuardError(at_step(s.step) + "guard: " + what + ": the integration diverged; " + remedy(s, p));
  }
  if (!(s.box > 2.0 * max_cut))
    throw GuardError(at_step(s.step) + "the box (side " + std::to_string(s.box) +
                     ") has shrunk below twice the largest cutoff " + std::to_string(max_cut) +
                     "; use a larger tau_p or more bodies");
}

}  // namespace

void guard_state(const System& s, const Params& p, double max_cut, ThreadPool* pool) {
  // A branch-free test per body range decides (independent of the thread count: a logical or); only a
  // failure walks the bodies again to name the culprit.
  std::atomic<bool> nonfinite{false};
  parallel_ranges(pool, s.bodies.size(), [&](size_t lo, size_t hi) {
    bool any = false;
    for (size_t i = lo; i < hi; ++i) {
      const Body& b = s.bodies[i];
      const double v[6] = {b.R.x, b.R.y, b.R.z, b.P.x, b.P.y, b.P.z};
      for (double x : v) any |= !std::isfinite(x);
      if (!s.templates[b.templ].rotates()) continue;  // q and pi stay as validated at the start
      const double w[8] = {b.q.w, b.q.x, b.q.y, b.q.z, b.pi.w, b.pi.x, b.pi.y, b.pi.z};
      for (double x : w) any |= !std::isfinite(x);
    }
    if (any) nonfinite.store(true);
  });
  judge_state(nonfinite.load(), s, p, max_cut, [&] {
    std::string what;
    for (size_t i = 0; what.empty() && i < s.bodies.size(); ++i) {
      const Body& b = s.bodies[i];
      what = body_fault(i, b.R, b.P, b.q, b.pi);
    }
    return what;
  });
}

void guard_point_state(const PointBodies& b, const System& s, const Params& p, double max_cut, ThreadPool* pool,
                       bool known_finite) {
  std::atomic<bool> nonfinite{false};
  if (!known_finite) parallel_ranges(pool, b.count, [&](size_t lo, size_t hi) {
    bool finite = true;
    for (const double* v : {b.x, b.y, b.z, b.px, b.py, b.pz}) finite = finite && all_finite(v + lo, hi - lo);
    if (!finite) nonfinite.store(true);
  });
  judge_state(nonfinite.load(), s, p, max_cut, [&] {
    // the slots are in cell order: the body named is the lowest id at fault, as guard_state names it
    size_t first = b.count;
    for (size_t j = 0; j < b.count; ++j) {
      const Vec3 R(b.x[j], b.y[j], b.z[j]), P(b.px[j], b.py[j], b.pz[j]);
      if (!body_fault(0, R, P, Quat(), Quat()).empty() && (first == b.count || b.id[j] < b.id[first])) first = j;
    }
    if (first == b.count) return std::string();
    return body_fault(b.id[first], Vec3(b.x[first], b.y[first], b.z[first]),
                      Vec3(b.px[first], b.py[first], b.pz[first]), Quat(), Quat());
  });
}

void guard_periodic(const System& s, const Params& p, const ContactScan& scan, const SphereCoords& coords,
                    double temperature_trans, int dof_trans, double temperature_rot, int dof_rot) {
  if (s.step <= kGuardSettleSteps) return;
  {
    const struct {
      const char* name;
      double t;
      int dof;
    } temps[2] = {{"translational", temperature_trans, dof_trans}, {"rotational", temperature_rot, dof_rot}};
    for (const auto& t : temps) {
      if (t.dof < kTemperatureMinDof) continue;
      const double ratio = t.t / p.kT;
      if (ratio > kTemperatureHigh || ratio < kTemperatureLow || !std::isfinite(ratio))
        throw GuardError(at_step(s.step) + "guard: " + t.name + " temperature " + num(t.t) + " is " + num(ratio) +
                         " x T_eq (allowed " + num(kTemperatureLow) + " to " + num(kTemperatureHigh) +
                         " x T_eq after step " + std::to_string(kGuardSettleSteps) + "): the run is unstable; " +
                         remedy(s, p));
    }
  }
  const ContactScan::Closest* c = scan.stiffest();
  if (time_step_too_large(scan, p)) {
    // c->i, c->j are sphere ids; the coordinate arrays are by slot.
    auto slot_of = [&](uint32_t id) {
      size_t k = 0;
      while (coords.id && k < coords.count && coords.id[k] != id) ++k;
      return coords.id ? k : static_cast<size_t>(id);
    };
    const size_t si = slot_of(c->i), sj = slot_of(c->j);
    const int ti = coords.type[si], tj = coords.type[sj];
    throw GuardError(at_step(s.step) + "guard: time step too large for the stiffest contact: omega dt = " +
                     num(c->omega * p.dt) + " > " + num(kOmegaDtMax) + " (spheres " + std::to_string(c->i) + " and " +
                     std::to_string(c->j) + " of bodies " + std::to_string(coords.body[si]) + " and " +
                     std::to_string(coords.body[sj]) + ", types " + s.types[ti].name + "-" + s.types[tj].name +
                     ", at r = " + num(c->r) + ", omega = sqrt(k/mu) = " + num(c->omega) + ", dt = " + num(p.dt) +
                     "); " + remedy(s, p));
  }
}

}  // namespace fpk
