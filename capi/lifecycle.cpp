// Creating, starting, saving and destroying simulations.
#include <algorithm>

#include "handle.h"
#include "io/scene_file.h"
#include "model/initial_config.h"
#include "model/reduced_pressure.h"
#include "model/shapes.h"
#include "model/sizes.h"

using namespace fpk_capi;

namespace {

// Builds the templates from the requests with the final n and kT, exactly as the scene parser does,
// so a scene and the same setup through these calls give the same bits.
void build_templates(const fpk_sim& h, fpk::System& sys, std::vector<double>& largest_size) {
  std::vector<double> d_of_template;
  for (const TemplateRequest& r : h.templates) {
    fpk::BodyTemplate t;
    double d = 0.0, size = 0.0;
    if (r.kind == TemplateRequest::Kind::Cluster) {
      t = fpk::make_body_template("cluster", r.types, r.positions, sys.types);
      t.particle_volume = r.particle_volume;
      for (size_t k = 0; k < t.positions.size(); ++k) {
        const fpk::SphereType& st = sys.types[t.sphere_types[k]];
        const double dk = fpk::bh_diameter(st.sigma, st.epsilon, h.params.n, h.params.kT);
        size = std::max(size, 2.0 * fpk::norm(t.positions[k]) + dk);
        d = std::max(d, dk);
      }
    } else {
      const fpk::SphereType& st = sys.types[r.type];
      d = fpk::bh_diameter(st.sigma, st.epsilon, h.params.n, h.params.kT);
      if (r.kind == TemplateRequest::Kind::Sphere) {
        t = fpk::make_sphere_template(r.type, d, sys.types);
        size = d;
      } else if (r.kind == TemplateRequest::Kind::Shape) {
        const double a = r.spacing > 0 ? r.spacing : fpk::contact_length(st.sigma, st.epsilon, h.params.n, h.params.kT);
        t = fpk::make_shape_template(r.shape, r.type, r.per_edge, a, d, sys.types, h.volume);
        size = fpk::shape_size(r.shape, r.per_edge, a, d);
      } else {
        const double a = r.spacing > 0 ? r.spacing : fpk::contact_length(st.sigma, st.epsilon, h.params.n, h.params.kT);
        t = fpk::make_cube_template(r.type, r.per_edge, a, r.hollow, d, sys.types, h.volume);
        size = fpk::cube_side(r.per_edge, a, d);
      }
    }
    sys.templates.push_back(t);
    d_of_template.push_back(d);
    largest_size.push_back(size);
  }
  fpk::assign_size_volumes(sys.templates, d_of_template);
}

void place_bodies(const fpk_sim& h, fpk::System& sys, const std::vector<double>& sizes) {
  if (h.lattice) {
    if (h.lattice->counts.size() != sys.templates.size())
      throw fpk::Error("fpk_sim_place_on_lattice was given " + std::to_string(h.lattice->counts.size()) +
                       " counts, but there are " + std::to_string(sys.templates.size()) + " templates");
    fpk::LatticeStart start;
    start.counts = h.lattice->counts;
    start.spacing = h.lattice->spacing > 0 ? h.lattice->spacing : 2.0 * *std::max_element(sizes.begin(), sizes.end());
    start.random_orientations = h.lattice->random_orientations;
    start.kT = h.params.kT;
    start.seed = h.params.seed;
    fpk::place_on_lattice(sys, start);
    return;
  }
  if (h.bodies.empty()) throw fpk::Error("no bodies: call fpk_sim_add_bodies or fpk_sim_place_on_lattice");
  if (!(h.box > 0)) throw fpk::Error("no box: call fpk_sim_set_box before start when bodies are placed by fpk_sim_add_bodies");
  sys.box = h.box;
  sys.bodies = h.bodies;
  for (fpk::Body& b : sys.bodies) {
    for (int k = 0; k < 3; ++k) b.R[k] -= h.box * std::floor(b.R[k] / h.box);
  }
  fpk::draw_momenta(sys, h.params.kT, h.params.seed);
}

}  // namespace

extern "C" {

const char* fpk_version(void) { return FPK_VERSION_STRING; }
int32_t fpk_abi_version(void) { return FPK_ABI_VERSION; }
const char* fpk_last_error(void) { return last_error().c_str(); }

fpk_status fpk_sim_create(fpk_sim** out) {
  FPK_ENTRY;
  FPK_TRY(need_pointer(__func__, out, "out"));
  *out = nullptr;
  return guard(__func__, [&] {
    *out = new fpk_sim();
    return FPK_OK;
  });
}

fpk_status fpk_sim_from_scene(const char* path, fpk_sim** out) {
  FPK_ENTRY;
  FPK_TRY(need_pointer(__func__, path, "path"));
  FPK_TRY(need_pointer(__func__, out, "out"));
  *out = nullptr;
  return guard(__func__, [&] {
    fpk::Scene sc = fpk::load_scene_file(path);
    auto h = std::make_unique<fpk_sim>();
    h->sim = std::make_unique<fpk::Simulation>(std::move(sc.system), std::move(sc.params));
    *out = h.release();
    return FPK_OK;
  });
}

fpk_status fpk_sim_from_checkpoint(const char* path, int32_t threads, fpk_sim** out) {
  FPK_ENTRY;
  FPK_TRY(need_pointer(__func__, path, "path"));
  FPK_TRY(need_pointer(__func__, out, "out"));
  *out = nullptr;
  if (threads > 1024) return fail(FPK_ERR_INVALID, std::string(__func__) + ": argument 'threads' must be <= 1024, got " + std::to_string(threads));
  return guard(__func__, [&] {
    auto h = std::make_unique<fpk_sim>();
    h->sim = fpk::Simulation::load_checkpoint(path, threads > 0 ? threads : 0);
    *out = h.release();
    return FPK_OK;
  });
}

void fpk_sim_destroy(fpk_sim* sim) { delete sim; }

fpk_status fpk_sim_start(fpk_sim* sim) {
  FPK_ENTRY;
  FPK_TRY(need_setup(__func__, sim));
  return guard(__func__, [&] {
    if (sim->types.empty()) throw fpk::Error("no sphere types: call fpk_sim_add_sphere_type first");
    if (sim->templates.empty()) throw fpk::Error("no body templates: add a sphere, cube or cluster template first");
    fpk::System sys;
    sys.types = sim->types;
    std::vector<double> sizes;
    build_templates(*sim, sys, sizes);
    place_bodies(*sim, sys, sizes);
    fpk::Params par = sim->params;
    par.constant_pressure = sim->pressure != PressureRequest::ConstantVolume;
    if (sim->pressure == PressureRequest::PStar) {
      const double s = fpk::mean_size_volume(sys);
      if (!(s > 0)) throw fpk::Error("p* needs the size volume of every template: give clusters a particle volume, or use fpk_sim_set_beta_pressure");
      const double beta_p = sim->pressure_value / s;
      par.pressure = beta_p * par.kT;
    } else if (sim->pressure == PressureRequest::BetaP) {
      par.pressure = sim->pressure_value * par.kT;
    }
    sim->sim = std::make_unique<fpk::Simulation>(std::move(sys), par);
    return FPK_OK;
  });
}

fpk_status fpk_sim_save_checkpoint(const fpk_sim* sim, const char* path) {
  FPK_ENTRY;
  FPK_TRY(need_started(__func__, sim));
  FPK_TRY(need_pointer(__func__, path, "path"));
  return guard(__func__, [&] {
    sim->sim->save_checkpoint(path);
    return FPK_OK;
  });
}

}  // extern "C"
