// Plain parameter structs of the Yu & Wilson arm model (journal sec. 3.3, Tables 2 and 3).
//
// Every field is in SI units; the passive parameters' units, bounds, scales and ranges are
// written once, in passive_parameters (the ParamSpec list that the terms' parameters use too).
// The structs are templated on the scalar type so that automatic-differentiation types can
// flow through the dynamics (sensitivities with respect to parameters); `cast<U>()` converts.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "armfit/param_spec.hpp"

namespace armfit {

/// Measured anthropometry of forearm, hand and the two muscle groups (journal Table 2, Fig. 1).
template <typename T = double>
struct ArmGeometry {
  T m_arm;   ///< forearm + hand mass [kg], > 0
  T d11;     ///< elbow centre to biceps free-tendon origin, upper arm [m], > 0
  T d12;     ///< elbow centre to biceps free-tendon insertion, forearm [m], > 0
  T d21;     ///< triceps wrap radius = elbow centre to triceps insertion [m], > 0, < d22
  T d22;     ///< elbow centre to triceps free-tendon origin [m], > d21
  T x1t;     ///< biceps free-tendon length (fixed, eq. 4) [m], > 0
  T x2t;     ///< triceps free-tendon length (fixed, eq. 6) [m], > 0
  T x10;     ///< biceps bulk-muscle natural length x_{1,0} (eq. 3) [m], > 0
  T x20;     ///< triceps bulk-muscle natural length x_{2,0} (eq. 3) [m], > 0
  T l_arm;   ///< cylinder length, elbow centre to 2nd knuckle (eq. 12) [m], > 0
  T d_arm;   ///< elbow centre to forearm + hand centre of mass [m], > 0
  T d_load;  ///< elbow centre to centre of the hand load [m], > 0
  T r_arm;   ///< forearm cylinder radius (eq. 12) [m], > 0

  template <typename U>
  ArmGeometry<U> cast() const {
    return {U(m_arm), U(d11), U(d12), U(d21), U(d22), U(x1t), U(x2t),
            U(x10),   U(x20), U(l_arm), U(d_arm), U(d_load), U(r_arm)};
  }
};

/// Joint-limit angles of eqs. 8-9 (journal sec. 6: measured on P1).
template <typename T = double>
struct JointLimits {
  T theta_lim1;  ///< extension limit [rad], (theta_lim2, pi]; journal: 2.618 (150 deg)
  T theta_lim2;  ///< flexion limit [rad], [0, theta_lim1); journal: 0.873 (50 deg)

  template <typename U>
  JointLimits<U> cast() const { return {U(theta_lim1), U(theta_lim2)}; }
};

/// A passive parameter's description: fitted, one value for all experiments.
constexpr ParamSpec passive_param(std::string_view name, std::string_view unit, double lower, double upper,
                                  double scale, double phys_low, double phys_high, std::string_view doc) {
  return {name, unit, lower, upper, scale, phys_low, phys_high, ParamKind::passive, true, false, 0.0, -1,
          false, doc};
}

/// The seven passive parameters the fit estimates (journal sec. 5, Table 3), in PassiveParams
/// order: the one place their name, unit, bounds, scale and physiological range are written.
/// Bounds: the fit's (journal sec. 5: springs 0-1000, dampers 0-100), and what every reader of
/// a parameter value accepts (parameters files for `simulate` and fit.earlier_fit, truth
/// files), so that a value the fit could never reach is refused wherever it is typed.
/// Scale: a typical magnitude (initial simplex steps, finite differences).
/// Physiological range: Table 3 of the journal (P1-P4: b_arm 0.11-0.29, k_m 0.4-389,
/// b_m 0.04-5.9) and the synthetic truths (k_lim 50-90, b_lim 2.8-3.0), each with room to spare.
inline constexpr std::array<ParamSpec, 7> passive_parameters = {{
    passive_param("b_arm", "N m s/rad", 0, 100, 0.2, 0, 1, "joint soft-tissue damping"),
    passive_param("k_m1", "N/m", 0, 1000, 100, 0, 500, "biceps parallel spring"),
    passive_param("b_m1", "N s/m", 0, 100, 1, 0, 15, "biceps parallel damper"),
    passive_param("k_m2", "N/m", 0, 1000, 100, 0, 500, "triceps parallel spring"),
    passive_param("b_m2", "N s/m", 0, 100, 1, 0, 15, "triceps parallel damper"),
    passive_param("k_lim", "N m/rad", 0, 1000, 10, 0, 300, "joint-limit rotational spring, both limits (eqs. 8-9)"),
    passive_param("b_lim", "N m s/rad", 0, 100, 1, 0, 15, "joint-limit one-sided damper, both limits (eqs. 8-9)"),
}};

namespace detail {
/// The names of a parameter description array, in its order.
template <std::size_t N>
constexpr std::array<std::string_view, N> spec_names(const std::array<ParamSpec, N>& s) {
  std::array<std::string_view, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = s[i].name;
  return out;
}
/// The SI units of a parameter description array, in its order.
template <std::size_t N>
constexpr std::array<std::string_view, N> spec_units(const std::array<ParamSpec, N>& s) {
  std::array<std::string_view, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = s[i].unit;
  return out;
}
}  // namespace detail

/// The seven passive parameters the fit estimates (journal sec. 5, Table 3); their units,
/// bounds and ranges are those of passive_parameters.
template <typename T = double>
struct PassiveParams {
  T b_arm;  ///< joint soft-tissue damping [N m s/rad]
  T k_m1;   ///< biceps parallel spring [N/m]
  T b_m1;   ///< biceps parallel damper [N s/m]
  T k_m2;   ///< triceps parallel spring [N/m]
  T b_m2;   ///< triceps parallel damper [N s/m]
  T k_lim;  ///< joint-limit rotational spring, both limits (eqs. 8-9) [N m/rad]
  T b_lim;  ///< joint-limit one-sided damper, both limits (eqs. 8-9) [N m s/rad]

  static constexpr std::size_t size = passive_parameters.size();
  /// Field names in the paper's symbols, in the order of as_array() (passive_parameters).
  static constexpr std::array<std::string_view, size> names = detail::spec_names(passive_parameters);
  /// Their SI units, in the same order.
  static constexpr std::array<std::string_view, size> units = detail::spec_units(passive_parameters);

  /// The values in the order of `names` (b_arm, k_m1, b_m1, k_m2, b_m2, k_lim, b_lim).
  std::array<T, size> as_array() const { return {b_arm, k_m1, b_m1, k_m2, b_m2, k_lim, b_lim}; }
  /// From values in the order of as_array().
  static PassiveParams from_array(const std::array<T, size>& v) {
    return {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
  }
  /// The same values in scalar type U.
  template <typename U>
  PassiveParams<U> cast() const {
    return {U(b_arm), U(k_m1), U(b_m1), U(k_m2), U(b_m2), U(k_lim), U(b_lim)};
  }
};

}  // namespace armfit
