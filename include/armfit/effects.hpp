// Physics the journal's model leaves out: the catalogue of candidate terms that the
// diagnosis (src/diagnose) can add to the equation of motion, and that the synthetic-recording
// generator can hide in its recordings. Each term is one header in armfit/terms/ and one
// line of the list in armfit/terms/registry.hpp; this header only turns the list into data
// (the values of all terms' parameters, the catalogue's descriptions) and never names a
// term. With every amplitude zero the model is exactly the journal's (eqs. 1-12):
//
//   J (1 + inertia) theta'' = tau_lim + limit terms + tau_biceps + tau_triceps
//                             + (m_arm d_arm + gravity moment + m_load d_load) g G(theta + angle)
//                             - b_arm theta' + damping terms + joint terms
//   F_i = max(0, Hill(F_CE,i + activation terms) + passive terms)
//   theta_measured = theta + measurement terms(theta)
//
// (see Acts in armfit/terms/term.hpp, and armfit/model.hpp for the sums).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "armfit/parameters.hpp"
#include "armfit/terms/dual.hpp"
#include "armfit/terms/registry.hpp"

namespace armfit {

namespace detail {

/// Every term's parameters at their defaults (amplitudes zero, shapes at their fixed values).
template <typename T>
std::array<T, effect_value_count> default_effect_values() {
  std::array<T, effect_value_count> v{};
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    for (std::size_t k = 0; k < Term::params.size(); ++k)
      for (std::size_t j = 0; j < slot_width(Term::params[k]); ++j)
        v[slot.offset + slot_of(Term::params, k) + j] = T(Term::params[k].value);
  });
  return v;
}

}  // namespace detail

/// The values of every term's parameters, in catalogue order, each term's block laid out as
/// its params (slot_of). Default: amplitudes zero (the journal's model), shape parameters at
/// their fixed values.
template <typename T = double>
struct EffectParams {
  static constexpr std::size_t size = effect_value_count;
  std::array<T, size> v;

  EffectParams() {
    static const std::array<T, size> defaults = detail::default_effect_values<T>();
    v = defaults;
  }

  /// The flat values, in catalogue order (the fit's parameter vector).
  const std::array<T, size>& as_array() const { return v; }
  /// From flat values in the order of as_array().
  static EffectParams from_array(const std::array<T, size>& a) {
    EffectParams e;
    e.v = a;
    return e;
  }
  /// The same values in scalar type U.
  template <typename U>
  EffectParams<U> cast() const {
    EffectParams<U> e;
    for (std::size_t i = 0; i < size; ++i) e.v[i] = U(v[i]);
    return e;
  }
  /// The value of a parameter by name (a per-experiment one's by `<name>` for the first
  /// experiment's or `<name><experiment>` for any one's); throws
  /// std::out_of_range for an unknown name.
  T& operator[](std::string_view name);
  const T& operator[](std::string_view name) const { return const_cast<EffectParams&>(*this)[name]; }
  /// Whether any term is on (an amplitude non-zero).
  bool any() const;
};

namespace detail {
/// Number of slots of Term's amplitudes (a per-experiment amplitude has one per experiment).
template <typename Term>
constexpr std::size_t amplitude_slot_count() {
  std::size_t n = 0;
  for (std::size_t k = 0; k < Term::params.size(); ++k)
    if (Term::params[k].kind == ParamKind::amplitude) n += slot_width(Term::params[k]);
  return n;
}
/// The positions of Term's amplitude slots in its block, in parameter order.
template <typename Term>
constexpr std::array<std::size_t, amplitude_slot_count<Term>()> amplitude_slots() {
  std::array<std::size_t, amplitude_slot_count<Term>()> s{};
  std::size_t n = 0;
  for (std::size_t k = 0; k < Term::params.size(); ++k)
    if (Term::params[k].kind == ParamKind::amplitude)
      for (std::size_t j = 0; j < slot_width(Term::params[k]); ++j) s[n++] = slot_of(Term::params, k) + j;
  return s;
}
}  // namespace detail

/// Whether the term whose block starts at `block` is on: one of its amplitudes non-zero.
/// The amplitudes' positions are worked out at compile time: the model asks this for every
/// term at every right-hand side (a loop over the descriptors was 15 % of a simulation).
template <typename Term, typename T>
bool term_on(const T* block) {
  static constexpr auto slots = detail::amplitude_slots<Term>();
  for (std::size_t i : slots)
    if (block[i] != T(0)) return true;
  return false;
}

/// One parameter of a catalogue term (its ParamSpec, the same description the passive
/// parameters have), with its position in EffectParams.
struct EffectParameterInfo : ParamSpec {
  std::size_t index;        ///< position in EffectParams::as_array() (first experiment's slot)
  /// 0: one value for all experiments. 1, 2, 3: the value of a per-experiment parameter for
  /// that experiment alone (EffectInfo::params lists one entry per experiment, named
  /// `<name><experiment>`, its index that experiment's slot).
  int experiment = 0;
};

/// One term of the catalogue.
struct EffectInfo {
  std::string_view name;      ///< TermDescription::name
  std::string_view physics;   ///< one plain sentence: what is missing
  std::string_view equation;  ///< where it enters the equations
  std::string_view signature; ///< its signature in the moment deviation dM(t)
  Acts acts;
  unsigned needs;             ///< Needs flags
  bool draw_side;
  /// The fitted parameters, in declaration order; a per-experiment one as one entry per
  /// experiment (phi_exp1, phi_exp2, phi_exp3), each a parameter of the fit.
  std::vector<EffectParameterInfo> params;
  std::size_t n_params;                     ///< params.size()
  std::vector<EffectParameterInfo> all;     ///< every parameter, fitted and fixed (a per-experiment one once)
  std::size_t offset, width;                ///< its block in EffectParams
  /// Containments (terms/registry.hpp): the catalogue index of the term whose model this one
  /// contains (effect_count: none), the EffectParams index of that term's parameter and the
  /// first slot of this term's per-experiment parameter that reproduces it.
  std::size_t contains = effect_count;
  std::size_t contains_from = 0, contains_into = 0;
};

namespace detail {

/// Storage of the per-experiment parameters' names (`<name><experiment>`): the catalogue's
/// string_views point into it for the program's lifetime.
inline std::string_view per_experiment_name(std::string_view name, int experiment) {
  static std::vector<std::unique_ptr<std::string>> store;
  store.push_back(std::make_unique<std::string>(std::string(name) + std::to_string(experiment)));
  return *store.back();
}

}  // namespace detail

/// The catalogue, in the registry's order (the order of names in reports and tests).
inline const std::vector<EffectInfo>& effect_catalogue() {
  static const std::vector<EffectInfo> c = [] {
    std::vector<EffectInfo> out;
    for_each_term([&](auto slot) {
      using Term = typename decltype(slot)::type;
      EffectInfo e{Term::info.name, Term::info.physics, Term::info.equation, Term::info.signature,
                   Term::info.acts, Term::info.needs, Term::info.draw_side, {}, 0, {}, slot.offset, slot.width};
      for (std::size_t k = 0; k < Term::params.size(); ++k) {
        const ParamSpec& p = Term::params[k];
        const EffectParameterInfo info{p, slot.offset + slot_of(Term::params, k)};
        e.all.push_back(info);
        if (!p.fitted) continue;
        if (!p.per_experiment) {
          e.params.push_back(info);
          continue;
        }
        for (std::size_t j = 0; j < experiment_slots; ++j) {
          EffectParameterInfo one = info;
          one.name = detail::per_experiment_name(p.name, static_cast<int>(j + 1));
          one.index = info.index + j;
          one.experiment = static_cast<int>(j + 1);
          e.params.push_back(one);
        }
      }
      e.n_params = e.params.size();
      out.push_back(std::move(e));
    });
    std::apply(
        [&](auto... pairs) {
          const auto mark = [&](auto pair) {
            using C = decltype(pair);
            EffectInfo& wide = out[term_index<typename C::wide>()];
            const EffectInfo& narrow = out[term_index<typename C::narrow>()];
            wide.contains = term_index<typename C::narrow>();
            wide.contains_from = narrow.offset + slot_of(C::narrow::params, C::narrow_param);
            wide.contains_into = wide.offset + slot_of(C::wide::params, C::wide_param);
          };
          (mark(pairs), ...);
        },
        Containments{});
    return out;
  }();
  return c;
}

/// The model's one parameter set: the seven passive parameters (passive_parameters), then
/// every term's parameters in catalogue order. Names are unique over it, so a flat file (a
/// final-model parameters file) can key every value by name.
inline const std::vector<ParamSpec>& model_parameters() {
  static const std::vector<ParamSpec> all = [] {
    std::vector<ParamSpec> out(passive_parameters.begin(), passive_parameters.end());
    for (const EffectInfo& e : effect_catalogue())
      for (const EffectParameterInfo& p : e.all) out.push_back(p);
    return out;
  }();
  return all;
}

/// The catalogue index of a term name, or effect_count if unknown.
inline std::size_t find_effect(std::string_view name) {
  const auto& c = effect_catalogue();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].name == name) return i;
  return effect_count;
}

template <typename T>
T& EffectParams<T>::operator[](std::string_view name) {
  for (const EffectInfo& e : effect_catalogue()) {
    for (const EffectParameterInfo& p : e.all)
      if (p.name == name) return v[p.index];
    for (const EffectParameterInfo& p : e.params)  // one experiment's value: phi_exp2
      if (p.experiment != 0 && p.name == name) return v[p.index];
  }
  throw std::out_of_range("no candidate-term parameter named \"" + std::string(name) + "\"");
}

template <typename T>
bool EffectParams<T>::any() const {
  bool on = false;
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    on = on || term_on<Term>(v.data() + slot.offset);
  });
  return on;
}

/// Whether catalogue term `effect` is on in e (an amplitude non-zero).
inline bool effect_active(const EffectParams<double>& e, std::size_t effect) {
  bool on = false;
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    if (slot.index == effect) on = term_on<Term>(e.v.data() + slot.offset);
  });
  return on;
}

/// Sum of the active terms acting at `place` that depend on the parameters (and the
/// experiment) only: inertia, gravity_moment, gravity_angle. Added to `acc` in catalogue
/// order.
template <Acts place, typename T>
void add_constant_terms(const EffectParams<T>& e, Experiment x, T& acc) {
  static_assert(place != Acts::measurement, "measurement terms depend on the angle: measurement_offset");
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    if constexpr (Term::info.acts == place) {
      const T* block = e.v.data() + slot.offset;
      if (term_on<Term>(block)) {
        TermArgs<T> a;
        a.p = block;
        a.experiment = x;
        acc += Term::value(a);
      }
    }
  });
}

namespace detail {

/// Sum of the active measurement terms at angle theta, evaluated in the scalar type A of
/// the angle (a dual number for the derivatives); the parameters are converted to A.
template <typename A, typename T>
A measurement_sum(const EffectParams<T>& e, Experiment x, const A& theta) {
  A acc = A(0);
  for_each_term([&](auto slot) {
    using Slot = decltype(slot);
    using Term = typename Slot::type;
    if constexpr (Term::info.acts == Acts::measurement) {
      const T* block = e.v.data() + Slot::offset;
      if (term_on<Term>(block)) {
        std::array<A, Slot::width> p;
        for (std::size_t k = 0; k < Slot::width; ++k) p[k] = A(block[k]);
        TermArgs<A> a;
        a.p = p.data();
        a.experiment = x;
        a.theta = theta;
        acc += Term::value(a);
      }
    }
  });
  return acc;
}

}  // namespace detail

/// The error of the measured angle at true angle theta in experiment x [rad]:
/// theta_measured = theta + m(theta), the sum of the terms acting at Acts::measurement.
template <typename T>
T measurement_offset(const EffectParams<T>& e, Experiment x, const T& theta) {
  return detail::measurement_sum<T>(e, x, theta);
}

/// Whether a measurement term is on: the measured angle is not the model's.
inline bool measurement_active(const EffectParams<double>& e) {
  bool on = false;
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    if constexpr (Term::info.acts == Acts::measurement) on = on || term_on<Term>(e.v.data() + slot.offset);
  });
  return on;
}

/// A simulated trajectory's angles turned into measured ones, theta + m(theta) (nothing to do
/// while no measurement term is on).
inline void add_measurement(const EffectParams<double>& e, Experiment x, std::vector<double>& theta) {
  if (!measurement_active(e)) return;
  for (double& th : theta) th += measurement_offset(e, x, th);
}

/// m(theta) and its first two derivatives by theta (the measured velocity is
/// theta' (1 + m'), the measured acceleration theta'' (1 + m') + theta'^2 m'').
struct MeasurementMap {
  double m = 0, dm = 0, d2m = 0;
};

inline MeasurementMap measurement_map(const EffectParams<double>& e, Experiment x, double theta) {
  using D = Dual<double>;
  using DD = Dual<D>;
  const DD th(D(theta, 1.0, 0.0), D(1.0), D(0.0));  // theta + eps1 + eps2, nested
  const DD s = detail::measurement_sum<DD>(e, x, th);
  return {s.v.v, s.v.d[0], s.d[0].d[0]};
}

/// The true angle whose measured angle is theta_m: the root of theta + m(theta) = theta_m,
/// by fixed-point iteration theta <- theta_m - m(theta), a contraction while |m'| < 1 (the
/// measurement terms' bounds keep |m'| <= 0.5). A constant m gives theta_m - m in one step.
inline double true_angle(const EffectParams<double>& e, Experiment x, double theta_m) {
  double th = theta_m - measurement_offset(e, x, theta_m);
  for (int i = 0; i < 100; ++i) {
    const double next = theta_m - measurement_offset(e, x, th);
    if (next == th) break;
    const bool converged = std::abs(next - th) <= 1e-15 * (1 + std::abs(th));
    th = next;
    if (converged) break;
  }
  return th;
}

/// The delay of the delayed state the active terms read [s]; 0 if none needs it. Terms
/// needing the delayed state share one history and must agree on the delay.
inline double delayed_state_lag(const EffectParams<double>& e) {
  double lag = 0;
  for_each_term([&](auto slot) {
    using Term = typename decltype(slot)::type;
    if constexpr ((Term::info.needs & needs_delayed_state) != 0) {
      static_assert(detail::has_delay<Term>::value, "a term needing the delayed state names its delay_param");
      const double* block = e.v.data() + slot.offset;
      if (term_on<Term>(block)) {
        const double d = block[slot_of(Term::params, Term::delay_param)];
        if (lag != 0 && d != lag)
          throw std::invalid_argument("candidate terms reading the delayed state disagree on its delay");
        lag = d;
      }
    }
  });
  return lag;
}

}  // namespace armfit
