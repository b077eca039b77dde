// The active half of the journal's modified Hill muscle (Fig. 2, eq. 3): the contractile
// element CE in parallel with the fitted spring k_m and damper b_m, driven by electrical
// stimulation (FES).
//
//   stimulation s (pulse width [us], or intensity in [0, 1])
//     -> recruitment   u = R(s) in [0, 1]                      (neural excitation)
//     -> activation    da/dt = (u - a) / tau(u, a)             (first order)
//     -> contraction   F_CE = a F_max f_l(x / l_opt) f_v(x' / (v_max l_opt))
//
// where x and x' are the bulk-muscle length and lengthening rate of armfit/muscle.hpp. The
// journal fits only the passive elements and names the force-length and force-velocity
// relations as the CE's other characteristics (sec. 7, ref. [16]) without values; the
// relations and defaults here are the standard ones of the literature cited at each one.
// Everything is templated on the scalar type like the rest of the dynamics.
#pragma once

#include <cmath>

#include "armfit/muscle.hpp"
#include "armfit/parameters.hpp"

namespace armfit {

/// How a stimulation value is given.
enum class StimulationUnit {
  intensity,       ///< normalised intensity q in [0, 1]: pulse width q * pw_max
  pulse_width_us,  ///< pulse width [us], in [0, pw_max]
};

/// Recruitment curve of an electrically stimulated muscle: the fraction of motor units
/// recruited against the pulse width, isometric and at fixed current and frequency. Zero
/// below a threshold, linear up to saturation, one above it: the piecewise-linear fit of
/// the sigmoidal isometric recruitment curves measured by Durfee & MacLean (1989, "Methods
/// for estimating isometric recruitment curves of electrically stimulated muscle", IEEE
/// Trans. Biomed. Eng. 36:654-667) and Baratta & Solomonow (1990, "The dynamic response
/// model of nine different skeletal muscles", IEEE Trans. Biomed. Eng. 37:243-251). The
/// defaults are typical of surface stimulation of the arm; they vary with electrode
/// placement and must be measured per subject (a twitch or isometric ramp).
template <typename T = double>
struct RecruitmentParams {
  T pw_threshold = T(50);    ///< pulse width at which recruitment starts [us], [0, pw_saturation)
  T pw_saturation = T(300);  ///< pulse width at which every unit is recruited [us], (pw_threshold, pw_max]
  T pw_max = T(500);         ///< stimulator's largest pulse width, intensity 1 [us], > 0
};

/// First-order activation dynamics (excitation-contraction coupling):
///   da/dt = (u - a) / tau(u, a),  tau = tau_act if u > a, tau_deact otherwise,
/// the activation/deactivation form of Zajac (1989, "Muscle and tendon: properties, models,
/// scaling, and application to biomechanics and motor control", Crit. Rev. Biomed. Eng.
/// 17:359-411, activation time constant of the order of 10 ms, deactivation several times
/// slower) as used by Thelen (2003, "Adjustment of muscle mechanics model parameters to
/// simulate dynamic contractions in older adults", J. Biomech. Eng. 125:70-77) without its
/// activation-dependent factor (Thelen scales both time constants with a; here they are
/// constant, a departure). Because the sign of u - a cannot change while u is
/// held, a held excitation gives the exact exponential a(t) = u + (a0 - u) exp(-t / tau).
/// The switch of tau at u = a leaves da/dt continuous (zero there) but not smooth: its
/// derivative in a jumps from -1/tau_act to -1/tau_deact. An integrator of a varying u
/// (Stepper::step with a continuous stimulation law) locates that crossing as an event.
template <typename T = double>
struct ActivationParams {
  T tau_act = T(0.010);    ///< activation time constant [s], > 0
  T tau_deact = T(0.040);  ///< deactivation time constant [s], > 0
};

/// The contractile element's force-length and force-velocity relations (Hill-type), in
/// the forms and with the shape constants of Thelen (2003) (also OpenSim's Thelen2003Muscle):
///   f_l(l~) = exp(-(l~ - 1)^2 / gamma)                                  (Gaussian, l~ = x / l_opt)
///   f_v(v~) = (1 + v~) / (1 - v~ / A_f)            for -1 <= v~ <= 0   (Hill's hyperbola, shortening)
///           = 0                                     for v~ < -1
///           = (f_len v~ + c) / (v~ + c),  c = (f_len - 1) / (1 + 1 / A_f)   for v~ > 0 (lengthening)
/// with v~ = x' / (v_max l_opt), lengthening positive. The lengthening branch rises from 1 to
/// the asymptote f_len with the shortening branch's slope at v~ = 0, so f_v is C1 there.
template <typename T = double>
struct ContractionParams {
  T F_max = T(0);        ///< maximal isometric force [N], > 0
  T l_opt = T(0);        ///< bulk length of maximal isometric force [m], > 0
  T gamma = T(0.45);     ///< force-length Gaussian width [-], > 0 (Thelen 2003)
  T v_max = T(10);       ///< maximal shortening velocity [l_opt/s], > 0 (Zajac 1989, Thelen 2003: 10)
  T A_f = T(0.25);       ///< force-velocity shape factor [-], > 0 (Hill 1938; Thelen 2003: 0.25)
  T f_len = T(1.8);      ///< lengthening force asymptote [F_max], > 1 (Thelen 2003: 1.8)
};

/// Everything that turns a muscle's stimulation into its contractile force.
template <typename T = double>
struct MuscleActiveParams {
  RecruitmentParams<T> recruitment{};
  ActivationParams<T> activation{};
  ContractionParams<T> contraction{};
};

/// Maximal isometric forces of the two lumped muscle groups [N], sums of the heads in the
/// upper-limb model of Holzbaur, Murray & Delp (2005, Ann. Biomed. Eng. 33:829-840):
/// biceps long 624.3 + short 435.6; triceps long 798.5 + lateral 624.3 + medial 624.3.
inline constexpr double holzbaur_F_max_biceps = 1059.9;
inline constexpr double holzbaur_F_max_triceps = 2047.1;

/// Default active parameters of muscle mu of a subject: the literature values above, with
/// the optimal length at the subject's natural bulk length x_i0 (the length at which the
/// fitted spring is relaxed; the journal gives no other, and an isometric length sweep
/// would measure it).
inline MuscleActiveParams<double> default_active_params(Muscle mu, const ArmGeometry<double>& arm) {
  MuscleActiveParams<double> p;
  p.contraction.F_max = mu == Muscle::biceps ? holzbaur_F_max_biceps : holzbaur_F_max_triceps;
  p.contraction.l_opt = natural_length(mu, arm);
  return p;
}

/// Pulse width [us] of a stimulation value: q pw_max for an intensity q, the value itself
/// for a pulse width. Not clamped (recruitment saturates).
template <typename T>
T stimulation_pulse_width(const RecruitmentParams<T>& r, StimulationUnit unit, const T& value) {
  return unit == StimulationUnit::intensity ? T(value * r.pw_max) : value;
}

/// Recruitment u = R(pw) in [0, 1]: 0 for pw <= pw_threshold, (pw - pw_threshold) /
/// (pw_saturation - pw_threshold) in between, 1 for pw >= pw_saturation.
template <typename T>
T recruitment(const RecruitmentParams<T>& r, const T& pw) {
  if (!(pw > r.pw_threshold)) return T(0);
  if (pw >= r.pw_saturation) return T(1);
  return (pw - r.pw_threshold) / (r.pw_saturation - r.pw_threshold);
}

/// The pulse width [us] giving recruitment u in [0, 1] (inverse of recruitment on its
/// linear part): 0 for u <= 0, pw_threshold + u (pw_saturation - pw_threshold) otherwise.
template <typename T>
T pulse_width_for_recruitment(const RecruitmentParams<T>& r, const T& u) {
  if (!(u > T(0))) return T(0);
  const T v = u < T(1) ? u : T(1);
  return r.pw_threshold + v * (r.pw_saturation - r.pw_threshold);
}

/// The time constant of da/dt at excitation u and activation a [s]: tau_act if u > a
/// (activation), tau_deact otherwise (deactivation), as Zajac (1989).
template <typename T>
T activation_time_constant(const ActivationParams<T>& p, const T& u, const T& a) {
  return u > a ? p.tau_act : p.tau_deact;
}

/// da/dt = (u - a) / tau(u, a) [1/s] at excitation u in [0, 1] and activation a in [0, 1]
/// (first-order activation dynamics, Zajac 1989; see ActivationParams).
template <typename T>
T activation_rate(const ActivationParams<T>& p, const T& u, const T& a) {
  return (u - a) / activation_time_constant(p, u, a);
}

/// The activation a time dt [s] >= 0 after it was a0 with the excitation held at u: the
/// exact solution u + (a0 - u) exp(-dt / tau), tau from the sign of u - a0 (which the
/// solution keeps).
template <typename T>
T activation_after(const ActivationParams<T>& p, const T& u, const T& a0, const T& dt) {
  using std::exp;
  return u + (a0 - u) * exp(-dt / activation_time_constant(p, u, a0));
}

/// The excitation to hold over dt [s] > 0 so that the activation goes from a0 to a1 exactly
/// (inverse of activation_after; the time constant is the one of the direction a1 - a0).
/// Not clamped: a value outside [0, 1] means the change is too fast for the muscle.
template <typename T>
T excitation_for_activation(const ActivationParams<T>& p, const T& a0, const T& a1, const T& dt) {
  using std::exp;
  const T tau = a1 > a0 ? p.tau_act : p.tau_deact;
  const T e = exp(-dt / tau);
  return (a1 - a0 * e) / (T(1) - e);
}

/// Active force-length relation f_l(l~) = exp(-(l~ - 1)^2 / gamma), l~ = x / l_opt [-]
/// (Thelen 2003's Gaussian; see ContractionParams).
template <typename T>
T force_length(const ContractionParams<T>& c, const T& l_norm) {
  using std::exp;
  const T d = l_norm - T(1);
  return exp(-d * d / c.gamma);
}

/// Force-velocity relation f_v(v~), v~ = x' / (v_max l_opt), lengthening positive [-] (see
/// ContractionParams).
template <typename T>
T force_velocity(const ContractionParams<T>& c, const T& v_norm) {
  if (v_norm > T(0)) {
    const T k = (c.f_len - T(1)) / (T(1) + T(1) / c.A_f);
    return (c.f_len * v_norm + k) / (v_norm + k);
  }
  if (v_norm < T(-1)) return T(0);
  return (T(1) + v_norm) / (T(1) - v_norm / c.A_f);
}

/// Contractile force F_CE = a F_max f_l(x / l_opt) f_v(x' / (v_max l_opt)) [N] at activation
/// a in [0, 1], bulk length x [m] and lengthening rate x' [m/s].
template <typename T>
T contractile_force(const ContractionParams<T>& c, const T& a, const T& x, const T& xdot) {
  return a * c.F_max * force_length(c, T(x / c.l_opt)) * force_velocity(c, T(xdot / (c.v_max * c.l_opt)));
}

/// Contractile force of muscle mu at elbow angle theta [rad] and angular velocity omega
/// [rad/s]: contractile_force at the bulk length x_i(theta) and rate x_i' = (dl_i/dtheta)
/// omega of armfit/muscle.hpp.
template <typename T>
T contractile_force_at(const ContractionParams<T>& c, Muscle mu, const ArmGeometry<T>& arm, const T& a,
                       const T& theta, const T& omega) {
  const MusclePath<T> p = muscle_path(mu, arm, theta);
  return contractile_force(c, a, bulk_length(mu, arm, p.l), T(p.dl * omega));
}

/// The activation giving contractile force F [N] >= 0 at (theta, omega): F / (F_max f_l f_v)
/// (inverse of contractile_force_at in a; infinite where f_v = 0).
template <typename T>
T activation_for_force(const ContractionParams<T>& c, Muscle mu, const ArmGeometry<T>& arm, const T& F,
                       const T& theta, const T& omega) {
  return F / contractile_force_at(c, mu, arm, T(1), theta, omega);
}

}  // namespace armfit
