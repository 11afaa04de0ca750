// What sits behind the opaque fpk_sim handle, and the one guard that turns every C++ exception into a
// status and a thread-local message. Internal to the C ABI; never installed.
#pragma once

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "fillerpack.h"
#include "force/pair_forces.h"
#include "math/error.h"
#include "model/setup_builder.h"
#include "model/system.h"
#include "sim/simulation.h"

struct LatticeRequest {
  std::vector<int> counts;
  double spacing = 0.0;
  bool random_orientations = false;
};

struct fpk_sim {
  // The setup, until start. Templates are kept as asked for: their sizes depend on n and kT, which may be set
  // later, so build_setup sizes them at start. The start is filled in then from the placement calls below.
  fpk::SetupDescription setup;
  std::vector<fpk::Body> bodies;            // fpk_sim_add_bodies
  std::unique_ptr<LatticeRequest> lattice;  // fpk_sim_place_on_lattice
  double box = 0.0;                         // fpk_sim_set_box, for the bodies added
  double blend_start_packing_fraction = 0.1;  // fpk_sim_set_blend (which sets setup.blend.bodies > 0)
  std::vector<fpk::ComponentPlan> components;  // after start: what the blend's components became
  // After start.
  std::unique_ptr<fpk::Simulation> sim;
  // fpk_sim_set_blend was called: the blend is the start.
  bool blend() const { return setup.blend.bodies > 0; }
};

namespace fpk_capi {

std::string& last_error();

inline fpk_status fail(fpk_status s, const std::string& msg) {
  last_error() = msg;
  return s;
}

template <class F>
fpk_status guard(const char* fn, F&& body) noexcept {
  try {
    last_error().clear();
    return body();
  } catch (const fpk::NumericError& e) {  // OverflowError, GuardError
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

inline std::string show(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Validation helpers: each returns FPK_OK or fails with a message naming the argument.
fpk_status need_pointer(const char* fn, const void* p, const char* name);
fpk_status need_setup(const char* fn, const fpk_sim* sim);    // not yet started
fpk_status need_started(const char* fn, const fpk_sim* sim);  // started
fpk_status need_finite(const char* fn, double v, const char* name, double lo, bool lo_open);
fpk_status need_buffer(const char* fn, const void* buf, int64_t len, int64_t needed, const char* what);

}  // namespace fpk_capi

// First statement of every entry point: fpk_last_error() is "" after a successful call, whatever
// the path through the function.
#define FPK_ENTRY fpk_capi::last_error().clear()

// Early return on a failed check.
#define FPK_TRY(expr)                     \
  do {                                    \
    const fpk_status fpk_s_ = (expr);     \
    if (fpk_s_ != FPK_OK) return fpk_s_;  \
  } while (0)
