// Creating, starting, saving and destroying simulations.
#include "handle.h"
#include "io/scene_file.h"
#include "model/setup_builder.h"

using namespace fpk_capi;

namespace {

// The start build_setup reads, from fpk_sim_place_on_lattice or fpk_sim_add_bodies and fpk_sim_set_box.
fpk::StartSpec start_of(const fpk_sim& h) {
  fpk::StartSpec start;
  if (h.blend()) {
    if (h.setup.blend.components.empty()) throw fpk::Error("fpk_sim_set_blend was called, but no component was added (fpk_sim_add_component)");
    start.kind = fpk::StartSpec::Kind::Random;
    start.counts.assign(h.setup.templates.size(), 0);  // the components' own templates are only their shapes
    start.packing_fraction = h.blend_start_packing_fraction;
    return start;
  }
  if (!h.setup.blend.components.empty()) throw fpk::Error("components were added but no blend sampled: call fpk_sim_set_blend");
  if (h.lattice) {
    if (h.lattice->counts.size() != h.setup.templates.size())
      throw fpk::Error("fpk_sim_place_on_lattice was given " + std::to_string(h.lattice->counts.size()) +
                       " counts, but there are " + std::to_string(h.setup.templates.size()) + " templates");
    start.kind = fpk::StartSpec::Kind::Lattice;
    start.counts = h.lattice->counts;
    start.lattice_spacing = h.lattice->spacing;  // 0: 2 x the largest particle
    start.random_orientations = h.lattice->random_orientations;
    return start;
  }
  if (h.bodies.empty()) throw fpk::Error("no bodies: call fpk_sim_add_bodies or fpk_sim_place_on_lattice");
  if (!(h.box > 0)) throw fpk::Error("no box: call fpk_sim_set_box before start when bodies are placed by fpk_sim_add_bodies");
  start.kind = fpk::StartSpec::Kind::Given;
  start.box = h.box;
  start.bodies = h.bodies;
  return start;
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
    h->components = std::move(sc.components);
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
  if (threads > fpk::kMaxThreads)  // 0 or less: the checkpoint's own count
    return fail(FPK_ERR_INVALID, std::string(__func__) + ": argument 'threads' " + fpk::thread_count_problem(threads));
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
    if (sim->setup.types.empty()) throw fpk::Error("no sphere types: call fpk_sim_add_sphere_type first");
    if (sim->setup.templates.empty()) throw fpk::Error("no body templates: add a sphere, cube or cluster template first");
    fpk::SetupDescription description = sim->setup;
    description.start = start_of(*sim);
    fpk::BuiltSetup built = fpk::build_setup(description);
    if (description.pressure && description.pressure->key == fpk::PressureKey::PStar && !(built.size_volume_mean > 0))
      throw fpk::Error("p* needs the size volume of every template: give clusters a particle volume, or use fpk_sim_set_beta_pressure");
    sim->components = std::move(built.components);
    sim->sim = std::make_unique<fpk::Simulation>(std::move(built.system), std::move(built.params));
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
