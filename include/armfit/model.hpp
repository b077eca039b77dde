// The equation of motion of the passive elbow (journal sec. 3.3, eqs. 1-12) as a hybrid
// system: a smooth right-hand side per discrete mode, and switching functions whose zeros
// are the surfaces where the mode changes.
//
//   J theta'' = tau_lim1 + tau_lim2 + tau_biceps + tau_triceps
//               + (m_arm d_arm + m_load d_load) g G(theta) - b_arm theta'        (eqs. 2, 10, 11)
//
// The model (ArmModel) is const data; the discrete mode (which limit zone, whether the limit
// damper acts, which muscles are taut) is per-simulation state held by the caller, e.g. in
// a Workspace. Inside a mode every term is a smooth function of (theta, theta'), extended
// analytically past its switching surface, so an integrator step that overshoots a surface
// is still accurate up to the located root.
//
// ArmModel::effects adds the candidate terms of armfit/terms/ (all amplitudes zero: the
// journal's model), summed here place by place over the registry without naming one; the
// terms that depend on time, the rest angle or the delayed state read them from
// EffectInputs, which the simulator fills.
#pragma once

#include <array>
#include <cmath>
#include <optional>

#include "armfit/effects.hpp"
#include "armfit/terms/dual.hpp"
#include "armfit/experiment.hpp"
#include "armfit/inertia.hpp"
#include "armfit/joint_limits.hpp"
#include "armfit/muscle.hpp"
#include "armfit/parameters.hpp"
#include "armfit/subject.hpp"

namespace armfit {

/// Everything the dynamics of one experiment configuration depend on.
template <typename T = double>
struct ArmModel {
  ArmGeometry<T> arm;
  JointLimits<T> limits;
  PassiveParams<T> params;
  Experiment experiment = Experiment::flexion_horizontal;
  T m_load = T(0);  ///< hand load [kg], >= 0 (journal: 0, 1, 2)
  T J = T(0);       ///< moment of inertia about the elbow [kg m^2], > 0 (eq. 12 or Table 2)
  T g = T(standard_gravity);  ///< gravitational acceleration [m/s^2], > 0
  MuscleTorqueSign sign = MuscleTorqueSign::consistent;
  EffectParams<T> effects{};  ///< candidate terms beyond the journal's model (zero: none)
  /// A general posture: the upper arm's angle to the vertical phi [rad], any value, giving
  /// G(theta) = sin(theta + phi) (gravity_factor_at). Empty: the experiment's own G (eqs. 2,
  /// 10, 11). `experiment` still selects the per-experiment parameters of the terms.
  std::optional<double> upper_arm_angle{};

  /// The same model in scalar type U (e.g. Dual, for automatic differentiation).
  template <typename U>
  ArmModel<U> cast() const {
    return {arm.template cast<U>(), limits.template cast<U>(), params.template cast<U>(),
            experiment, U(m_load), U(J), U(g), sign, effects.template cast<U>(), upper_arm_angle};
  }
};

/// The model of one configuration of a subject: experiment e (its G(theta), eqs. 2, 10, 11,
/// and the per-experiment term parameters), hand load m_load [kg] >= 0, J = s.J(m_load)
/// (eq. 12, or the subject's measured inertia, Table 2), the subject's g [m/s^2] and muscle
/// torque sign; the passive parameters p (Table 3's seven) and the candidate terms.
inline ArmModel<double> make_model(const Subject& s, const PassiveParams<double>& p, Experiment e,
                                   double m_load, const EffectParams<double>& effects = {}) {
  return {s.arm, s.limits, p, e, m_load, s.J(m_load), s.gravity, s.sign, effects};
}

/// Optional contractile-element forces F_CE,1(t), F_CE,2(t) [N] (eq. 3); zero when passive.
template <typename T = double>
struct ActiveForces {
  T F_CE1 = T(0);  ///< biceps contractile force [N], >= 0
  T F_CE2 = T(0);  ///< triceps contractile force [N], >= 0
};

/// Discrete state of the hybrid system.
struct Mode {
  LimitZone zone = LimitZone::none;
  bool limit_damping = false;          ///< the one-sided limit damper of eqs. 8-9 acts
  std::array<bool, 2> taut{true, true};  ///< muscle i carries its unclipped force
};

/// Switching functions, in this order (see switching_functions).
enum SwitchIndex : int {
  switch_lim1 = 0,          ///< theta - theta_lim1
  switch_lim2 = 1,          ///< theta - theta_lim2
  switch_limit_rate = 2,    ///< theta' inside a limit zone (the limit damper toggles)
  switch_biceps = 3,        ///< unclipped biceps force (slack / taut)
  switch_triceps = 4,       ///< unclipped triceps force
  switch_count = 5,
};

/// Which candidate terms (armfit/terms/) a model function evaluates.
enum class TermSet {
  catalogue,  ///< every term of the catalogue, each where one of its amplitudes is non-zero
  /// None: the journal's model. The same values as `catalogue` for a model whose terms are
  /// all off (!effects.any()), without checking each term at every call; the simulator picks
  /// it once per simulation for its right-hand side and switching functions.
  none,
};

/// The torque terms of the equation of motion, named as in the paper [N m], with the muscle
/// tensions [N] that produce the muscle torques.
template <typename T>
struct TorqueTerms {
  T gravity;        ///< (m_arm d_arm + m_load d_load) g G(theta)
  T joint_damping;  ///< -b_arm theta'
  T biceps;         ///< muscle torque of F_1 (eq. 2, third term)
  T triceps;        ///< muscle torque of F_2 (eq. 2, fourth term)
  T lim1;           ///< tau_lim1 (eq. 8)
  T lim2;           ///< tau_lim2 (eq. 9)
  T F1;             ///< biceps tension [N], >= 0 when the muscle is taut
  T F2;             ///< triceps tension [N]
  // Candidate terms (armfit/terms/), summed by place; zero in the journal's model. Muscle
  // terms are inside biceps / triceps, the constant ones inside gravity and the inertia.
  T damping_terms = T(0);  ///< Acts::joint_damping
  T limit_terms = T(0);    ///< Acts::limit_torque
  T joint_terms = T(0);    ///< Acts::joint_torque

  /// The sum of the torques, J theta'' of eq. 2 [N m].
  T total() const {
    return gravity + joint_damping + biceps + triceps + lim1 + lim2 + damping_terms + limit_terms +
           joint_terms;
  }
};

namespace detail {

/// Calls f(Term, block) for every active term acting at `place`, in catalogue order.
template <Acts place, typename T, typename F>
void for_each_active_term(const EffectParams<T>& e, F&& f) {
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    if constexpr (Term::info.acts == place) {
      const T* block = e.v.data() + slot.offset;
      if (term_on<Term>(block)) f(slot, block);
    }
  });
}

/// The partial derivatives of Term's value at a with respect to the two state variables of
/// its place, by forward-mode automatic differentiation of value() (Dual).
template <typename Term, typename T>
TermPartials<T> term_partials_ad(const TermArgs<T>& a) {
  {
    using D = Dual<T>;
    constexpr std::size_t W = block_width(Term::params);
    std::array<D, W> p;
    for (std::size_t i = 0; i < W; ++i) p[i] = D(a.p[i]);
    EffectInputs<D> in;
    if (a.in) {
      in.t = D(a.in->t);
      in.theta_rest = D(a.in->theta_rest);
      in.v_delayed = {D(a.in->v_delayed[0]), D(a.in->v_delayed[1])};
    }
    TermArgs<D> d;
    d.p = p.data();
    d.experiment = a.experiment;
    d.in = &in;
    d.side = a.side;
    d.theta = D(a.theta);
    d.omega = D(a.omega);
    d.stretch = D(a.stretch);
    d.velocity = D(a.velocity);
    d.x0 = D(a.x0);
    d.depth = D(a.depth);
    constexpr Acts place = Term::info.acts;
    if constexpr (place == Acts::muscle_activation || place == Acts::muscle_passive) {
      d.stretch = D(a.stretch, T(1), T(0));
      d.velocity = D(a.velocity, T(0), T(1));
    } else if constexpr (place == Acts::limit_torque) {
      d.depth = D(a.depth, T(1), T(0));
      d.omega = D(a.omega, T(0), T(1));
    } else {
      d.theta = D(a.theta, T(1), T(0));
      d.omega = D(a.omega, T(0), T(1));
    }
    const D v = Term::value(d);
    return {v.d[0], v.d[1]};
  }
}

/// The term's own partials() if it declares them (tests/test_terms.cpp checks them against
/// term_partials_ad), else term_partials_ad.
template <typename Term, typename T>
TermPartials<T> term_partials(const TermArgs<T>& a) {
  if constexpr (has_partials<Term>::value)
    return Term::partials(a);
  else
    return term_partials_ad<Term>(a);
}

/// The arguments of the muscle terms of muscle i.
template <typename T>
TermArgs<T> muscle_term_args(const ArmModel<T>& m, Muscle mu, const MusclePath<T>& path, const T& omega,
                             const EffectInputs<T>& in) {
  TermArgs<T> a;
  a.experiment = m.experiment;
  a.in = &in;
  a.side = static_cast<int>(mu);
  a.omega = omega;
  a.x0 = natural_length(mu, m.arm);
  a.stretch = bulk_length(mu, m.arm, path.l) - a.x0;
  a.velocity = path.dl * omega;
  return a;
}

/// The arguments of the joint-level terms.
template <typename T>
TermArgs<T> joint_term_args(const ArmModel<T>& m, const T& theta, const T& omega, const EffectInputs<T>& in) {
  TermArgs<T> a;
  a.experiment = m.experiment;
  a.in = &in;
  a.theta = theta;
  a.omega = omega;
  return a;
}

}  // namespace detail

/// Gravity lever moment (m_arm d_arm + gravity-moment terms + m_load d_load) [kg m].
template <TermSet terms = TermSet::catalogue, typename T>
T gravity_moment(const ArmModel<T>& m) {
  T md = m.arm.m_arm * m.arm.d_arm;
  if constexpr (terms == TermSet::catalogue) add_constant_terms<Acts::gravity_moment>(m.effects, m.experiment, md);
  return md + m.m_load * m.arm.d_load;
}

/// The moment of inertia the dynamics use, J + (inertia terms) J_forearm [kg m^2], where
/// J_forearm = m_arm r_arm^2 / 4 + m_arm l_arm^2 / 3 is eq. 12's cylinder without the load:
/// an inertia error belongs to the forearm, whose shape eq. 12 assumes, not to the hand load,
/// a known mass at a measured distance (J's load part m_load d_load^2 is exact).
template <TermSet terms = TermSet::catalogue, typename T>
T effective_inertia(const ArmModel<T>& m) {
  if constexpr (terms == TermSet::none) return m.J;
  T f = T(0);
  add_constant_terms<Acts::inertia>(m.effects, m.experiment, f);
  if (f == T(0)) return m.J;  // bit-identical J without the term
  return m.J + f * inertia_eq12(m.arm, T(0));
}

/// The angle at which gravity acts, theta + gravity-angle terms (the upper arm's orientation).
template <TermSet terms = TermSet::catalogue, typename T>
T gravity_angle(const ArmModel<T>& m, const T& theta) {
  T a = theta;
  if constexpr (terms == TermSet::catalogue) add_constant_terms<Acts::gravity_angle>(m.effects, m.experiment, a);
  return a;
}

/// Gravity factor at the model's upper-arm orientation, G(theta + gravity-angle terms): the
/// experiment's G (eqs. 2, 10, 11), or sin(. + phi) for a general posture (upper_arm_angle).
template <TermSet terms = TermSet::catalogue, typename T>
T model_gravity_factor(const ArmModel<T>& m, const T& theta) {
  if (m.upper_arm_angle) return gravity_factor_at(*m.upper_arm_angle, gravity_angle<terms>(m, theta));
  return gravity_factor(m.experiment, gravity_angle<terms>(m, theta));
}

namespace detail {

/// model_gravity_factor at theta given cos(theta) and sin(theta), which the biceps path has
/// computed already: eq. 2's sin(theta) and eq. 10's cos(theta) are those values exactly
/// when no gravity-angle term moves the angle (the journal's model); otherwise, and for
/// eq. 11 and a general posture, it is computed as model_gravity_factor does.
template <TermSet terms, typename T>
T gravity_factor_cs(const ArmModel<T>& m, const T& theta, const T& cos_theta, const T& sin_theta) {
  if (terms == TermSet::none && !m.upper_arm_angle) {
    if (m.experiment == Experiment::extension_vertical) return sin_theta;
    if (m.experiment == Experiment::flexion_horizontal) return cos_theta;
  }
  return model_gravity_factor<terms>(m, theta);
}

}  // namespace detail

/// dG/dtheta at the model's upper-arm orientation (model_gravity_factor).
template <typename T>
T model_gravity_factor_derivative(const ArmModel<T>& m, const T& theta) {
  if (m.upper_arm_angle) return gravity_factor_derivative_at(*m.upper_arm_angle, gravity_angle(m, theta));
  return gravity_factor_derivative(m.experiment, gravity_angle(m, theta));
}

/// Muscle i's unclipped tension with the candidate muscle terms: eq. 3 with F_CE,i plus the
/// activation terms as the contractile force, plus the passive terms [N]. Its zero crossing
/// is the slack surface.
template <TermSet terms = TermSet::catalogue, typename T>
T muscle_tension_unclipped(const ArmModel<T>& m, Muscle mu, const MusclePath<T>& path, const T& omega,
                           const T& F_CE, const EffectInputs<T>& in) {
  if constexpr (terms == TermSet::none) return muscle_force_unclipped(mu, m.arm, m.params, path, omega, F_CE);
  TermArgs<T> a = detail::muscle_term_args(m, mu, path, omega, in);
  T F_active = F_CE;
  detail::for_each_active_term<Acts::muscle_activation>(m.effects, [&](auto slot, const T* block) {
    a.p = block;
    F_active += decltype(slot)::type::value(a);
  });
  T F = muscle_force_unclipped(mu, m.arm, m.params, path, omega, F_active);
  detail::for_each_active_term<Acts::muscle_passive>(m.effects, [&](auto slot, const T* block) {
    a.p = block;
    F += decltype(slot)::type::value(a);
  });
  return F;
}

/// Torques of the joint-level candidate terms: damping terms, limit terms (in the limit zone
/// `zone`), joint terms.
template <TermSet terms = TermSet::catalogue, typename T>
void add_joint_effects(const ArmModel<T>& m, LimitZone zone, const T& theta, const T& omega,
                       const EffectInputs<T>& in, TorqueTerms<T>& t) {
  if constexpr (terms == TermSet::none) {
    t.damping_terms = t.limit_terms = t.joint_terms = T(0);
    return;
  }
  TermArgs<T> a = detail::joint_term_args(m, theta, omega, in);
  t.damping_terms = T(0);
  detail::for_each_active_term<Acts::joint_damping>(m.effects, [&](auto slot, const T* block) {
    a.p = block;
    t.damping_terms += decltype(slot)::type::value(a);
  });
  t.limit_terms = T(0);
  if (zone != LimitZone::none) {
    TermArgs<T> l = a;
    l.side = zone == LimitZone::extension ? 0 : 1;
    l.depth = theta - (zone == LimitZone::extension ? m.limits.theta_lim1 : m.limits.theta_lim2);
    detail::for_each_active_term<Acts::limit_torque>(m.effects, [&](auto slot, const T* block) {
      l.p = block;
      t.limit_terms += decltype(slot)::type::value(l);
    });
  }
  t.joint_terms = T(0);
  detail::for_each_active_term<Acts::joint_torque>(m.effects, [&](auto slot, const T* block) {
    a.p = block;
    t.joint_terms += decltype(slot)::type::value(a);
  });
}

/// All torque terms in a given mode. Tensions of taut muscles are their unclipped Hill forces
/// (eq. 3); slack muscles carry none. Limit torques follow eqs. 8-9 with zone and damper
/// taken from the mode (see limit_torque). cos(theta) and sin(theta) are computed once, for
/// the biceps path and, where they are the gravity factor, for gravity.
template <TermSet terms = TermSet::catalogue, typename T>
TorqueTerms<T> torque_terms(const ArmModel<T>& m, const Mode& mode, const T& theta, const T& omega,
                            const ActiveForces<T>& fce = {}, const EffectInputs<T>& in = {}) {
  using std::cos;
  using std::sin;
  const T cos_theta = cos(theta), sin_theta = sin(theta);
  const MusclePath<T> p1 = biceps_path_cs(m.arm, cos_theta, sin_theta);
  const MusclePath<T> p2 = triceps_path(m.arm, theta);
  TorqueTerms<T> t;
  t.gravity = gravity_moment<terms>(m) * m.g * detail::gravity_factor_cs<terms>(m, theta, cos_theta, sin_theta);
  t.joint_damping = -m.params.b_arm * omega;
  t.F1 = mode.taut[0] ? muscle_tension_unclipped<terms>(m, Muscle::biceps, p1, omega, fce.F_CE1, in) : T(0);
  t.F2 = mode.taut[1] ? muscle_tension_unclipped<terms>(m, Muscle::triceps, p2, omega, fce.F_CE2, in) : T(0);
  t.biceps = muscle_torque(m.sign, t.F1, p1.dl);
  t.triceps = muscle_torque(m.sign, t.F2, p2.dl);
  const T tau_lim = limit_torque(mode.zone, mode.limit_damping, m.limits, m.params, theta, omega);
  t.lim1 = mode.zone == LimitZone::extension ? tau_lim : T(0);
  t.lim2 = mode.zone == LimitZone::flexion ? tau_lim : T(0);
  add_joint_effects<terms>(m, mode.zone, theta, omega, in, t);
  return t;
}

/// The same torques decided directly from the state, as the paper writes them: F_i =
/// max(0, F_i unclipped) (eq. 3) and eqs. 8-9 by sign tests. Equal to torque_terms in the
/// mode that mode_from_state gives, away from switching surfaces.
template <typename T>
TorqueTerms<T> torque_terms_from_state(const ArmModel<T>& m, const T& theta, const T& omega,
                                       const ActiveForces<T>& fce = {},
                                       const EffectInputs<T>& in = {}) {
  const MusclePath<T> p1 = biceps_path(m.arm, theta);
  const MusclePath<T> p2 = triceps_path(m.arm, theta);
  TorqueTerms<T> t;
  t.gravity = gravity_moment(m) * m.g * model_gravity_factor(m, theta);
  t.joint_damping = -m.params.b_arm * omega;
  const T f1 = muscle_tension_unclipped(m, Muscle::biceps, p1, omega, fce.F_CE1, in);
  const T f2 = muscle_tension_unclipped(m, Muscle::triceps, p2, omega, fce.F_CE2, in);
  t.F1 = f1 > T(0) ? f1 : T(0);
  t.F2 = f2 > T(0) ? f2 : T(0);
  t.biceps = muscle_torque(m.sign, t.F1, p1.dl);
  t.triceps = muscle_torque(m.sign, t.F2, p2.dl);
  const auto lim = limit_torques_eq8_9(m.limits, m.params, theta, omega);
  t.lim1 = lim[0];
  t.lim2 = lim[1];
  const LimitZone zone = theta > m.limits.theta_lim1   ? LimitZone::extension
                         : theta < m.limits.theta_lim2 ? LimitZone::flexion
                                                       : LimitZone::none;
  add_joint_effects(m, zone, theta, omega, in, t);
  return t;
}

/// theta'' = (sum of torques) / J in a given mode (eqs. 2, 10, 11) [rad/s^2].
template <TermSet terms = TermSet::catalogue, typename T>
T acceleration(const ArmModel<T>& m, const Mode& mode, const T& theta, const T& omega,
               const ActiveForces<T>& fce = {}, const EffectInputs<T>& in = {}) {
  return torque_terms<terms>(m, mode, theta, omega, fce, in).total() / effective_inertia<terms>(m);
}

/// Partial derivatives of theta'' with respect to theta and theta' in a mode; the Jacobian
/// of the first-order system is [[0, 1], [dtheta, domega]].
template <typename T>
struct AccelerationJacobian {
  T dtheta;  ///< d theta'' / d theta [1/s^2]
  T domega;  ///< d theta'' / d theta' [1/s]
};

/// Derivatives of acceleration(): the journal's model analytically, each candidate term
/// through its partials with respect to the variables of its place (its own partials() or
/// automatic differentiation of its value(), detail::term_partials), by the chain rule
/// here. The tests check the whole against central differences and AutoDiffScalar through
/// the templated model. For muscle i taut, with a = dl_i/dtheta, F = F_i, k and b the
/// spring and damper plus the muscle terms' dF/ds and dF/dx':
///   d tau_i/d theta = -s [(b a' theta' + k a) a + F a'],  d tau_i/d theta' = -s b a^2
/// (s = +1 consistent, -1 as printed).
template <typename T>
AccelerationJacobian<T> acceleration_jacobian(const ArmModel<T>& m, const Mode& mode,
                                              const T& theta, const T& omega,
                                              const ActiveForces<T>& fce = {},
                                              const EffectInputs<T>& in = {}) {
  const T s = m.sign == MuscleTorqueSign::consistent ? T(1) : T(-1);
  T dth = gravity_moment(m) * m.g * model_gravity_factor_derivative(m, theta);
  T dom = -m.params.b_arm;
  TermArgs<T> a = detail::joint_term_args(m, theta, omega, in);
  auto add_joint = [&](auto slot, const T* block) {
    a.p = block;
    const TermPartials<T> d = detail::term_partials<typename decltype(slot)::type>(a);
    dth += d.d1;
    dom += d.d2;
  };
  detail::for_each_active_term<Acts::joint_damping>(m.effects, add_joint);
  detail::for_each_active_term<Acts::joint_torque>(m.effects, add_joint);
  const std::array<Muscle, 2> muscles{Muscle::biceps, Muscle::triceps};
  const std::array<T, 2> F_CE{fce.F_CE1, fce.F_CE2};
  for (int i = 0; i < 2; ++i) {
    if (!mode.taut[i]) continue;
    const Muscle mu = muscles[i];
    const MusclePath<T> p = muscle_path(mu, m.arm, theta);
    T k = muscle_spring(mu, m.params);
    T b = muscle_damper(mu, m.params);
    const T F = muscle_tension_unclipped(m, mu, p, omega, F_CE[i], in);
    TermArgs<T> ma = detail::muscle_term_args(m, mu, p, omega, in);
    auto add_muscle = [&](auto slot, const T* block) {
      ma.p = block;
      const TermPartials<T> d = detail::term_partials<typename decltype(slot)::type>(ma);
      k += d.d1;  // dF/ds: ds/dtheta = a, like the spring's
      b += d.d2;  // dF/dx': dx'/dtheta' = a, like the damper's
    };
    detail::for_each_active_term<Acts::muscle_activation>(m.effects, add_muscle);
    detail::for_each_active_term<Acts::muscle_passive>(m.effects, add_muscle);
    const T dF_dtheta = b * p.d2l * omega + k * p.dl;
    dth -= s * (dF_dtheta * p.dl + F * p.d2l);
    dom -= s * b * p.dl * p.dl;
  }
  if (mode.zone != LimitZone::none) {
    dth -= m.params.k_lim;
    if (mode.limit_damping) dom -= m.params.b_lim;
    const bool ext = mode.zone == LimitZone::extension;
    TermArgs<T> l = a;
    l.side = ext ? 0 : 1;
    l.depth = theta - (ext ? m.limits.theta_lim1 : m.limits.theta_lim2);
    detail::for_each_active_term<Acts::limit_torque>(m.effects, [&](auto slot, const T* block) {
      l.p = block;
      const TermPartials<T> d = detail::term_partials<typename decltype(slot)::type>(l);
      dth += d.d1;  // d depth / d theta = 1
      dom += d.d2;
    });
  }
  const T J = effective_inertia(m);
  return {dth / J, dom / J};
}

/// True if no candidate term acts on muscle mu's tension (no active muscle term has a
/// non-zero amplitude for this muscle or for both).
template <typename T>
bool muscle_effects_inert(const ArmModel<T>& m, Muscle mu) {
  const int i = static_cast<int>(mu);
  bool inert = true;
  auto check = [&](auto slot, const T* block) {
    using Term = typename decltype(slot)::type;
    for (std::size_t k = 0; k < Term::params.size(); ++k) {
      const ParamSpec& p = Term::params[k];
      if (p.kind != ParamKind::amplitude || (p.side != -1 && p.side != i)) continue;
      for (std::size_t j = 0; j < slot_width(p); ++j)
        if (block[slot_of(Term::params, k) + j] != T(0)) inert = false;
    }
  };
  detail::for_each_active_term<Acts::muscle_activation>(m.effects, check);
  detail::for_each_active_term<Acts::muscle_passive>(m.effects, check);
  return inert;
}
/// The switching functions of a mode, g[switch_count]; the mode changes where one crosses
/// zero. switch_limit_rate is theta' inside a limit zone and the constant 1 outside (no event
/// there). A muscle with k = b = 0 and no active force never switches (constant 1).
template <TermSet terms = TermSet::catalogue, typename T>
void switching_functions(const ArmModel<T>& m, const Mode& mode, const T& theta, const T& omega,
                         const ActiveForces<T>& fce, T* g, const EffectInputs<T>& in = {}) {
  g[switch_lim1] = theta - m.limits.theta_lim1;
  g[switch_lim2] = theta - m.limits.theta_lim2;
  g[switch_limit_rate] = mode.zone == LimitZone::none ? T(1) : omega;
  const std::array<Muscle, 2> muscles{Muscle::biceps, Muscle::triceps};
  const std::array<T, 2> F_CE{fce.F_CE1, fce.F_CE2};
  for (int i = 0; i < 2; ++i) {
    const Muscle mu = muscles[i];
    const bool inert = muscle_spring(mu, m.params) == T(0) && muscle_damper(mu, m.params) == T(0) &&
                       F_CE[i] == T(0) && (terms == TermSet::none || muscle_effects_inert(m, mu));
    g[switch_biceps + i] =
        inert ? T(1) : muscle_tension_unclipped<terms>(m, mu, muscle_path(mu, m.arm, theta), omega, F_CE[i], in);
  }
}

namespace detail {
template <typename T>
int sign_of(const T& v) { return (v > T(0)) - (v < T(0)); }
}  // namespace detail

/// The mode the state (theta, theta') is in. `crossing`, when given, holds for each switching
/// function the direction (+1 / -1, 0 = none) in which it has just crossed zero, as an
/// integrator's root finder reports; those components follow the crossing direction, the
/// others the sign of their function. A function exactly zero takes the sign it is about to
/// have (its first non-vanishing time derivative), so a start on a surface (experiment 2
/// starts at theta_lim1) enters the right mode.
template <typename T>
Mode mode_from_state(const ArmModel<T>& m, const T& theta, const T& omega,
                     const ActiveForces<T>& fce = {}, const int* crossing = nullptr,
                     const EffectInputs<T>& in = {}) {
  using detail::sign_of;
  // Provisional mode by strict signs; ties resolved below with the acceleration it gives
  // (the tied terms are continuous across their surface, so the tie does not matter there).
  Mode mode;
  mode.zone = theta > m.limits.theta_lim1 ? LimitZone::extension
              : theta < m.limits.theta_lim2 ? LimitZone::flexion
                                            : LimitZone::none;
  std::array<T, switch_count> g;
  switching_functions(m, mode, theta, omega, fce, g.data(), in);
  mode.taut = {g[switch_biceps] > T(0), g[switch_triceps] > T(0)};
  mode.limit_damping = (mode.zone == LimitZone::extension && omega > T(0)) ||
                       (mode.zone == LimitZone::flexion && omega < T(0));
  const T acc = acceleration(m, mode, theta, omega, fce, in);

  auto direction = [&](int i, const T& value, const T& rate, const T& second) {
    if (crossing && crossing[i] != 0) return crossing[i];
    if (int s = sign_of(value)) return s;
    if (int s = sign_of(rate)) return s;
    return sign_of(second);
  };
  const int s1 = direction(switch_lim1, g[switch_lim1], omega, acc);
  const int s2 = direction(switch_lim2, g[switch_lim2], omega, acc);
  mode.zone = s1 > 0 ? LimitZone::extension : s2 < 0 ? LimitZone::flexion : LimitZone::none;
  const int sw = direction(switch_limit_rate, omega, acc, T(0));
  mode.limit_damping = (mode.zone == LimitZone::extension && sw > 0) ||
                       (mode.zone == LimitZone::flexion && sw < 0);
  const std::array<Muscle, 2> muscles{Muscle::biceps, Muscle::triceps};
  for (int i = 0; i < 2; ++i) {
    const Muscle mu = muscles[i];
    const MusclePath<T> p = muscle_path(mu, m.arm, theta);
    const T k = muscle_spring(mu, m.params);
    const T b = muscle_damper(mu, m.params);
    // dF/dt ignoring dF_CE/dt, and the sign dF/dt takes once theta' has grown from zero.
    const T rate = k * p.dl * omega + b * (p.d2l * omega * omega + p.dl * acc);
    mode.taut[i] = direction(switch_biceps + i, g[switch_biceps + i], rate, p.dl * acc) > 0;
  }
  return mode;
}

/// Energy stored in the conservative parts of the model [J]. With all dampers zero, no
/// active force and the consistent sign, total() is a constant of the motion.
template <typename T>
struct EnergyTerms {
  T kinetic;   ///< J theta'^2 / 2
  T gravity;   ///< (m_arm d_arm + m_load d_load) g P(theta), -dP/dtheta = G(theta)
  T biceps;    ///< k_m1 (x_1 - x_10)^2 / 2 while x_1 > x_10 (slack: 0)
  T triceps;   ///< k_m2 (x_2 - x_20)^2 / 2 while x_2 > x_20
  T limits;    ///< k_lim (theta - theta_lim)^2 / 2 inside a limit zone

  /// The total stored energy [J].
  T total() const { return kinetic + gravity + biceps + triceps + limits; }
};

/// The energy terms of the model at (theta [rad], theta' [rad/s]) [J]: J theta'^2 / 2, the
/// gravity potential (m_arm d_arm + m_load d_load) g P(theta) with -dP/dtheta = G (of the
/// experiment or the general posture), the parallel springs' k_mi (x_i - x_i0)^2 / 2 while
/// stretched (eq. 3; a slack muscle stores none) and the limit spring's k_lim depth^2 / 2
/// (eqs. 8-9). The candidate terms are not included (most are not conservative).
template <typename T>
EnergyTerms<T> energy_terms(const ArmModel<T>& m, const T& theta, const T& omega) {
  EnergyTerms<T> e;
  e.kinetic = m.J * omega * omega / T(2);
  e.gravity = gravity_moment(m) * m.g *
              (m.upper_arm_angle ? gravity_potential_factor_at(*m.upper_arm_angle, theta)
                                 : gravity_potential_factor(m.experiment, theta));
  auto elastic = [&](Muscle mu) {
    const T x = bulk_length(mu, m.arm, muscle_path(mu, m.arm, theta).l);
    const T stretch = x - natural_length(mu, m.arm);
    return stretch > T(0) ? muscle_spring(mu, m.params) * stretch * stretch / T(2) : T(0);
  };
  e.biceps = elastic(Muscle::biceps);
  e.triceps = elastic(Muscle::triceps);
  T depth = T(0);
  if (theta > m.limits.theta_lim1) depth = theta - m.limits.theta_lim1;
  if (theta < m.limits.theta_lim2) depth = theta - m.limits.theta_lim2;
  e.limits = m.params.k_lim * depth * depth / T(2);
  return e;
}

/// Per-simulation mutable state of the header-level dynamics: the current mode and the
/// active forces at the current time. Kept apart from the const ArmModel, so that one model
/// can be simulated by several threads, each with its own workspace.
template <typename T = double>
struct Workspace {
  Mode mode;
  ActiveForces<T> fce;
  EffectInputs<T> in;
};

/// State derivative of the first-order system y = (theta, theta'):  y' = (theta', theta'').
template <typename T>
std::array<T, 2> state_derivative(const ArmModel<T>& m, const Workspace<T>& ws,
                                  const std::array<T, 2>& y) {
  return {y[1], acceleration(m, ws.mode, y[0], y[1], ws.fce, ws.in)};
}

}  // namespace armfit
