// `fillerpack run`: steps a scene, writes its outputs on their schedules,
// checkpoints, and handles interruption and resumption.
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "commands.h"
#include "exit_codes.h"
#include "interrupt.h"
#include "io/scene_file.h"
#include "live_order.h"
#include "math/error.h"
#include "options.h"
#include "progress.h"
#include "report.h"
#include "resume.h"
#include "run_outputs.h"
#include "run_plan.h"
#include "samples.h"

namespace cli {

namespace {

// Everything a checkpoint consists of, in the order that keeps it consistent:
// outputs first (a resume cuts what runs ahead), the samples, then the
// checkpoint itself, which is what a resume trusts.
void save_state(const RunPlan& plan, const fpk::Simulation& sim, RunOutputs& outputs, const SummarySamples& samples) {
  outputs.flush();
  if (plan.checkpoint.empty()) return;
  samples.save(plan.samples, sim.system().step);
  sim.save_checkpoint(plan.checkpoint);
}

}  // namespace

int cmd_run(const std::vector<std::string>& args) {
  const RunOptions opt = parse_run_options(args);
  fpk::Scene sc = fpk::load_scene_file(opt.scene);
  const RunPlan plan = make_run_plan(opt, sc);

  std::unique_ptr<fpk::Simulation> sim;
  if (opt.resume) {
    sim = load_checkpoint_for(plan.checkpoint, sc, opt.scene, opt.threads);
    if (sim->system().step > plan.total_steps)
      throw fpk::Error("checkpoint '" + plan.checkpoint + "' is at step " + std::to_string(sim->system().step) +
                       ", past the run's " + std::to_string(plan.total_steps) + " steps");
  } else {
    if (opt.threads > 0) sc.params.threads = opt.threads;
    if (!opt.initial_state.empty()) {
      sc.system = initial_state_for(opt.initial_state, sc, opt.scene);
      // A state a run has reached has no lattice overlaps to relax, and a relaxation would change it.
      sc.params.start_relaxation = false;
    }
    // The scene's bodies move into the simulation (one copy at a million spheres); nothing below reads them.
    sim = std::make_unique<fpk::Simulation>(std::move(sc.system), sc.params);
  }
  const uint64_t start = sim->system().step;

  print_run_header(opt.scene, sc, *sim, plan, opt.resume);
  if (!opt.resume && !opt.initial_state.empty())
    std::printf("  initial state: bodies, box and eta from %s (step 0 of this run)\n", opt.initial_state.c_str());
  if (!opt.resume && sim->relax_start().ran) std::printf("%s\n", sim->start_relaxation().summary().c_str());
  if (sc.params.constant_pressure)  // the protocol the barostat follows (planned now, or restored)
    std::printf("  %s\n", sim->plan_compression_now().summary(sc.size_volume_mean / sc.params.kT).c_str());
  SummarySamples samples(plan.total_steps, plan.sample_every);
  // <P2> of the cubes only if the scene has cubes, and only on its own schedule.
  const LiveOrder order(sim->system(), plan.order_every, plan.total_steps);
  auto order_at = [&](uint64_t step) {
    if (!order.due(step)) return std::nan("");
    const double p2 = order.p2(sim->system());
    if (samples.in_second_half(step)) samples.add_order(step, p2);
    return p2;
  };
  RunOutputs outputs(plan, *sim, sc.size_volume_mean, sc.units, order.active());
  if (opt.resume) {
    std::vector<std::string> notes = outputs.open_resumed(start);
    const std::string lost = samples.restore(plan.samples, start);
    if (!lost.empty()) notes.push_back(lost);
    for (const std::string& n : notes) std::fprintf(stderr, "fillerpack: warning: %s\n", n.c_str());
  } else {
    outputs.open_fresh(*sim, order_at(start));
    if (samples.due(start)) samples.add(sim->observables());
  }

  Progress progress(start, plan.total_steps, !opt.quiet, sc.units);
  InterruptGuard guard;
  bool stopped = false;
  int signal = 0;
  auto after_step = [&](uint64_t step) {
    const bool sample = samples.due(step), thermo = outputs.thermo_due(step);
    const bool report = step % plan.report_every == 0 || step == plan.total_steps;
    const double p2 = order_at(step);
    if (sample || thermo || report) {
      const fpk::Observables o = sim->observables();
      if (sample) samples.add(o);
      if (thermo) outputs.write_thermo(o, p2);
      if (report) progress.report(o);
    }
    if (outputs.frames_due(step)) outputs.write_frames(sim->system());
    if (step % plan.checkpoint_every == 0 && step < plan.total_steps) save_state(plan, *sim, outputs, samples);
    if (opt.stop_after > 0 && step == opt.stop_after && step < plan.total_steps) stopped = true;
    signal = pending_signal();
    return !stopped && signal == 0;
  };
  uint64_t last_checkpoint = opt.resume ? start : 0;  // the step of the last good checkpoint, 0: none yet
  auto after_step_noting = [&](uint64_t step) {
    const bool go_on = after_step(step);
    if (!plan.checkpoint.empty() && step % plan.checkpoint_every == 0 && step < plan.total_steps) last_checkpoint = step;
    return go_on;
  };
  try {
    if (start < plan.total_steps) sim->run(plan.total_steps - start, after_step_noting, 1);
  } catch (const fpk::Error& e) {
    // A guard or an overflow stopped the run: say so, and where the last good (atomic) checkpoint is.
    progress.break_line();
    try {
      outputs.flush();
    } catch (const std::exception&) {
    }
    std::fprintf(stderr, "fillerpack: error: %s\n", e.what());
    if (plan.checkpoint.empty())
      std::fprintf(stderr, "fillerpack: no checkpoint written (--no-checkpoint)\n");
    else if (last_checkpoint == 0)
      std::fprintf(stderr, "fillerpack: no checkpoint written before the error (the first is due at step %llu)\n",
                   static_cast<unsigned long long>(plan.checkpoint_every));
    else
      std::fprintf(stderr, "fillerpack: last good checkpoint: %s (step %llu); change the scene as the message says "
                           "and start again, or inspect that state\n",
                   plan.checkpoint.c_str(), static_cast<unsigned long long>(last_checkpoint));
    return kExitError;
  }
  progress.break_line();
  const double secs = progress.elapsed_seconds();
  const uint64_t step = sim->system().step;

  save_state(plan, *sim, outputs, samples);
  outputs.close();
  if (stopped || (signal != 0 && step < plan.total_steps)) {
    if (signal != 0)
      std::fprintf(stderr, "fillerpack: %s received: stopped after step %llu of %llu\n", signal_name(signal),
                   static_cast<unsigned long long>(step), static_cast<unsigned long long>(plan.total_steps));
    else
      std::fprintf(stderr, "fillerpack: --stop-after: stopped after step %llu of %llu\n",
                   static_cast<unsigned long long>(step), static_cast<unsigned long long>(plan.total_steps));
    if (plan.checkpoint.empty())
      std::fprintf(stderr, "fillerpack: no checkpoint written (--no-checkpoint): the run cannot be resumed\n");
    else
      std::fprintf(stderr, "fillerpack: checkpoint written to %s; resume with:\n  %s\n", plan.checkpoint.c_str(),
                   resume_command(opt.resume_args).c_str());
    std::printf("stopped at step %llu of %llu, state hash %016llx\n", static_cast<unsigned long long>(step),
                static_cast<unsigned long long>(plan.total_steps), static_cast<unsigned long long>(sim->state_hash()));
    return signal != 0 ? 128 + signal : kExitStopped;
  }
  const RunSummary summary = summarise(*sim, sc, samples, order, secs, step - start);
  print_summary(sc, *sim, plan, summary);
  if (!plan.results.empty()) write_results(plan.results, sc, *sim, summary);
  return kExitOk;
}

}  // namespace cli
