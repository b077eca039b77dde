// The three free-fall experiments of the journal (sec. 4.2-4.4) and the gravity term each
// orientation gives (eqs. 2, 10, 11).
#pragma once

#include <cmath>
#include <optional>
#include <string_view>

namespace armfit {

/// Upper-arm orientation of a free-fall experiment.
enum class Experiment : int {
  extension_vertical = 1,  ///< exp. 1: upper arm vertical, start at 90 deg (eq. 2)
  flexion_horizontal = 2,  ///< exp. 2: upper arm horizontal, elbow up, start at max extension (eq. 10)
  extension_leaned = 3,    ///< exp. 3: upper arm leaned 45 deg forward, start at 45 deg (eq. 11)
};

/// The experiment numbered n (1, 2 or 3), or nothing for any other number.
inline std::optional<Experiment> experiment_from_number(long n) {
  if (n >= 1 && n <= 3) return static_cast<Experiment>(n);
  return std::nullopt;
}

/// The experiment's number in the journal (sec. 4.2-4.4): 1, 2 or 3.
inline int number(Experiment e) { return static_cast<int>(e); }

/// Gravity lever factor G(theta): gravity torque = (m_arm d_arm + m_load d_load) g G(theta).
/// Eq. 2: sin(theta); eq. 10: cos(theta); eq. 11: sin(theta + pi/4).
template <typename T>
T gravity_factor(Experiment e, const T& theta) {
  using std::cos;
  using std::sin;
  switch (e) {
    case Experiment::extension_vertical: return sin(theta);
    case Experiment::flexion_horizontal: return cos(theta);
    case Experiment::extension_leaned: return sin(theta + T(M_PI / 4));
  }
  return T(0);
}

/// dG/dtheta, for the Jacobian and the linearised model.
template <typename T>
T gravity_factor_derivative(Experiment e, const T& theta) {
  using std::cos;
  using std::sin;
  switch (e) {
    case Experiment::extension_vertical: return cos(theta);
    case Experiment::flexion_horizontal: return -sin(theta);
    case Experiment::extension_leaned: return cos(theta + T(M_PI / 4));
  }
  return T(0);
}

/// P(theta) with -dP/dtheta = G(theta): gravitational potential energy = (m d) g P(theta).
template <typename T>
T gravity_potential_factor(Experiment e, const T& theta) {
  using std::cos;
  using std::sin;
  switch (e) {
    case Experiment::extension_vertical: return cos(theta);
    case Experiment::flexion_horizontal: return -sin(theta);
    case Experiment::extension_leaned: return cos(theta + T(M_PI / 4));
  }
  return T(0);
}

/// The upper arm's angle to the vertical [rad] in each experiment, phi: 0 (exp. 1), pi/2
/// (exp. 2), pi/4 (exp. 3), so that G(theta) = sin(theta + phi) in all three.
inline double posture_angle(Experiment e) {
  switch (e) {
    case Experiment::extension_vertical: return 0.0;
    case Experiment::flexion_horizontal: return M_PI / 2;
    case Experiment::extension_leaned: return M_PI / 4;
  }
  return 0.0;
}

/// Gravity lever factor of a general posture: the upper arm at angle phi [rad] to the
/// vertical (0: hanging down along gravity, as in experiment 1; pi/2: horizontal, as in
/// experiment 2; any value), G(theta) = sin(theta + phi), the form eqs. 2, 10 and 11 take
/// at phi = 0, pi/2, pi/4.
template <typename T>
T gravity_factor_at(double phi, const T& theta) {
  using std::sin;
  return sin(theta + T(phi));
}

/// dG/dtheta of gravity_factor_at: cos(theta + phi).
template <typename T>
T gravity_factor_derivative_at(double phi, const T& theta) {
  using std::cos;
  return cos(theta + T(phi));
}

/// P with -dP/dtheta = G of gravity_factor_at: cos(theta + phi).
template <typename T>
T gravity_potential_factor_at(double phi, const T& theta) {
  using std::cos;
  return cos(theta + T(phi));
}

/// The journal's starting elbow angle [rad] (sec. 4.2-4.4): 90 deg for experiment 1, the
/// extension limit for experiment 2, 45 deg for experiment 3.
inline double nominal_theta0(Experiment e, double theta_lim1) {
  switch (e) {
    case Experiment::extension_vertical: return M_PI / 2;
    case Experiment::flexion_horizontal: return theta_lim1;
    case Experiment::extension_leaned: return M_PI / 4;
  }
  return M_PI / 2;
}

}  // namespace armfit
