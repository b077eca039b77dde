// The one list of candidate terms. Adding a term: its header in this folder and one line in
// Registry below (at the end, so that the catalogue order of the others stays). The order
// is the catalogue's: the order of names in reports, of screening ties, of the parameter
// layout, and within a place (Acts) the order in which the model sums.
#pragma once

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "armfit/terms/angle_offset.hpp"
#include "armfit/terms/fading_muscle_tone.hpp"
#include "armfit/terms/gravity_moment_error.hpp"
#include "armfit/terms/inertia_error.hpp"
#include "armfit/terms/joint_centre_error.hpp"
#include "armfit/terms/joint_coulomb_friction.hpp"
#include "armfit/terms/joint_limit_stiffening.hpp"
#include "armfit/terms/muscle_passive_nonlinear.hpp"
#include "armfit/terms/orientation_offset.hpp"
#include "armfit/terms/orientation_per_experiment.hpp"
#include "armfit/terms/quadratic_damping.hpp"
#include "armfit/terms/residual_muscle_tone.hpp"
#include "armfit/terms/stretch_reflex.hpp"
#include "armfit/terms/thixotropy.hpp"

namespace armfit {

template <typename... Terms>
struct TermList {
  static constexpr std::size_t size = sizeof...(Terms);
};

using Registry = TermList<terms::JointCoulombFriction, terms::JointLimitStiffening, terms::MusclePassiveNonlinear,
                          terms::ResidualMuscleTone, terms::InertiaError, terms::GravityMomentError,
                          terms::OrientationOffset, terms::StretchReflex, terms::QuadraticDamping,
                          terms::AngleOffset, terms::Thixotropy, terms::FadingMuscleTone,
                          terms::OrientationPerExperiment, terms::JointCentreError>;

/// Term `Wide` contains term `Narrow`: Wide's per-experiment parameter WideParam, equal in
/// every experiment to Narrow's parameter NarrowParam, is the same model. The two are never
/// fitted together (the pair would be collinear): the diagnosis does not propose Narrow while
/// Wide is in the model, and a candidate Wide takes over Narrow's value (diagnose/screening).
template <typename Wide, std::size_t WideParam, typename Narrow, std::size_t NarrowParam>
struct Contains {
  using wide = Wide;
  using narrow = Narrow;
  static constexpr std::size_t wide_param = WideParam, narrow_param = NarrowParam;
};

/// Every containment between registered terms.
using Containments = std::tuple<Contains<terms::OrientationPerExperiment, terms::OrientationPerExperiment::phi_exp,
                                         terms::OrientationOffset, terms::OrientationOffset::phi>>;

/// A registered term with its position in the catalogue and its block in the flat layout of
/// EffectParams.
template <typename Term, std::size_t Index, std::size_t Offset>
struct TermSlot {
  using type = Term;
  static constexpr std::size_t index = Index;
  static constexpr std::size_t offset = Offset;
  static constexpr std::size_t width = block_width(Term::params);
};

namespace detail {

template <std::size_t I, std::size_t Offset, typename F, typename Term, typename... Rest>
constexpr void for_each_term_impl(F& f) {
  f(TermSlot<Term, I, Offset>{});
  if constexpr (sizeof...(Rest) > 0)
    for_each_term_impl<I + 1, Offset + block_width(Term::params), F, Rest...>(f);
}

template <typename F, typename... Terms>
constexpr void for_each_term_in(TermList<Terms...>, F& f) {
  for_each_term_impl<0, 0, F, Terms...>(f);
}

template <typename... Terms>
constexpr std::size_t total_width(TermList<Terms...>) {
  return (std::size_t{0} + ... + block_width(Terms::params));
}

// Whether Term declares partials() / a delay parameter.
template <typename Term, typename = void>
struct has_partials : std::false_type {};
template <typename Term>
struct has_partials<Term, std::void_t<decltype(Term::template partials<double>(std::declval<const TermArgs<double>&>()))>>
    : std::true_type {};
template <typename Term, typename = void>
struct has_delay : std::false_type {};
template <typename Term>
struct has_delay<Term, std::void_t<decltype(Term::delay_param)>> : std::true_type {};

template <typename Term, std::size_t I>
constexpr std::size_t index_in(TermList<>) {
  return I;
}
template <typename Term, std::size_t I, typename First, typename... Rest>
constexpr std::size_t index_in(TermList<First, Rest...>) {
  if constexpr (std::is_same_v<Term, First>)
    return I;
  else
    return index_in<Term, I + 1>(TermList<Rest...>{});
}

}  // namespace detail

/// The catalogue index of a registered term.
template <typename Term>
constexpr std::size_t term_index() {
  constexpr std::size_t i = detail::index_in<Term, 0>(Registry{});
  static_assert(i < Registry::size, "not a registered term");
  return i;
}

/// Calls f(TermSlot<Term, index, offset>{}) for every registered term, in catalogue order.
template <typename F>
constexpr void for_each_term(F&& f) {
  detail::for_each_term_in(Registry{}, f);
}

/// Number of registered terms.
inline constexpr std::size_t effect_count = Registry::size;

/// Number of values of all terms (amplitudes, shape parameters, per-experiment slots).
inline constexpr std::size_t effect_value_count = detail::total_width(Registry{});

}  // namespace armfit
