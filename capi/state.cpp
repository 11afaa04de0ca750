// Running, and reading the state and observables into caller buffers.
#include "handle.h"

using namespace fpk_capi;

namespace {

// Copies n_per_body values of each body, from get(body, out), into a checked caller buffer.
template <class T, class Get>
fpk_status copy_per_body(const char* fn, const fpk_sim* sim, T* buf, int64_t len, int n_per_body, const char* what,
                         Get&& get) {
  FPK_TRY(need_started(fn, sim));
  const fpk::System& s = sim->sim->system();
  FPK_TRY(need_buffer(fn, buf, len, static_cast<int64_t>(s.bodies.size()) * n_per_body, what));
  for (size_t i = 0; i < s.bodies.size(); ++i) get(s, s.bodies[i], buf + n_per_body * i);
  return FPK_OK;
}

void put(double* out, const fpk::Vec3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

template <class Read>
fpk_status observe(const char* fn, const fpk_sim* sim, double* out, const char* name, Read&& read) {
  FPK_TRY(need_started(fn, sim));
  FPK_TRY(need_pointer(fn, out, name));
  return guard(fn, [&] {
    *out = read(sim->sim->observables());
    return FPK_OK;
  });
}

// Both run calls: errors name the function the caller called (fn).
fpk_status run_steps(const char* fn, fpk_sim* sim, int64_t steps, int64_t every, fpk_progress_fn progress, void* user,
                     int64_t* done) {
  FPK_TRY(need_pointer(fn, sim, "sim"));
  if (done) *done = 0;
  if (steps < 0) return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'steps' must be >= 0, got " + std::to_string(steps));
  if (every < 1) return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'every' must be >= 1, got " + std::to_string(every));
  if (!sim->sim) FPK_TRY(fpk_sim_start(sim));
  return guard(fn, [&] {
    bool cancelled = false;
    auto call = [&](uint64_t step) {
      cancelled = progress(static_cast<int64_t>(step), user) != 0;
      return !cancelled;
    };
    const uint64_t n = progress ? sim->sim->run(static_cast<uint64_t>(steps), call, static_cast<uint64_t>(every))
                                : sim->sim->run(static_cast<uint64_t>(steps));
    if (done) *done = static_cast<int64_t>(n);
    if (cancelled)
      return fail(FPK_CANCELLED, std::string(fn) + ": cancelled by the progress callback after " + std::to_string(n) +
                                     " of " + std::to_string(steps) + " steps; the state is consistent");
    return FPK_OK;
  });
}

}  // namespace

extern "C" {

fpk_status fpk_sim_run(fpk_sim* sim, int64_t steps) {
  FPK_ENTRY;
  return run_steps(__func__, sim, steps, 1, nullptr, nullptr, nullptr);
}

fpk_status fpk_sim_run_with_progress(fpk_sim* sim, int64_t steps, int64_t every, fpk_progress_fn progress, void* user,
                                     int64_t* done) {
  FPK_ENTRY;
  return run_steps(__func__, sim, steps, every, progress, user, done);
}

fpk_status fpk_sim_counts(const fpk_sim* sim, int64_t* bodies, int64_t* spheres) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  FPK_TRY(need_pointer(__func__, bodies, "bodies"));
  FPK_TRY(need_pointer(__func__, spheres, "spheres"));
  const fpk::System& s = sim->sim->system();
  *bodies = static_cast<int64_t>(s.bodies.size());
  *spheres = static_cast<int64_t>(s.sphere_count());
  return FPK_OK;
}

fpk_status fpk_sim_get_centres(const fpk_sim* sim, double* xyz, int64_t len) {
  FPK_ENTRY;
  return copy_per_body(__func__, sim, xyz, len, 3, "3 per body",
                       [](const fpk::System&, const fpk::Body& b, double* out) { put(out, b.R); });
}

fpk_status fpk_sim_get_orientations(const fpk_sim* sim, double* wxyz, int64_t len) {
  FPK_ENTRY;
  return copy_per_body(__func__, sim, wxyz, len, 4, "4 per body", [](const fpk::System&, const fpk::Body& b, double* out) {
    out[0] = b.q.w;
    out[1] = b.q.x;
    out[2] = b.q.y;
    out[3] = b.q.z;
  });
}

fpk_status fpk_sim_get_momenta(const fpk_sim* sim, double* xyz, int64_t len) {
  FPK_ENTRY;
  return copy_per_body(__func__, sim, xyz, len, 3, "3 per body",
                       [](const fpk::System&, const fpk::Body& b, double* out) { put(out, b.P); });
}

fpk_status fpk_sim_get_angular_momenta(const fpk_sim* sim, double* xyz, int64_t len) {
  FPK_ENTRY;
  return copy_per_body(__func__, sim, xyz, len, 3, "3 per body", [](const fpk::System&, const fpk::Body& b, double* out) {
    put(out, fpk::rotation(b.q) * fpk::body_angular_momentum(b));
  });
}

fpk_status fpk_sim_template_volumes(const fpk_sim* sim, int32_t templ, double* hull, double* union_volume) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_started(fn, sim));
  const fpk::System& s = sim->sim->system();
  if (templ < 0 || static_cast<size_t>(templ) >= s.templates.size())
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'templ' is " + std::to_string(templ) + ", but " +
                                     std::to_string(s.templates.size()) + " templates are defined");
  FPK_TRY(need_pointer(fn, hull, "hull"));
  FPK_TRY(need_pointer(fn, union_volume, "union_volume"));
  return guard(fn, [&] {
    const fpk::BodyTemplate& t = s.templates[templ];
    std::vector<double> d;
    for (int ty : t.sphere_types) d.push_back(sim->sim->bh_diameter_of(ty));
    *hull = fpk::particle_volume(t.positions, d, fpk::VolumeConvention::Hull);
    *union_volume = fpk::particle_volume(t.positions, d, fpk::VolumeConvention::Union);
    return FPK_OK;
  });
}

fpk_status fpk_sim_get_body_templates(const fpk_sim* sim, int32_t* templ, int64_t len) {
  FPK_ENTRY;
  return copy_per_body(__func__, sim, templ, len, 1, "1 per body",
                       [](const fpk::System&, const fpk::Body& b, int32_t* out) { *out = b.templ; });
}

fpk_status fpk_sim_get_sphere_positions(const fpk_sim* sim, double* xyz, int64_t len) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  const fpk::System& s = sim->sim->system();
  FPK_TRY(need_buffer(__func__, xyz, len, 3 * static_cast<int64_t>(s.sphere_count()), "3 per sphere"));
  double* out = xyz;
  for (const fpk::Body& b : s.bodies) {
    const fpk::Mat3 a = fpk::rotation(b.q);
    for (const fpk::Vec3& p : s.templates[b.templ].positions) {
      put(out, b.R + a * p);
      out += 3;
    }
  }
  return FPK_OK;
}

fpk_status fpk_sim_step(const fpk_sim* sim, int64_t* step) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  FPK_TRY(need_pointer(__func__, step, "step"));
  *step = static_cast<int64_t>(sim->sim->system().step);
  return FPK_OK;
}

fpk_status fpk_sim_volume(const fpk_sim* sim, double* volume) {
  FPK_ENTRY;
  return observe(__func__, sim, volume, "volume", [](const fpk::Observables& o) { return o.volume; });
}

fpk_status fpk_sim_packing_fraction(const fpk_sim* sim, double* xi) {
  FPK_ENTRY;
  return observe(__func__, sim, xi, "xi", [](const fpk::Observables& o) { return o.packing_fraction; });
}

fpk_status fpk_sim_pressure_star(const fpk_sim* sim, double* p_star) {
  FPK_ENTRY;
  return observe(__func__, sim, p_star, "p_star", [](const fpk::Observables& o) { return o.p_star; });
}

fpk_status fpk_sim_beta_pressure(const fpk_sim* sim, double* beta_p) {
  FPK_ENTRY;
  const double kT = sim && sim->sim ? sim->sim->params().kT : 1.0;
  return observe(__func__, sim, beta_p, "beta_p", [kT](const fpk::Observables& o) { return o.pressure / kT; });
}

fpk_status fpk_sim_temperature(const fpk_sim* sim, double* t_trans, double* t_rot) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  FPK_TRY(need_pointer(__func__, t_trans, "t_trans"));
  FPK_TRY(need_pointer(__func__, t_rot, "t_rot"));
  return guard(__func__, [&] {
    const fpk::Observables o = sim->sim->observables();
    *t_trans = o.temperature_trans;
    *t_rot = o.temperature_rot;
    return FPK_OK;
  });
}

fpk_status fpk_sim_state_hash(const fpk_sim* sim, uint64_t* hash) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  FPK_TRY(need_pointer(__func__, hash, "hash"));
  *hash = sim->sim->state_hash();
  return FPK_OK;
}

}  // extern "C"
