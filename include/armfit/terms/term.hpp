// How a candidate physics term declares itself. Every term of the catalogue is one header in
// this folder: a struct with
//
//   static constexpr TermDescription info;            name, sentences, where it acts, what it needs
//   static constexpr std::array<ParamSpec, N> params; its parameters (amplitudes and shape)
//   template <typename T> static T value(const TermArgs<T>& a);   its contribution
//
// and optionally partials(a) (the derivatives of value with respect to the two state
// variables of its place, see Acts) when they must be bit-for-bit those of an earlier
// hand-derived Jacobian; without it the model differentiates value() itself (terms/dual.hpp).
// A term needing the delayed state names the parameter that is its delay (delay_param).
// terms/registry.hpp lists the terms; the model (armfit/model.hpp) sums their
// contributions place by place, and nothing else names a term.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "armfit/experiment.hpp"
#include "armfit/param_spec.hpp"

namespace armfit {

/// Where a term enters the equations, and the two state variables its partials are taken
/// with respect to.
enum class Acts {
  inertia,            ///< relative change of the forearm's own inertia (eq. 12's cylinder): J + sum J_forearm [-]; no state
  gravity_moment,     ///< added to m_arm d_arm in the gravity torque [kg m]; no state
  gravity_angle,      ///< added to theta in G(theta + sum) [rad]; no state
  muscle_activation,  ///< force added to F_CE,i before the Hill element (eq. 3) [N]; (stretch, velocity)
  muscle_passive,     ///< force added to the tension F_i after the Hill element [N]; (stretch, velocity)
  joint_damping,      ///< torque of theta' summed with -b_arm theta' [N m]; (theta, theta')
  limit_torque,       ///< torque inside a limit zone, added to eq. 8 or 9 [N m]; (depth, theta')
  joint_torque,       ///< any other elbow torque, after the limit terms [N m]; (theta, theta')
  measurement,        ///< error of the measured angle, theta_measured = theta + sum(theta) [rad]; TermArgs::theta only
};

/// What a term depends on besides its place's state variables (bit flags).
enum Needs : unsigned {
  needs_nothing = 0,
  needs_time = 1,           ///< time since release, TermInputs::t
  needs_rest_angle = 2,     ///< the angle at release, TermInputs::theta_rest
  needs_delayed_state = 4,  ///< the muscles' lengthening velocities one delay earlier
  needs_experiment = 8,     ///< a value per experiment (per_experiment parameters)
};

/// A fitted amplitude, zero by default.
constexpr ParamSpec amplitude(std::string_view name, std::string_view unit, double lower, double upper,
                              double scale, double phys_low, double phys_high, int side = -1) {
  return {name, unit, lower, upper, scale, phys_low, phys_high, ParamKind::amplitude, true, false, 0.0, side,
          lower < 0, {}};
}

/// A shape parameter held at `value` (not fitted).
constexpr ParamSpec fixed_shape(std::string_view name, std::string_view unit, double value, double lower,
                                double upper, double scale) {
  return {name, unit, lower, upper, scale, lower, upper, ParamKind::shape, false, false, value, -1, false, {}};
}

/// A shape parameter held at `value` in a fit, which the diagnosis profiles over `grid` (a
/// few physiologically spaced values, ascending, `value` among them) when its term is a
/// candidate: the term's amplitudes are refitted at each grid point and the best kept.
template <std::size_t G>
constexpr ParamSpec profiled_shape(std::string_view name, std::string_view unit, double value, double lower,
                                   double upper, double scale, const double (&grid)[G]) {
  static_assert(G >= 2 && G <= 5, "a profile grid has 2 to 5 values");
  ParamSpec p = fixed_shape(name, unit, value, lower, upper, scale);
  for (std::size_t i = 0; i < G; ++i) p.grid[i] = grid[i];
  p.grid_size = G;
  return p;
}

/// A fitted amplitude with one value per experiment, zero by default. The fit sees it as one
/// parameter per experiment, `<name>1`, `<name>2`, `<name>3` (effect_catalogue); an
/// experiment that is not among the configurations fitted has its value held at zero.
constexpr ParamSpec per_experiment_amplitude(std::string_view name, std::string_view unit, double lower,
                                             double upper, double scale, double phys_low, double phys_high) {
  return {name, unit, lower, upper, scale, phys_low, phys_high, ParamKind::amplitude, true, true, 0.0, -1, lower < 0, {}};
}

/// Number of experiments a per-experiment parameter holds values for.
inline constexpr std::size_t experiment_slots = 3;

/// Slots a parameter occupies in a term's block of values.
constexpr std::size_t slot_width(const ParamSpec& p) { return p.per_experiment ? experiment_slots : 1; }

/// Position of parameter k in its term's block (the first experiment's, if per experiment).
template <std::size_t N>
constexpr std::size_t slot_of(const std::array<ParamSpec, N>& ps, std::size_t k) {
  std::size_t s = 0;
  for (std::size_t i = 0; i < k; ++i) s += slot_width(ps[i]);
  return s;
}

/// Size of a term's block of values.
template <std::size_t N>
constexpr std::size_t block_width(const std::array<ParamSpec, N>& ps) {
  return slot_of(ps, N);
}

/// A term's name and plain-language description.
struct TermDescription {
  std::string_view name;       ///< the term's name, also its header's: `terms/<name>.hpp`
  std::string_view physics;    ///< one plain sentence: what is missing
  std::string_view equation;   ///< where it enters the equations
  std::string_view signature;  ///< its signature in the moment deviation dM(t)
  Acts acts;
  unsigned needs;              ///< Needs flags
  bool draw_side = false;      ///< plausible on one muscle or limit alone, either one (benchmarks draw which)
};

/// What a term depends on besides the state: time since release, the rest angle the
/// movement started from, and the muscles' lengthening velocities one delay earlier (the
/// delayed state). Filled by the simulator and by inverse dynamics; all zero at rest.
template <typename T = double>
struct EffectInputs {
  T t = T(0);             ///< time since release [s]
  T theta_rest = T(0);    ///< angle at release [rad]
  std::array<T, 2> v_delayed{T(0), T(0)};  ///< x_i'(t - delay) [m/s]; 0 before release
};

/// The arguments of a term's value(): its parameter block and the variables of its place.
template <typename T>
struct TermArgs {
  const T* p = nullptr;     ///< the term's block of values (slot_of)
  Experiment experiment = Experiment::flexion_horizontal;
  const EffectInputs<T>* in = nullptr;
  int side = -1;            ///< muscle (0 biceps, 1 triceps) or limit zone (0 extension, 1 flexion)
  T theta = T(0), omega = T(0);       ///< joint state [rad, rad/s]
  T stretch = T(0), velocity = T(0);  ///< muscle places: x_i - x_i0 [m], lengthening rate x_i' [m/s]
  T x0 = T(0);              ///< muscle places: natural bulk length x_i0 [m]
  T depth = T(0);           ///< limit place: signed depth theta - theta_lim [rad]

  /// Slot of a per-experiment parameter's value for this experiment (0, 1, 2).
  std::size_t experiment_slot() const { return static_cast<std::size_t>(number(experiment) - 1); }
};

/// Derivatives of a term's value with respect to the two state variables of its place.
template <typename T>
struct TermPartials {
  T d1 = T(0);  ///< by theta, stretch or depth
  T d2 = T(0);  ///< by theta', or the lengthening velocity
};

}  // namespace armfit
