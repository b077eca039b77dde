#include "report/trajectory_csv.hpp"

#include <fmt/format.h>

namespace armfit {

std::string format_simulation_csv(const ArmModel<double>& model, const Trajectory& traj) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{}\n", simulation_csv_header);
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    const double th = traj.theta[i], om = traj.omega[i];
    const TorqueTerms<double> tt = torque_terms_from_state(model, th, om);
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{}\n", traj.t[i], th, om,
                   tt.total() / model.J, tt.F1, tt.F2, tt.biceps, tt.triceps, tt.lim1, tt.lim2,
                   tt.gravity, tt.joint_damping);
  }
  return fmt::to_string(out);
}

}  // namespace armfit
