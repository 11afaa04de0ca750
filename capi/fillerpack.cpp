// The C ABI over fpk::Simulation. One guard turns every exception into a status
// and a thread-local message; nothing throws across extern "C".
#include "fillerpack.h"

#include <exception>
#include <memory>
#include <new>
#include <string>

#include "force/pair_forces.h"
#include "io/error.h"
#include "io/scene_file.h"
#include "sim/simulation.h"

struct fpk_sim {
  std::unique_ptr<fpk::Simulation> sim;
};

namespace {

thread_local std::string last_error;

fpk_status fail(fpk_status s, const std::string& msg) {
  last_error = msg;
  return s;
}

template <class F>
fpk_status guard(const char* fn, F&& body) {
  try {
    last_error.clear();
    return body();
  } catch (const fpk::OverflowError& e) {
    return fail(FPK_ERR_NUMERIC, std::string(fn) + ": " + e.what());
  } catch (const fpk::IoError& e) {
    return fail(FPK_ERR_IO, std::string(fn) + ": " + e.what());
  } catch (const fpk::Error& e) {
    return fail(FPK_ERR_INVALID, std::string(fn) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(FPK_ERR_INTERNAL, std::string(fn) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(FPK_ERR_INTERNAL, std::string(fn) + ": " + e.what());
  } catch (...) {
    return fail(FPK_ERR_INTERNAL, std::string(fn) + ": unknown error");
  }
}

#define FPK_CHECK_NULL(p) \
  if (!(p)) return fail(FPK_ERR_NULL, std::string(__func__) + ": argument '" #p "' is NULL")

}  // namespace

extern "C" {

const char* fpk_version(void) { return FPK_VERSION_STRING; }
int32_t fpk_abi_version(void) { return FPK_ABI_VERSION; }
const char* fpk_last_error(void) { return last_error.c_str(); }

fpk_status fpk_sim_from_scene(const char* path, fpk_sim** out) {
  FPK_CHECK_NULL(path);
  FPK_CHECK_NULL(out);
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
  FPK_CHECK_NULL(path);
  FPK_CHECK_NULL(out);
  *out = nullptr;
  return guard(__func__, [&] {
    auto h = std::make_unique<fpk_sim>();
    h->sim = fpk::Simulation::load_checkpoint(path, threads > 0 ? threads : 0);
    *out = h.release();
    return FPK_OK;
  });
}

void fpk_sim_destroy(fpk_sim* sim) { delete sim; }

fpk_status fpk_sim_run(fpk_sim* sim, int64_t steps) {
  FPK_CHECK_NULL(sim);
  if (steps < 0) return fail(FPK_ERR_INVALID, "fpk_sim_run: argument 'steps' must be >= 0, got " + std::to_string(steps));
  return guard(__func__, [&] {
    sim->sim->run(static_cast<uint64_t>(steps));
    return FPK_OK;
  });
}

fpk_status fpk_sim_save_checkpoint(const fpk_sim* sim, const char* path) {
  FPK_CHECK_NULL(sim);
  FPK_CHECK_NULL(path);
  return guard(__func__, [&] {
    sim->sim->save_checkpoint(path);
    return FPK_OK;
  });
}

fpk_status fpk_sim_step(const fpk_sim* sim, int64_t* step) {
  FPK_CHECK_NULL(sim);
  FPK_CHECK_NULL(step);
  *step = static_cast<int64_t>(sim->sim->system().step);
  return FPK_OK;
}

fpk_status fpk_sim_packing_fraction(const fpk_sim* sim, double* xi) {
  FPK_CHECK_NULL(sim);
  FPK_CHECK_NULL(xi);
  return guard(__func__, [&] {
    *xi = sim->sim->observables().packing_fraction;
    return FPK_OK;
  });
}

fpk_status fpk_sim_state_hash(const fpk_sim* sim, uint64_t* hash) {
  FPK_CHECK_NULL(sim);
  FPK_CHECK_NULL(hash);
  *hash = sim->sim->state_hash();
  return FPK_OK;
}

}  // extern "C"
