// CSV of a simulated trajectory with the forces and torque terms behind it.
#pragma once

#include <string>

#include "armfit/model.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

/// Header of the simulation CSV, in column order.
inline constexpr const char* simulation_csv_header =
    "t,theta,omega,alpha,F1,F2,tau_biceps,tau_triceps,tau_lim1,tau_lim2,tau_gravity,tau_damping";

/// One line per sample: t [s], theta [rad], omega [rad/s], alpha = theta'' [rad/s^2], muscle
/// tensions F1, F2 [N] and the torque terms [N m] of the equation of motion, evaluated at the
/// sampled state as the paper writes them (torque_terms_from_state). Full double precision.
std::string format_simulation_csv(const ArmModel<double>& model, const Trajectory& traj);

}  // namespace armfit
