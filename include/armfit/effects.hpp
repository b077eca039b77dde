// Physics the journal's model leaves out: the catalogue of named candidate terms that the
// diagnosis (src/diagnose) can add to the equation of motion, and that the synthetic-recording
// generator can hide in its recordings.
//
// With every parameter zero the model is exactly the journal's (eqs. 1-12). Each term enters
// the equation of motion in one place:
//
//   J (1 + c_J) theta'' = tau_lim + tau_stiff + tau_biceps + tau_triceps
//                         + (m_arm d_arm + dmd + m_load d_load) g G(theta + phi)
//                         - b_arm theta' - tau_c tanh(theta'/omega_c) - b_q theta' |theta'|
//                         - k_thix (theta - theta_rest) exp(-t / tau_thix)
//   F_i = max(0, F_CE,i + F_tone,i + F_reflex,i + b_mi x_i' + k_mi s_i + F_exp,i(s_i))
//   theta_measured = theta + delta
//
// with s_i = x_i - x_i0, F_exp,i = k_ei s0_i (exp(s_i/s0_i) - 1 - s_i/s0_i) for s_i > 0,
// F_reflex,i = g_r max(0, v_i(t - reflex_delay) - reflex_threshold), v_i = x_i' the
// lengthening velocity, and tau_stiff the stiffening part of the limit spring (joint_limits
// below). Fixed shape constants (the fade time, strain scale, reflex delay and threshold,
// the friction smoothing) are not fitted: one amplitude per mechanism keeps the terms
// identifiable from free-fall recordings.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string_view>

namespace armfit {

/// Fixed shape constants of the candidate terms.
inline constexpr double coulomb_smoothing = 0.05;   ///< omega_c [rad/s]: tanh smoothing of sign(theta')
inline constexpr double limit_stiffening_scale = 0.1;  ///< theta_s [rad]: exponential depth scale
inline constexpr double muscle_strain_scale = 0.1;  ///< s0_i / x_i0 [-]: exponential strain scale
inline constexpr double reflex_delay = 0.05;        ///< stretch-reflex latency [s]
inline constexpr double reflex_threshold = 0.05;    ///< lengthening-velocity threshold [m/s]
inline constexpr double thixotropy_fade = 0.2;      ///< tau_thix [s]: fade time after release

/// Parameters of the candidate terms; all zero = the journal's model.
template <typename T = double>
struct EffectParams {
  T tau_c = T(0);      ///< joint_coulomb_friction: friction torque [N m], [0, 2]
  T k_lim_exp1 = T(0); ///< joint_limit_stiffening: extension-limit exponential stiffness [N m/rad], [0, 1000]
  T k_lim_exp2 = T(0); ///< joint_limit_stiffening: flexion-limit exponential stiffness [N m/rad], [0, 1000]
  T k_e1 = T(0);       ///< muscle_passive_nonlinear: biceps exponential stiffness [N/m], [0, 5000]
  T k_e2 = T(0);       ///< muscle_passive_nonlinear: triceps exponential stiffness [N/m], [0, 5000]
  T F_tone1 = T(0);    ///< residual_muscle_tone: biceps contractile force [N], [0, 100]
  T F_tone2 = T(0);    ///< residual_muscle_tone: triceps contractile force [N], [0, 100]
  T c_J = T(0);        ///< inertia_error: relative error of J [-], [-0.5, 1]
  T dmd = T(0);        ///< gravity_moment_error: added m_arm d_arm [kg m], [-0.3, 0.3]
  T phi = T(0);        ///< orientation_offset: upper-arm rotation, G(theta + phi) [rad], [-0.35, 0.35]
  T g_r = T(0);        ///< stretch_reflex: reflex gain [N s/m], [0, 2000]
  T b_q = T(0);        ///< quadratic_damping: [N m s^2/rad^2], [0, 2]
  T delta = T(0);      ///< angle_offset: bias of the measured angle [rad], [-0.35, 0.35]
  T k_thix = T(0);     ///< thixotropy: short-range stiffness at release [N m/rad], [0, 50]

  static constexpr std::size_t size = 14;
  std::array<T, size> as_array() const {
    return {tau_c, k_lim_exp1, k_lim_exp2, k_e1, k_e2, F_tone1, F_tone2,
            c_J,   dmd,        phi,        g_r,  b_q,  delta,   k_thix};
  }
  static EffectParams from_array(const std::array<T, size>& v) {
    return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13]};
  }
  template <typename U>
  EffectParams<U> cast() const {
    const auto a = as_array();
    std::array<U, size> b;
    for (std::size_t i = 0; i < size; ++i) b[i] = U(a[i]);
    return EffectParams<U>::from_array(b);
  }
  bool any() const {
    for (const T& v : as_array())
      if (v != T(0)) return true;
    return false;
  }
};

/// What a term depends on besides the state: time since release, the rest angle the
/// movement started from, and the muscles' delayed lengthening velocities. Filled by the
/// simulator; all zero for the journal's model.
template <typename T = double>
struct EffectInputs {
  T t = T(0);             ///< time since release [s]
  T theta_rest = T(0);    ///< angle at release [rad]
  std::array<T, 2> v_delayed{T(0), T(0)};  ///< x_i'(t - reflex_delay) [m/s]; 0 before release
};

/// One fitted parameter of a catalogue term.
struct EffectParameterInfo {
  std::string_view name;   ///< field name in EffectParams
  std::string_view unit;
  double lower, upper;     ///< bounds of the fit
  double scale;            ///< a typical magnitude (initial simplex step, finite differences)
  std::size_t index;       ///< position in EffectParams::as_array()
};

/// One term of the catalogue.
struct EffectInfo {
  std::string_view name;      ///< e.g. "joint_coulomb_friction"
  std::string_view physics;   ///< one plain sentence: what is missing
  std::string_view equation;  ///< where it enters the equations
  std::string_view signature; ///< its signature in the moment deviation dM(t)
  std::array<EffectParameterInfo, 2> params;
  std::size_t n_params;
};

inline constexpr std::size_t effect_count = 11;

/// The catalogue, in a fixed order (the order of names in reports and tests).
inline const std::array<EffectInfo, effect_count>& effect_catalogue() {
  static const std::array<EffectInfo, effect_count> c = {{
      {"joint_coulomb_friction", "the joint has dry (Coulomb) friction",
       "- tau_c tanh(theta'/omega_c) added to the torques of eq. 2",
       "a constant-magnitude torque against the motion; swing amplitude decays linearly",
       {{{"tau_c", "N m", 0, 2, 0.05, 0}, {}}}, 1},
      {"joint_limit_stiffening", "the joint limit stiffens with depth (ligaments)",
       "- k_lim_exp,j theta_s (exp(|d|/theta_s) - 1 - |d|/theta_s) sign(d) added to eq. 8 (j = 1) or 9 (j = 2), d the depth",
       "a restoring torque that grows steeply beyond a limit angle",
       {{{"k_lim_exp1", "N m/rad", 0, 1000, 20, 1}, {"k_lim_exp2", "N m/rad", 0, 1000, 20, 2}}}, 2},
      {"muscle_passive_nonlinear", "the passive muscle force rises exponentially with stretch",
       "+ k_ei s0 (exp(s/s0) - 1 - s/s0) added to F_i of eq. 3, s = x_i - x_i0 > 0",
       "a muscle torque growing faster than linearly with stretch",
       {{{"k_e1", "N/m", 0, 5000, 100, 3}, {"k_e2", "N/m", 0, 5000, 100, 4}}}, 2},
      {"residual_muscle_tone", "a muscle is not fully relaxed",
       "+ F_tone,i added to F_CE,i of eq. 3",
       "a constant muscle force times its moment arm",
       {{{"F_tone1", "N", 0, 100, 2, 5}, {"F_tone2", "N", 0, 100, 2, 6}}}, 2},
      {"inertia_error", "the moment of inertia differs from eq. 12 (cylinder assumption)",
       "J -> J (1 + c_J) in eqs. 2, 10, 11",
       "a torque proportional to the angular acceleration",
       {{{"c_J", "1", -0.5, 1, 0.05, 7}, {}}}, 1},
      {"gravity_moment_error", "m_arm d_arm differs from the measured values",
       "m_arm d_arm -> m_arm d_arm + dmd in the gravity term",
       "a torque proportional to the gravity factor G(theta)",
       {{{"dmd", "kg m", -0.3, 0.3, 0.01, 8}, {}}}, 1},
      {"orientation_offset", "the upper arm was not held at the nominal angle",
       "G(theta) -> G(theta + phi) in eqs. 2, 10, 11",
       "a torque proportional to dG/dtheta, differing between experiments",
       {{{"phi", "rad", -0.35, 0.35, 0.02, 9}, {}}}, 1},
      {"stretch_reflex", "a stretched muscle answers with a delayed reflex force (spasticity)",
       "+ g_r max(0, x_i'(t - 50 ms) - 0.05 m/s) added to F_CE,i of eq. 3",
       "a muscle torque after fast lengthening, delayed by the reflex latency",
       {{{"g_r", "N s/m", 0, 2000, 20, 10}, {}}}, 1},
      {"quadratic_damping", "the damping grows with speed (fluid-like)",
       "- b_q theta' |theta'| added to the torques of eq. 2",
       "a torque against the motion proportional to the squared speed",
       {{{"b_q", "N m s^2/rad^2", 0, 2, 0.005, 11}, {}}}, 1},
      {"angle_offset", "the measured angle is biased (marker placement)",
       "theta_measured = theta + delta",
       "the model's stiffness times a constant angle error",
       {{{"delta", "rad", -0.35, 0.35, 0.01, 12}, {}}}, 1},
      {"thixotropy", "the joint is stiffer just after rest and loosens once it moves",
       "- k_thix (theta - theta_rest) exp(-t/tau_thix) added to the torques of eq. 2",
       "a spring about the rest angle that fades over the first swing",
       {{{"k_thix", "N m/rad", 0, 50, 0.5, 13}, {}}}, 1},
  }};
  return c;
}

/// The catalogue index of a term name, or effect_count if unknown.
inline std::size_t find_effect(std::string_view name) {
  const auto& c = effect_catalogue();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].name == name) return i;
  return effect_count;
}

/// Smoothed Coulomb friction torque -tau_c tanh(theta'/omega_c) [N m] and its derivative.
template <typename T>
T coulomb_friction_torque(const T& tau_c, const T& omega) {
  using std::tanh;
  return -tau_c * tanh(omega / T(coulomb_smoothing));
}

/// Exponential part of a stiffening limit at signed depth d beyond the limit [N m].
template <typename T>
T limit_stiffening_torque(const T& k_lim_exp, const T& depth) {
  using std::exp;
  using std::fabs;
  const T u = (depth < T(0) ? T(-depth) : depth) / T(limit_stiffening_scale);
  const T mag = k_lim_exp * T(limit_stiffening_scale) * (exp(u) - T(1) - u);
  return depth < T(0) ? mag : T(-mag);
}

/// Exponential passive force for stretch s = x - x0 > 0 [N]; 0 when s <= 0.
template <typename T>
T exponential_passive_force(const T& k_e, const T& stretch, const T& x0) {
  using std::exp;
  if (!(stretch > T(0)) || k_e == T(0)) return T(0);
  const T s0 = T(muscle_strain_scale) * x0;
  const T u = stretch / s0;
  return k_e * s0 * (exp(u) - T(1) - u);
}

/// Reflex force of a delayed lengthening velocity [N].
template <typename T>
T reflex_force(const T& g_r, const T& v_delayed) {
  const T excess = v_delayed - T(reflex_threshold);
  return excess > T(0) ? T(g_r * excess) : T(0);
}

}  // namespace armfit
