// The C ABI's blends: components with size distributions, sampled at start (model/components.h), and what their
// samples became. Setup calls check that the simulation has not started; the queries, that it has.
#include "handle.h"
#include "model/size_distribution.h"

using namespace fpk_capi;

namespace {

// The distribution of psd_form from psd[0 .. len), or a failure naming what is wrong; *origin says how a fit was
// made.
fpk_status distribution_of(const char* fn, int32_t form, const double* psd, int64_t len,
                           std::vector<fpk::SizeDistribution>& out, std::string& origin) {
  // A value is read only once the length holds for the form (the caller's array may be shorter otherwise).
  auto need_finite_values = [&] {
    for (int64_t k = 0; k < len; ++k)
      if (!std::isfinite(psd[k]))
        return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'psd' has a non-finite value at " + std::to_string(k));
    return FPK_OK;
  };
  auto need_len = [&](int64_t n, const char* what) {
    if (len == n) return need_finite_values();
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'psd_len' is " + std::to_string(len) + ", but form " +
                                     std::to_string(form) + " takes " + std::to_string(n) + " values (" + what + ")");
  };
  switch (form) {
    case FPK_PSD_LOG_NORMAL:
      FPK_TRY(need_len(2, "median, geometric standard deviation"));
      out.push_back(fpk::SizeDistribution::log_normal(psd[0], psd[1]));
      return FPK_OK;
    case FPK_PSD_ROSIN_RAMMLER:
      FPK_TRY(need_len(2, "characteristic size, spread"));
      out.push_back(fpk::SizeDistribution::rosin_rammler(psd[0], psd[1]));
      return FPK_OK;
    case FPK_PSD_POWER_LAW:
      FPK_TRY(need_len(3, "d_min, d_max, exponent"));
      out.push_back(fpk::SizeDistribution::power_law(psd[0], psd[1], psd[2]));
      return FPK_OK;
    case FPK_PSD_QUANTILES_LOG_NORMAL:
    case FPK_PSD_QUANTILES_ROSIN_RAMMLER: {
      FPK_TRY(need_len(3, "d10, d50, d90"));
      const fpk::QuantileFit f = fpk::fit_quantiles(psd[0], psd[1], psd[2], form == FPK_PSD_QUANTILES_LOG_NORMAL
                                                                                ? fpk::SizeDistribution::Form::LogNormal
                                                                                : fpk::SizeDistribution::Form::RosinRammler);
      origin = "fitted to d10 " + show(psd[0]) + ", d50 " + show(psd[1]) + ", d90 " + show(psd[2]) + " (residual " +
               show(f.residual) + ")";
      out.push_back(f.psd);
      return FPK_OK;
    }
    case FPK_PSD_TABLE: {
      FPK_TRY(need_finite_values());  // its length is the caller's: the values are checked before the shape
      if (len < 3 || len % 2 == 0)
        return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'psd_len' is " + std::to_string(len) +
                                         ", but a table of n bins takes n + 1 edges and n percents (2n + 1 values, n >= 1)");
      const int64_t n = (len - 1) / 2;
      out.push_back(fpk::SizeDistribution::table(std::vector<double>(psd, psd + n + 1),
                                                 std::vector<double>(psd + n + 1, psd + len)));
      return FPK_OK;
    }
    default:
      return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'psd_form' is " + std::to_string(form) +
                                       " (FPK_PSD_LOG_NORMAL .. FPK_PSD_TABLE, 0..5)");
  }
}

fpk_status need_component(const char* fn, const fpk_sim* sim, int32_t component) {
  FPK_TRY(need_started(fn, sim));
  if (component >= 0 && static_cast<size_t>(component) < sim->components.size()) return FPK_OK;
  return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'component' is " + std::to_string(component) + ", but " +
                                   std::to_string(sim->components.size()) + " components were sampled");
}

}  // namespace

extern "C" {

fpk_status fpk_sim_add_component(fpk_sim* sim, const char* name, int32_t templ, int32_t psd_form, const double* psd,
                                 int64_t psd_len, double volume_fraction, double mass_fraction, double density,
                                 int32_t* component) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  FPK_TRY(need_pointer(fn, name, "name"));
  FPK_TRY(need_pointer(fn, psd, "psd"));
  FPK_TRY(need_pointer(fn, component, "component"));
  if (templ < 0 || static_cast<size_t>(templ) >= sim->setup.templates.size())
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'templ' is " + std::to_string(templ) + ", but " +
                                     std::to_string(sim->setup.templates.size()) + " templates are defined");
  if (psd_len < 1 || psd_len > 100001)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'psd_len' is " + std::to_string(psd_len) + " (1..100001)");
  FPK_TRY(need_finite(fn, volume_fraction, "volume_fraction", 0.0, false));
  FPK_TRY(need_finite(fn, mass_fraction, "mass_fraction", 0.0, false));
  FPK_TRY(need_finite(fn, density, "density", 0.0, false));
  if ((volume_fraction > 0.0) == (mass_fraction > 0.0))
    return fail(FPK_ERR_INVALID, std::string(fn) + ": give the amount as 'volume_fraction' or as 'mass_fraction' (> 0), "
                                                   "the other 0; got " + show(volume_fraction) + " and " + show(mass_fraction));
  if (volume_fraction > 1.0 || mass_fraction > 1.0)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": a fraction must be in (0, 1]");
  if (mass_fraction > 0.0 && !(density > 0.0))
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'density' must be > 0 with a mass fraction");
  return guard(fn, [&] {
    std::vector<fpk::SizeDistribution> d;
    std::string origin;
    FPK_TRY(distribution_of(fn, psd_form, psd, psd_len, d, origin));
    fpk::ComponentSpec c{name, sim->setup.templates[templ], d.front(), volume_fraction, mass_fraction, density, origin};
    sim->setup.blend.components.push_back(std::move(c));
    *component = static_cast<int32_t>(sim->setup.blend.components.size() - 1);
    return FPK_OK;
  });
}

fpk_status fpk_sim_set_blend(fpk_sim* sim, int64_t bodies, int32_t classes, double fine_tail, double coarse_tail,
                             int32_t keep_fine_tail, double start_packing_fraction) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_setup(fn, sim));
  if (bodies < 1 || bodies > 100000000)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'bodies' is " + std::to_string(bodies) + " (1..100000000)");
  if (classes < 0 || classes > 256)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'classes' is " + std::to_string(classes) + " (0 = auto, or 1..256)");
  FPK_TRY(need_finite(fn, fine_tail, "fine_tail", 0.0, false));
  FPK_TRY(need_finite(fn, coarse_tail, "coarse_tail", 0.0, false));
  if (fine_tail > 0.2 || coarse_tail > 0.2)
    return fail(FPK_ERR_INVALID, std::string(fn) + ": the tails must be in 0..0.2, got " + show(fine_tail) + " and " + show(coarse_tail));
  FPK_TRY(need_finite(fn, start_packing_fraction, "start_packing_fraction", 0.0, false));
  if (!(start_packing_fraction < 1.0))
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'start_packing_fraction' must be < 1 (0 = 0.1)");
  if (sim->lattice || !sim->bodies.empty())
    return fail(FPK_ERR_STATE, std::string(fn) + ": bodies were already placed (fpk_sim_place_on_lattice or "
                                                 "fpk_sim_add_bodies); a blend is its own start");
  fpk::BlendSpec& b = sim->setup.blend;
  b.bodies = static_cast<size_t>(bodies);
  b.sampling.classes = classes;
  b.sampling.fine_tail = fine_tail;
  b.sampling.coarse_tail = coarse_tail;
  b.sampling.keep_fine_tail = keep_fine_tail != 0;
  sim->blend_start_packing_fraction = start_packing_fraction > 0.0 ? start_packing_fraction : 0.1;
  return FPK_OK;
}

fpk_status fpk_sim_component_count(const fpk_sim* sim, int32_t* components) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  FPK_TRY(need_pointer(__func__, components, "components"));
  *components = static_cast<int32_t>(sim->components.size());
  return FPK_OK;
}

fpk_status fpk_sim_component_class_count(const fpk_sim* sim, int32_t component, int64_t* classes) {
  FPK_ENTRY;
  FPK_TRY(need_component(__func__, sim, component));
  FPK_TRY(need_pointer(__func__, classes, "classes"));
  *classes = static_cast<int64_t>(sim->components[component].sample.classes.size());
  return FPK_OK;
}

fpk_status fpk_sim_component_class(const fpk_sim* sim, int32_t component, int64_t cls, double* diameter,
                                   int64_t* bodies, double* share_asked, double* share_given, int32_t* templ) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_component(fn, sim, component));
  const fpk::ComponentPlan& c = sim->components[component];
  if (cls < 0 || static_cast<size_t>(cls) >= c.sample.classes.size())
    return fail(FPK_ERR_INVALID, std::string(fn) + ": argument 'cls' is " + std::to_string(cls) + ", but component " +
                                     std::to_string(component) + " has " + std::to_string(c.sample.classes.size()) + " classes");
  FPK_TRY(need_pointer(fn, diameter, "diameter"));
  FPK_TRY(need_pointer(fn, bodies, "bodies"));
  FPK_TRY(need_pointer(fn, share_asked, "share_asked"));
  FPK_TRY(need_pointer(fn, share_given, "share_given"));
  FPK_TRY(need_pointer(fn, templ, "templ"));
  const fpk::SizeClass& k = c.sample.classes[cls];
  *diameter = k.diameter;
  *bodies = static_cast<int64_t>(k.count);
  *share_asked = k.share_asked;
  *share_given = k.share_given;
  *templ = c.class_template[cls];
  return FPK_OK;
}

fpk_status fpk_sim_component_sample(const fpk_sim* sim, int32_t component, double* fine_tail, double* coarse_tail,
                                    double* ks_distance, double* volume_share) {
  FPK_ENTRY;
  const char* fn = __func__;
  FPK_TRY(need_component(fn, sim, component));
  FPK_TRY(need_pointer(fn, fine_tail, "fine_tail"));
  FPK_TRY(need_pointer(fn, coarse_tail, "coarse_tail"));
  FPK_TRY(need_pointer(fn, ks_distance, "ks_distance"));
  FPK_TRY(need_pointer(fn, volume_share, "volume_share"));
  const fpk::ComponentPlan& c = sim->components[component];
  *fine_tail = c.sample.fine_tail;
  *coarse_tail = c.sample.coarse_tail;
  *ks_distance = c.sample.ks_distance;
  *volume_share = c.volume_share_given;
  return FPK_OK;
}

}  // extern "C"
