// A simulated trajectory with the forces and torque terms behind it: as columns (the Python
// module's simulate) and as the CSV of `armfit_cli simulate`.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

/// Names of the columns of simulation_columns, in order: the CSV's header, the Python
/// module's keys.
inline constexpr std::array<const char*, 12> simulation_column_names = {
    "t", "theta", "omega", "alpha", "F1", "F2", "tau_biceps", "tau_triceps", "tau_lim1", "tau_lim2",
    "tau_gravity", "tau_damping"};

/// Number of columns of simulation_columns and the CSV.
inline constexpr std::size_t simulation_column_count = simulation_column_names.size();

/// The columns, named by simulation_column_names: t [s], theta [rad], omega [rad/s],
/// alpha = theta'' [rad/s^2], muscle tensions F1, F2 [N] and the torque terms [N m] of the
/// equation of motion, evaluated at each sampled state as the paper writes them
/// (torque_terms_from_state); a slack muscle's torque is 0, not -0.
std::array<std::vector<double>, simulation_column_count> simulation_columns(const ArmModel<double>& model,
                                                                             const Trajectory& traj);

/// One line per sample of simulation_columns, full double precision (shortest round trip).
std::string format_simulation_csv(const ArmModel<double>& model, const Trajectory& traj);

/// The same columns as an OpenSim storage (recordings/opensim_storage.hpp format_storage,
/// inDegrees=no): `time`, the elbow angle under the name of the OpenSim model's coordinate
/// (`coordinate`: elbow_flex; arm26's is r_elbow_flex) so that OpenSim shows the motion, then
/// the other columns under simulation_column_names (OpenSim ignores them; its plotter plots
/// them). Samples with a non-finite value (none in a successful simulation) are left out.
std::string format_simulation_sto(const ArmModel<double>& model, const Trajectory& traj,
                                  const std::string& coordinate = "elbow_flex");

}  // namespace armfit
