// The free parameters of a refit as one vector: the seven passive parameters, then those of
// the listed catalogue terms, with their bounds, scales, names and units. Shared by the refit,
// the linearised fit and the parameter estimates of the diagnosis.
//
// A per-experiment parameter is one free parameter per experiment (phi_exp1, phi_exp2,
// phi_exp3), but only for the experiments among the configurations fitted: the others' values
// are seen by no fitted recording, so they are held at zero (`held`), never left to drift.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "records.hpp"
#include "residuals.hpp"

namespace armfit {

/// The three experiments.
std::vector<Experiment> every_experiment();

/// The experiments of `targets` (each once, in order 1, 2, 3).
std::vector<Experiment> experiments_of(const std::vector<FitTarget>& targets);

struct ParameterLayout {
  std::vector<std::size_t> effect_params;  ///< indices into EffectParams::as_array()
  std::vector<double> lo, hi, scale;
  std::vector<std::string> names, units;
  /// Per-experiment values of experiments not fitted: EffectParams indices, held at zero by
  /// unpack, and their names (phi_exp1).
  std::vector<std::size_t> held;
  std::vector<std::string> held_names;

  /// The passive parameters and those of the catalogue terms `effects` (catalogue indices),
  /// fitted to configurations of the experiments `experiments`.
  explicit ParameterLayout(const std::vector<std::size_t>& effects,
                           const std::vector<Experiment>& experiments = every_experiment());

  /// Frees the shape parameters `shapes` too (after the others, within their bounds): for a
  /// linearisation whose uncertainties allow for the shape a grid chose.
  void add_shapes(const std::vector<EffectParameterInfo>& shapes);

  /// Number of free parameters.
  std::size_t size() const { return names.size(); }

  /// The free parameters of `m`, in layout order.
  std::vector<double> pack(const ModelPoint& m) const;
  /// `base` with its free parameters replaced by x (layout order) and the held values zero.
  ModelPoint unpack(const std::vector<double>& x, const ModelPoint& base) const;

  /// The free parameters x with their standard errors and 95 % intervals (1.96 SE, within
  /// the bounds).
  std::vector<EffectParameterEstimate> with_intervals(const std::vector<double>& x,
                                                      const std::vector<double>& se) const;

 private:
  void add_free(const EffectParameterInfo& p);
};

/// The catalogue terms active in `e` (effect_active), in catalogue order.
std::vector<std::size_t> active_effects(const EffectParams<double>& e);

/// `base` with the term `effect` added, sorted (the free terms of a candidate's refit);
/// without the term `effect` contains (EffectInfo::contains), whose value it takes over.
std::vector<std::size_t> with_effect(std::vector<std::size_t> base, std::size_t effect);

}  // namespace armfit
