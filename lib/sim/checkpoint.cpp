// Checkpoint file of a Simulation: everything needed to continue bit for bit
// (scene, parameters, state, and the forces the next Verlet half kick uses).
// Format version 2 (version 1 had no compression protocol: its mode and length after the parameters, the
// plan after the last pressure); other versions are refused with a message. The container (magic, version, length, checksum, atomic
// write) is io/binary_file.h.
#include <cmath>

#include "io/binary_file.h"
#include "math/error.h"
#include "sim/simulation.h"

namespace fpk {

namespace {

constexpr char kMagic[8] = {'F', 'P', 'K', 'C', 'K', 'P', 'T', '1'};
constexpr uint32_t kVersion = 2;

void put(BinaryWriter& w, const Vec3& v) {
  w.put_double(v.x);
  w.put_double(v.y);
  w.put_double(v.z);
}
void put(BinaryWriter& w, const Quat& q) {
  w.put_double(q.w);
  w.put_double(q.x);
  w.put_double(q.y);
  w.put_double(q.z);
}
Vec3 get_vec3(BinaryReader& r) {
  Vec3 v;
  v.x = r.get_double();
  v.y = r.get_double();
  v.z = r.get_double();
  return v;
}
Quat get_quat(BinaryReader& r) {
  Quat q;
  q.w = r.get_double();
  q.x = r.get_double();
  q.y = r.get_double();
  q.z = r.get_double();
  return q;
}
uint64_t get_count(BinaryReader& r, uint64_t bytes_each, const char* what) {
  const uint64_t n = r.get_u64();
  if (bytes_each > 0 && n > r.remaining() / bytes_each)
    throw IoError(std::string("checkpoint: ") + what + " count " + std::to_string(n) + " exceeds the file size");
  return n;
}

}  // namespace

void Simulation::save_checkpoint(const std::string& path) const {
  BinaryWriter w;
  const Params& p = par_;
  w.put_i32(p.n);
  w.put_u64(p.n_overrides.size());
  for (const ExponentOverride& o : p.n_overrides) {
    w.put_i32(o.type_a);
    w.put_i32(o.type_b);
    w.put_i32(o.n);
  }
  for (double v : {p.kT, p.kappa, p.dt, p.pressure, p.tau_p, p.skin, p.r_cut}) w.put_double(v);
  w.put_i32(p.constant_pressure ? 1 : 0);
  w.put_u64(p.seed);
  w.put_i32(p.threads);
  w.put_i32(static_cast<int32_t>(p.cutoff_mode));
  w.put_i32(static_cast<int32_t>(p.integrator));
  w.put_i32(p.compute_energy ? 1 : 0);
  w.put_i32(static_cast<int32_t>(p.compression));
  w.put_u64(p.compression_steps);

  w.put_u64(sys_.types.size());
  for (const SphereType& t : sys_.types) {
    w.put_string(t.name);
    w.put_double(t.sigma);
    w.put_double(t.epsilon);
    w.put_double(t.mass);
  }
  w.put_u64(sys_.templates.size());
  for (const BodyTemplate& t : sys_.templates) {
    w.put_string(t.name);
    w.put_u64(t.sphere_types.size());
    for (size_t k = 0; k < t.sphere_types.size(); ++k) {
      w.put_i32(t.sphere_types[k]);
      put(w, t.positions[k]);
    }
    w.put_double(t.mass);
    put(w, t.inertia);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) w.put_double(t.input_to_principal.m[a][b]);
    w.put_double(t.particle_volume);
    w.put_double(t.size_volume);
  }
  w.put_u64(sys_.step);
  w.put_double(sys_.box);
  w.put_double(sys_.eta);
  w.put_u64(body_count_);
  for_each_body([&](const Body& b, const Vec3& force, const Vec3& torque) {
    w.put_i32(b.templ);
    put(w, b.R);
    put(w, b.P);
    put(w, b.q);
    put(w, b.pi);
    put(w, force);
    put(w, torque);
  });
  w.put_double(loads_.virial);
  w.put_double(loads_.energy);
  w.put_double(last_pressure_);
  const CompressionPlan& c = compression_;
  w.put_i32(c.planned ? 1 : 0);
  w.put_i32(c.ramp ? 1 : 0);
  w.put_u64(c.steps);
  for (double v : {c.p_start, c.p_from, c.p_to}) w.put_double(v);
  w.write_atomically(path, kMagic, kVersion);
}

std::unique_ptr<Simulation> Simulation::load_checkpoint(const std::string& path, int threads) {
  BinaryReader r = BinaryReader::open(path, kMagic, kVersion);
  Params p;
  p.n = r.get_i32();
  const uint64_t no = get_count(r, 12, "exponent override");
  for (uint64_t k = 0; k < no; ++k) {
    ExponentOverride o;
    o.type_a = r.get_i32();
    o.type_b = r.get_i32();
    o.n = r.get_i32();
    p.n_overrides.push_back(o);
  }
  for (double* v : {&p.kT, &p.kappa, &p.dt, &p.pressure, &p.tau_p, &p.skin, &p.r_cut}) *v = r.get_double();
  p.constant_pressure = r.get_i32() != 0;
  p.seed = r.get_u64();
  p.threads = r.get_i32();
  const int32_t cutoff_mode = r.get_i32(), integrator = r.get_i32();
  if (cutoff_mode < 0 || cutoff_mode > 1) throw IoError("checkpoint '" + path + "': unknown cutoff mode " + std::to_string(cutoff_mode));
  if (integrator < 0 || integrator > 1) throw IoError("checkpoint '" + path + "': unknown integrator " + std::to_string(integrator));
  p.cutoff_mode = static_cast<CutoffMode>(cutoff_mode);
  p.integrator = static_cast<Integrator>(integrator);
  p.compute_energy = r.get_i32() != 0;
  const int32_t compression = r.get_i32();
  if (compression < 0 || compression > 2)
    throw IoError("checkpoint '" + path + "': unknown compression mode " + std::to_string(compression));
  p.compression = static_cast<CompressionMode>(compression);
  p.compression_steps = r.get_u64();
  if (threads > 0) p.threads = threads;

  System s;
  const uint64_t nt = get_count(r, 32, "sphere type");
  for (uint64_t k = 0; k < nt; ++k) {
    SphereType t;
    t.name = r.get_string();
    t.sigma = r.get_double();
    t.epsilon = r.get_double();
    t.mass = r.get_double();
    s.types.push_back(t);
  }
  const uint64_t ntp = get_count(r, 8, "template");
  for (uint64_t k = 0; k < ntp; ++k) {
    BodyTemplate t;
    t.name = r.get_string();
    const uint64_t ns = get_count(r, 28, "template sphere");
    for (uint64_t j = 0; j < ns; ++j) {
      t.sphere_types.push_back(r.get_i32());
      t.positions.push_back(get_vec3(r));
      if (t.sphere_types.back() < 0 || t.sphere_types.back() >= static_cast<int>(nt))
        throw IoError("checkpoint '" + path + "': template '" + t.name + "' names an unknown sphere type");
    }
    t.mass = r.get_double();
    t.inertia = get_vec3(r);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) t.input_to_principal.m[a][b] = r.get_double();
    t.particle_volume = r.get_double();
    t.size_volume = r.get_double();
    if (t.sphere_types.empty() || !(t.mass > 0.0) || !std::isfinite(t.mass))
      throw IoError("checkpoint '" + path + "': template '" + t.name + "' is empty or has no mass");
    // A corrupt-but-checksummed file must not reach the neighbour search with NaN geometry.
    bool finite = std::isfinite(t.inertia.x) && std::isfinite(t.inertia.y) && std::isfinite(t.inertia.z) &&
                  std::isfinite(t.particle_volume) && std::isfinite(t.size_volume);
    for (const Vec3& p : t.positions) finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) finite = finite && std::isfinite(t.input_to_principal.m[a][b]);
    if (!finite) throw IoError("checkpoint '" + path + "': template '" + t.name + "' has a non-finite value");
    s.templates.push_back(std::move(t));
  }
  s.step = r.get_u64();
  s.box = r.get_double();
  s.eta = r.get_double();
  const uint64_t nb = get_count(r, 4 + 8 * 20, "body");
  BodyLoads loads;
  for (uint64_t i = 0; i < nb; ++i) {
    Body b;
    b.templ = r.get_i32();
    b.R = get_vec3(r);
    b.P = get_vec3(r);
    b.q = get_quat(r);
    b.pi = get_quat(r);
    loads.force.push_back(get_vec3(r));
    loads.torque.push_back(get_vec3(r));
    s.bodies.push_back(b);
  }
  loads.virial = r.get_double();
  loads.energy = r.get_double();
  const double last_pressure = r.get_double();
  CompressionPlan plan;
  plan.planned = r.get_i32() != 0;
  plan.ramp = r.get_i32() != 0;
  plan.steps = r.get_u64();
  plan.p_start = r.get_double();
  plan.p_from = r.get_double();
  plan.p_to = r.get_double();
  r.expect_end();
  // A ramp must reach p_eq from a positive start: a corrupt-but-checksummed plan must not feed det_pow garbage.
  if (plan.ramp && !(plan.steps > 0 && plan.p_from > 0.0 && std::isfinite(plan.p_from) && plan.p_to == p.pressure))
    throw IoError("checkpoint '" + path + "': inconsistent compression plan");
  try {
    std::unique_ptr<Simulation> sim(new Simulation(std::move(s), std::move(p), &loads));
    sim->last_pressure_ = last_pressure;
    sim->compression_ = plan;
    return sim;
  } catch (const Error& e) {
    throw IoError("checkpoint '" + path + "': " + e.what());
  }
}

}  // namespace fpk
