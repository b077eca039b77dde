#include "report/trajectory_csv.hpp"

#include <fmt/format.h>

namespace armfit {

namespace {
// A slack muscle's torque is -0.0 (= -F dl with F = 0); write it as 0.
double tidy(double v) { return v == 0.0 ? 0.0 : v; }
}  // namespace

std::string format_simulation_csv(const ArmModel<double>& model, const Trajectory& traj) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{}\n", simulation_csv_header);
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    const double th = traj.theta[i], om = traj.omega[i];
    const TorqueTerms<double> tt = torque_terms_from_state(model, th, om);
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{}\n", traj.t[i], th, om,
                   tidy(tt.total() / model.J), tidy(tt.F1), tidy(tt.F2), tidy(tt.biceps),
                   tidy(tt.triceps), tidy(tt.lim1), tidy(tt.lim2), tidy(tt.gravity),
                   tidy(tt.joint_damping));
  }
  return fmt::to_string(out);
}

}  // namespace armfit
