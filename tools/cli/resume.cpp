#include "resume.h"

#include <cctype>

#include "math/error.h"

namespace cli {

namespace {

template <class T>
void same(const std::string& what, const T& in_checkpoint, const T& in_scene, const std::string& checkpoint,
          const std::string& scene_path) {
  if (in_checkpoint == in_scene) return;
  throw fpk::Error("checkpoint '" + checkpoint + "' was not written from scene '" + scene_path + "': " + what +
                   " differs (checkpoint " + std::to_string(in_checkpoint) + ", scene " + std::to_string(in_scene) +
                   ")");
}

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string("-_./=:+,@%").find(c) != std::string::npos))
      plain = false;
  if (plain) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::unique_ptr<fpk::Simulation> load_checkpoint_for(const std::string& checkpoint, const fpk::Scene& sc,
                                                     const std::string& scene_path, int threads) {
  std::unique_ptr<fpk::Simulation> sim = fpk::Simulation::load_checkpoint(checkpoint, threads);
  const fpk::System& a = sim->system();
  const fpk::Params& p = sim->params();
  same("the number of bodies", a.bodies.size(), sc.system.bodies.size(), checkpoint, scene_path);
  same("the number of spheres", a.sphere_count(), sc.system.sphere_count(), checkpoint, scene_path);
  same("the number of body templates", a.templates.size(), sc.system.templates.size(), checkpoint, scene_path);
  same("the seed", p.seed, sc.params.seed, checkpoint, scene_path);
  same("the exponent n", p.n, sc.params.n, checkpoint, scene_path);
  same("dt", p.dt, sc.params.dt, checkpoint, scene_path);
  same("kT", p.kT, sc.params.kT, checkpoint, scene_path);
  same("kappa", p.kappa, sc.params.kappa, checkpoint, scene_path);
  same("the target pressure", p.pressure, sc.params.pressure, checkpoint, scene_path);
  return sim;
}

fpk::System initial_state_for(const std::string& checkpoint, const fpk::Scene& sc, const std::string& scene_path) {
  std::unique_ptr<fpk::Simulation> from;
  try {
    from = fpk::Simulation::load_checkpoint(checkpoint, 1);
  } catch (const fpk::Error& e) {
    throw fpk::Error(std::string("--initial-state: ") + e.what());
  }
  const fpk::System& a = from->system();
  const fpk::System& s = sc.system;
  auto differs = [&](const std::string& what) {
    return fpk::Error("--initial-state: checkpoint '" + checkpoint + "' does not hold the bodies of scene '" +
                      scene_path + "': " + what);
  };
  if (a.bodies.size() != s.bodies.size())
    throw differs(std::to_string(a.bodies.size()) + " bodies, the scene has " + std::to_string(s.bodies.size()));
  if (a.templates.size() != s.templates.size())
    throw differs(std::to_string(a.templates.size()) + " body templates, the scene has " +
                  std::to_string(s.templates.size()));
  for (size_t t = 0; t < s.templates.size(); ++t)
    if (a.templates[t].sphere_types != s.templates[t].sphere_types)
      throw differs("body template " + std::to_string(t) + " ('" + s.templates[t].name + "') has other spheres");
  for (size_t i = 0; i < s.bodies.size(); ++i)
    if (a.bodies[i].templ != s.bodies[i].templ)
      throw differs("body " + std::to_string(i) + " has template " + std::to_string(a.bodies[i].templ) +
                    ", the scene " + std::to_string(s.bodies[i].templ));
  fpk::System start = s;
  start.bodies = a.bodies;
  start.box = a.box;
  start.eta = a.eta;
  start.step = 0;  // a new run: its own step count, noise stream and equilibration
  return start;
}

std::string resume_command(const std::vector<std::string>& args) {
  std::string cmd = "fillerpack run";
  for (const std::string& a : args) cmd += " " + shell_quote(a);
  return cmd + " --resume";
}

}  // namespace cli
