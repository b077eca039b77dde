#include "report/trajectory_csv.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "recordings/opensim_storage.hpp"

namespace armfit {

namespace {
// A slack muscle's torque is -0.0 (= -F dl with F = 0); write it as 0.
double tidy(double v) { return v == 0.0 ? 0.0 : v; }
}  // namespace

std::array<std::vector<double>, simulation_column_count> simulation_columns(const ArmModel<double>& model,
                                                                             const Trajectory& traj) {
  std::array<std::vector<double>, simulation_column_count> c;
  for (auto& v : c) v.resize(traj.t.size());
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    const double th = traj.theta[i], om = traj.omega[i];
    const TorqueTerms<double> tt = torque_terms_from_state(model, th, om);
    const double row[simulation_column_count] = {traj.t[i],          th,
                                                 om,                 tidy(tt.total() / model.J),
                                                 tidy(tt.F1),        tidy(tt.F2),
                                                 tidy(tt.biceps),    tidy(tt.triceps),
                                                 tidy(tt.lim1),      tidy(tt.lim2),
                                                 tidy(tt.gravity),   tidy(tt.joint_damping)};
    for (std::size_t k = 0; k < simulation_column_count; ++k) c[k][i] = row[k];
  }
  return c;
}

std::string format_simulation_csv(const ArmModel<double>& model, const Trajectory& traj) {
  const auto c = simulation_columns(model, traj);
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{}\n", fmt::join(simulation_column_names, ","));
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    for (std::size_t k = 0; k < simulation_column_count; ++k)
      fmt::format_to(std::back_inserter(out), k == 0 ? "{}" : ",{}", c[k][i]);
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

std::string format_simulation_sto(const ArmModel<double>& model, const Trajectory& traj, const std::string& coordinate) {
  const auto c = simulation_columns(model, traj);
  std::vector<std::string> labels(simulation_column_names.begin(), simulation_column_names.end());
  labels[0] = "time";
  labels[1] = coordinate;
  std::vector<std::vector<double>> columns(simulation_column_count);
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    bool finite = true;
    for (std::size_t k = 0; k < simulation_column_count; ++k) finite = finite && std::isfinite(c[k][i]);
    if (!finite) continue;
    for (std::size_t k = 0; k < simulation_column_count; ++k) columns[k].push_back(c[k][i]);
  }
  return format_storage(labels, columns, "armfit simulation", false);
}

}  // namespace armfit
