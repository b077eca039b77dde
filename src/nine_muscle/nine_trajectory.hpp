// A nine-muscle simulation (nine_muscle/simulator.hpp) as CSV or OpenSim storage, for
// `armfit_cli simulate --model nine-muscle`.
#pragma once

#include <string>
#include <vector>

#include "simulator.hpp"

namespace armfit::nine_muscle {

/// Column names: t, theta (journal included angle = pi - alpha), omega (= theta' = -alpha'),
/// alpha_flexion (alpha), F_<muscle> (tendon force f0_i, 0 while slack) for every muscle, then
/// the torques of eq. 3 about the hinge, flexion positive: tau_muscles, tau_insertion,
/// tau_gravity, tau_ligament, tau_damping [s, rad, rad/s, rad, N, N m].
std::vector<std::string> nine_simulation_columns(const NineMuscleModel& m);

/// The columns' values at each output time of r (l0: the start's reference lengths).
std::vector<std::vector<double>> nine_simulation_values(const NineMuscleModel& m, const std::vector<double>& l0,
                                                        const SimulationResult& r);

/// CSV text of those columns (header line, one row per output time).
std::string format_nine_simulation_csv(const NineMuscleModel& m, const std::vector<double>& l0,
                                       const SimulationResult& r);

/// The same as an OpenSim storage (inDegrees=no): "time", the angle under `coordinate`, the
/// others after it; rows with a non-finite value left out.
std::string format_nine_simulation_sto(const NineMuscleModel& m, const std::vector<double>& l0,
                                       const SimulationResult& r, const std::string& coordinate);

}  // namespace armfit::nine_muscle
