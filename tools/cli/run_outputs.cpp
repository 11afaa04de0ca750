#include "run_outputs.h"

#include <filesystem>

#include "io/thermo_csv.h"
#include "io/trajectory_xyz.h"

namespace cli {

RunOutputs::RunOutputs(const RunPlan& plan, const fpk::Simulation& sim, double size_volume_mean,
                       const fpk::UnitSystem& units, bool order_column)
    : plan_(plan), kT_(sim.params().kT), dt_(sim.params().dt), size_volume_mean_(size_volume_mean),
      order_column_(order_column), units_(units),
      species_(fpk::template_species(sim.system())) {
  for (size_t t = 0; t < sim.system().types.size(); ++t)
    radius_of_type_.push_back(0.5 * sim.bh_diameter_of(static_cast<int>(t)));
}

void RunOutputs::open_fresh(const fpk::Simulation& sim, double p2) {
  if (!plan_.thermo.empty()) {
    thermo_.open_fresh(plan_.thermo);
    thermo_.write(fpk::thermo_csv_header(units_, order_column_));
  }
  if (!plan_.trajectory.empty()) trajectory_.open_fresh(plan_.trajectory);
  if (!plan_.spheres.empty()) spheres_.open_fresh(plan_.spheres);
  const uint64_t step = sim.system().step;
  if (thermo_due(step)) write_thermo(sim.observables(), p2);
  if (frames_due(step)) write_frames(sim.system());
}

std::vector<std::string> RunOutputs::open_resumed(uint64_t step) {
  std::vector<std::string> notes;
  auto missing = [&](const std::string& path) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return false;
    notes.push_back("output '" + path + "' is missing; it restarts at step " + std::to_string(step + 1) +
                    " and lacks the earlier part");
    return true;
  };
  if (!plan_.thermo.empty()) {
    missing(plan_.thermo);
    const uint64_t keep = fpk::thermo_csv_prefix_through_step(plan_.thermo, step);
    thermo_.open_truncated(plan_.thermo, keep);
    if (keep == 0) thermo_.write(fpk::thermo_csv_header(units_, order_column_));
  }
  for (auto [path, out] : {std::make_pair(&plan_.trajectory, &trajectory_), std::make_pair(&plan_.spheres, &spheres_)}) {
    if (path->empty()) continue;
    missing(*path);
    out->open_truncated(*path, fpk::xyz_prefix_through_step(*path, step));
  }
  return notes;
}

void RunOutputs::write_thermo(const fpk::Observables& o, double p2) {
  fpk::ThermoRow r = fpk::make_thermo_row(o, kT_, size_volume_mean_, units_);
  r.has_p2 = order_column_;
  r.p2 = p2;
  thermo_.write(fpk::format_thermo_row(r));
}

void RunOutputs::write_frames(const fpk::System& s) {
  // Time as the Simulation computes it (step * dt), so every file agrees on it.
  const double time = static_cast<double>(s.step) * dt_ * units_.time;
  if (trajectory_.is_open()) trajectory_.write(fpk::format_body_frame(s, species_, time, units_.length));
  if (spheres_.is_open()) spheres_.write(fpk::format_sphere_frame(s, radius_of_type_, time, units_.length));
}

void RunOutputs::flush() {
  thermo_.flush();
  trajectory_.flush();
  spheres_.flush();
}

void RunOutputs::close() {
  thermo_.close();
  trajectory_.close();
  spheres_.close();
}

}  // namespace cli
