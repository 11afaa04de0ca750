// Setup calls: sphere types, templates, bodies, box and run parameters. Each checks its arguments and
// that the simulation has not started; nothing is built until fpk_sim_start.
#include "handle.h"

using namespace fpk_capi;

namespace {

fpk_status need_type(const char* fn, const fpk_sim* sim, int32_t type) {
  if (type >= 0 && static_cast<size_t>(type) < sim->setup.types.size()) return FPK_OK;
  return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'type' is " + std::to_string(type) + ", but " +
                                   std::to_string(sim->setup.types.size()) + " sphere types are defined");
}

fpk_status add_template(const char* fn, fpk_sim* sim, fpk::TemplateSpec r, int32_t* templ) {
  return guard(fn, [&] {
    sim->setup.templates.push_back(std::move(r));
    if (templ) *templ = static_cast<int32_t>(sim->setup.templates.size() - 1);
    return FPK_OK;
  });
}

// A parameter setter: the simulation must still be in setup, the value passes check, then apply.
template <class Check, class Apply>
fpk_status set_param(const char* fn, fpk_sim* sim, Check&& check, Apply&& apply) {
  FPK_TRY(need_setup(fn, sim));
  FPK_TRY(check());
  apply(sim->setup.params);
  return FPK_OK;
}

}  // namespace

extern "C" {

fpk_status fpk_sim_add_sphere_type(fpk_sim* sim, const char* name, double sigma, double epsilon, double mass,
                                   int32_t* type) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  FPK_TRY(need_pointer(fn, name, "name"));
  FPK_TRY(need_finite(fn, sigma, "sigma", 0.0, true));
  FPK_TRY(need_finite(fn, epsilon, "epsilon", 0.0, true));
  FPK_TRY(need_finite(fn, mass, "mass", 0.0, true));
  return guard(fn, [&] {
    fpk::SphereType t;
    t.name = name;
    t.sigma = sigma;
    t.epsilon = epsilon;
    t.mass = mass;
    sim->setup.types.push_back(t);
    if (type) *type = static_cast<int32_t>(sim->setup.types.size() - 1);
    return FPK_OK;
  });
}

fpk_status fpk_sim_add_sphere_template(fpk_sim* sim, int32_t type, int32_t* templ) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  FPK_TRY(need_type(__func__, sim, type));
  fpk::TemplateSpec r;
  r.kind = fpk::TemplateSpec::Kind::Sphere;
  r.type = type;
  return add_template(__func__, sim, std::move(r), templ);
}

fpk_status fpk_sim_add_cube_template(fpk_sim* sim, int32_t type, int32_t per_edge, int32_t hollow, double spacing,
                                     int32_t* templ) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  FPK_TRY(need_type(__func__, sim, type));
  if (per_edge < 2 || per_edge > 100)
    return fail(FPK_ERR_INVALID, std::string(__func__) + ": argument 'per_edge' must be in 2..100, got " + std::to_string(per_edge));
  FPK_TRY(need_finite(__func__, spacing, "spacing", 0.0, false));
  fpk::TemplateSpec r;
  r.kind = fpk::TemplateSpec::Kind::Cube;
  r.type = type;
  r.k = per_edge;
  r.hollow = hollow != 0;
  r.spacing = spacing;
  return add_template(__func__, sim, std::move(r), templ);
}

fpk_status fpk_sim_add_shape_template(fpk_sim* sim, const char* shape, int32_t type, int32_t k, double spacing,
                                      int32_t* templ) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  FPK_TRY(need_pointer(fn, shape, "shape"));
  fpk::Shape s;
  if (!fpk::shape_from_name(shape, &s))
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'shape' must be \"rod\", \"platelet_square\", \"platelet_hex\", " +
                                     "\"tetrahedron\" or \"octahedron\", got \"" + shape + "\"");
  FPK_TRY(need_type(fn, sim, type));
  if (k < fpk::shape_min_k(s) || k > fpk::shape_max_k(s))
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'k' must be in " + std::to_string(fpk::shape_min_k(s)) + ".." +
                                     std::to_string(fpk::shape_max_k(s)) + " for " + shape + ", got " + std::to_string(k));
  FPK_TRY(need_finite(fn, spacing, "spacing", 0.0, false));
  fpk::TemplateSpec r;
  r.kind = fpk::TemplateSpec::Kind::Shape;
  r.shape = s;
  r.type = type;
  r.k = k;
  r.spacing = spacing;
  return add_template(fn, sim, std::move(r), templ);
}

fpk_status fpk_sim_add_template(fpk_sim* sim, int64_t n_spheres, const double* positions, const int32_t* types,
                                double particle_volume, int32_t* templ) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  if (n_spheres < 1 || n_spheres > 1000000)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'n_spheres' must be in 1..1000000, got " + std::to_string(n_spheres));
  FPK_TRY(need_pointer(fn, positions, "positions"));
  FPK_TRY(need_pointer(fn, types, "types"));
  FPK_TRY(need_finite(fn, particle_volume, "particle_volume", 0.0, false));
  fpk::TemplateSpec r;
  r.kind = fpk::TemplateSpec::Kind::Cluster;
  r.name = "cluster";
  r.particle_volume_given = true;
  r.particle_volume = particle_volume;
  for (int64_t k = 0; k < n_spheres; ++k) {
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(positions[3 * k + c]))
        return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'positions' has a non-finite value at sphere " + std::to_string(k));
    if (types[k] < 0 || static_cast<size_t>(types[k]) >= sim->setup.types.size())
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'types' has unknown type " + std::to_string(types[k]) +
                                       " at sphere " + std::to_string(k));
    r.positions.emplace_back(positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]);
    r.sphere_types.push_back(types[k]);
  }
  return add_template(fn, sim, std::move(r), templ);
}

fpk_status fpk_sim_add_bodies(fpk_sim* sim, int32_t templ, int64_t count, const double* centres,
                              const double* orientations) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  if (templ < 0 || static_cast<size_t>(templ) >= sim->setup.templates.size())
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'templ' is " + std::to_string(templ) + ", but " +
                                     std::to_string(sim->setup.templates.size()) + " templates are defined");
  if (count < 1 || count > 100000000)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'count' must be in 1..100000000, got " + std::to_string(count));
  FPK_TRY(need_pointer(fn, centres, "centres"));
  if (sim->lattice)
    return fail(FPK_ERR_STATE, std::string(fn) + ": bodies were already placed by fpk_sim_place_on_lattice; use one or the other");
  if (sim->blend())
    return fail(FPK_ERR_STATE, std::string(fn) + ": the blend (fpk_sim_set_blend) places the bodies; a blend is its own start");
  return guard(fn, [&] {
    std::vector<fpk::Body> added;
    for (int64_t i = 0; i < count; ++i) {
      fpk::Body b;
      b.templ = templ;
      b.R = fpk::Vec3(centres[3 * i], centres[3 * i + 1], centres[3 * i + 2]);
      if (!(std::isfinite(b.R.x) && std::isfinite(b.R.y) && std::isfinite(b.R.z)))
        return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'centres' has a non-finite value at body " + std::to_string(i));
      if (orientations) {
        const fpk::Quat q(orientations[4 * i], orientations[4 * i + 1], orientations[4 * i + 2], orientations[4 * i + 3]);
        const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
        if (!(std::fabs(n2 - 1.0) < 1e-6))
          return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'orientations' at body " + std::to_string(i) +
                                           " is not a unit quaternion (|q|^2 = " + show(n2) + ")");
        b.q = fpk::normalized(q);
      }
      added.push_back(b);
    }
    sim->bodies.insert(sim->bodies.end(), added.begin(), added.end());
    return FPK_OK;
  });
}

fpk_status fpk_sim_place_on_lattice(fpk_sim* sim, const int64_t* counts, int64_t n_templates, double spacing,
                                    int32_t random_orientations) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  FPK_TRY(need_pointer(fn, counts, "counts"));
  if (n_templates < 1 || static_cast<size_t>(n_templates) != sim->setup.templates.size())
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'n_templates' is " + std::to_string(n_templates) +
                                     ", but " + std::to_string(sim->setup.templates.size()) + " templates are defined");
  FPK_TRY(need_finite(fn, spacing, "spacing", 0.0, false));
  if (!sim->bodies.empty())
    return fail(FPK_ERR_STATE, std::string(fn) + ": bodies were already added by fpk_sim_add_bodies; use one or the other");
  if (sim->blend())
    return fail(FPK_ERR_STATE, std::string(fn) + ": the blend (fpk_sim_set_blend) places the bodies; a blend is its own start");
  return guard(fn, [&] {
    auto r = std::make_unique<LatticeRequest>();
    int64_t total = 0;
    for (int64_t k = 0; k < n_templates; ++k) {
      if (counts[k] < 0 || counts[k] > 100000000)
        return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'counts' has " + std::to_string(counts[k]) +
                                         " bodies for template " + std::to_string(k) + " (must be in 0..100000000)");
      total += counts[k];
      r->counts.push_back(static_cast<int>(counts[k]));
    }
    if (total == 0) return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'counts' adds no bodies");
    r->spacing = spacing;
    r->random_orientations = random_orientations != 0;
    sim->lattice = std::move(r);
    return FPK_OK;
  });
}

fpk_status fpk_sim_set_box(fpk_sim* sim, double side) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  FPK_TRY(need_finite(__func__, side, "side", 0.0, true));
  sim->box = side;
  return FPK_OK;
}

fpk_status fpk_sim_set_exponent(fpk_sim* sim, int32_t n) {
  FPK_ENTRY;
  const char* fn = __func__;
  return set_param(fn, sim, [&] {
    return n >= 6 && n <= 400 ? FPK_OK : fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'n' must be in 6..400, got " + std::to_string(n));
  }, [&](fpk::Params& p) { p.n = n; });
}

fpk_status fpk_sim_set_temperature(fpk_sim* sim, double kT) {
  FPK_ENTRY;
  return set_param(__func__, sim, [&] { return need_finite("fpk_sim_set_temperature", kT, "kT", 0.0, true); },
                   [&](fpk::Params& p) { p.kT = kT; });
}

fpk_status fpk_sim_set_kappa(fpk_sim* sim, double kappa) {
  FPK_ENTRY;
  return set_param(__func__, sim, [&] { return need_finite("fpk_sim_set_kappa", kappa, "kappa", 0.0, false); },
                   [&](fpk::Params& p) { p.kappa = kappa; });
}

fpk_status fpk_sim_set_pressure_star(fpk_sim* sim, double p_star) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  FPK_TRY(need_finite(__func__, p_star, "p_star", 0.0, true));
  sim->setup.pressure = fpk::GivenPressure{fpk::PressureKey::PStar, p_star};
  return FPK_OK;
}

fpk_status fpk_sim_set_beta_pressure(fpk_sim* sim, double beta_p) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  FPK_TRY(need_finite(__func__, beta_p, "beta_p", 0.0, true));
  sim->setup.pressure = fpk::GivenPressure{fpk::PressureKey::BetaP, beta_p};
  return FPK_OK;
}

fpk_status fpk_sim_set_constant_volume(fpk_sim* sim) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  sim->setup.pressure.reset();
  return FPK_OK;
}

fpk_status fpk_sim_set_timestep(fpk_sim* sim, double dt) {
  FPK_ENTRY;
  return set_param(__func__, sim, [&] { return need_finite("fpk_sim_set_timestep", dt, "dt", 0.0, true); },
                   [&](fpk::Params& p) { p.dt = dt; });
}

fpk_status fpk_sim_set_tau_p(fpk_sim* sim, double tau_p) {
  FPK_ENTRY;
  return set_param(__func__, sim, [&] { return need_finite("fpk_sim_set_tau_p", tau_p, "tau_p", 0.0, true); },
                   [&](fpk::Params& p) { p.tau_p = tau_p; });
}

fpk_status fpk_sim_set_seed(fpk_sim* sim, uint64_t seed) {
  FPK_ENTRY;
  return set_param(__func__, sim, [] { return FPK_OK; }, [&](fpk::Params& p) { p.seed = seed; });
}

fpk_status fpk_sim_set_cutoff(fpk_sim* sim, int32_t mode, double r_cut) {
  FPK_ENTRY;
  const char* fn = __func__;
  return set_param(fn, sim, [&] {
    if (mode != FPK_CUTOFF_GLOBAL && mode != FPK_CUTOFF_PER_PAIR)
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'mode' must be FPK_CUTOFF_GLOBAL (0) or FPK_CUTOFF_PER_PAIR (1), got " + std::to_string(mode));
    FPK_TRY(need_finite(fn, r_cut, "r_cut", 0.0, false));
    if (mode == FPK_CUTOFF_PER_PAIR && r_cut != 0.0)
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'r_cut' must be 0 with FPK_CUTOFF_PER_PAIR (r_c,ij = 2 d_ij), got " + show(r_cut));
    return FPK_OK;
  }, [&](fpk::Params& p) {
    p.cutoff_mode = mode == FPK_CUTOFF_PER_PAIR ? fpk::CutoffMode::PerPair : fpk::CutoffMode::Global;
    p.r_cut = r_cut;
  });
}

fpk_status fpk_sim_set_integrator(fpk_sim* sim, int32_t integrator) {
  FPK_ENTRY;
  const char* fn = __func__;
  return set_param(fn, sim, [&] {
    if (integrator == FPK_INTEGRATOR_NO_SQUISH || integrator == FPK_INTEGRATOR_FINCHAM) return FPK_OK;
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'integrator' must be FPK_INTEGRATOR_NO_SQUISH (0) or FPK_INTEGRATOR_FINCHAM (1), got " + std::to_string(integrator));
  }, [&](fpk::Params& p) {
    p.integrator = integrator == FPK_INTEGRATOR_FINCHAM ? fpk::Integrator::FinchamLeapfrog : fpk::Integrator::NoSquishVerlet;
  });
}

fpk_status fpk_sim_set_volume_convention(fpk_sim* sim, int32_t convention) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  if (convention != FPK_VOLUME_HULL && convention != FPK_VOLUME_UNION)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'convention' must be FPK_VOLUME_HULL (0) or FPK_VOLUME_UNION (1), got " +
                                     std::to_string(convention));
  sim->setup.volume = convention == FPK_VOLUME_UNION ? fpk::VolumeConvention::Union : fpk::VolumeConvention::Hull;
  return FPK_OK;
}

fpk_status fpk_sim_set_compression(fpk_sim* sim, int32_t mode, int64_t steps) {
  FPK_ENTRY;
  const char* fn = __func__;
  return set_param(fn, sim, [&] {
    if (mode != FPK_COMPRESSION_OFF && mode != FPK_COMPRESSION_AUTO && mode != FPK_COMPRESSION_RAMP)
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'mode' must be FPK_COMPRESSION_OFF (0), FPK_COMPRESSION_AUTO (1) or FPK_COMPRESSION_RAMP (2), got " + std::to_string(mode));
    if (steps < 0 || steps > 1000000000000000LL)
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'steps' must be in 0..10^15 (0 = 20 tau_p / dt), got " + std::to_string(steps));
    if (mode == FPK_COMPRESSION_OFF && steps != 0)
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'steps' must be 0 with FPK_COMPRESSION_OFF, got " + std::to_string(steps));
    return FPK_OK;
  }, [&](fpk::Params& p) {
    p.compression = static_cast<fpk::CompressionMode>(mode);
    p.compression_steps = static_cast<uint64_t>(steps);
  });
}

fpk_status fpk_sim_set_skin(fpk_sim* sim, double skin) {
  FPK_ENTRY;
  return set_param(__func__, sim,
                   [&] { return skin == FPK_SKIN_AUTO ? FPK_OK : need_finite("fpk_sim_set_skin", skin, "skin", 0.0, false); },
                   [&](fpk::Params& p) { p.skin = skin == FPK_SKIN_AUTO ? fpk::kAutoSkin : skin; });
}

fpk_status fpk_sim_set_threads(fpk_sim* sim, int32_t threads) {
  FPK_ENTRY;
  FPK_TRY(need_pointer(__func__, sim, "sim"));
  if (!fpk::thread_count_problem(threads).empty())
    return fail(FPK_ERR_INVALID, std::string(__func__) + ": argument 'threads' " + fpk::thread_count_problem(threads));
  return guard(__func__, [&] {
    if (sim->sim) sim->sim->set_threads(threads);
    else sim->setup.params.threads = threads;
    return FPK_OK;
  });
}

}  // extern "C"
