// The free parameters of a refit as one vector: the seven passive parameters, then those of
// the listed catalogue terms, with their bounds, scales, names and units. Shared by the refit,
// the linearised fit and the parameter estimates of the diagnosis.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "records.hpp"
#include "residuals.hpp"

namespace armfit {

struct ParameterLayout {
  std::vector<std::size_t> effect_params;  ///< indices into EffectParams::as_array()
  std::vector<double> lo, hi, scale;
  std::vector<std::string> names, units;

  /// The passive parameters and those of the catalogue terms `effects` (catalogue indices).
  explicit ParameterLayout(const std::vector<std::size_t>& effects);

  /// The free parameters of `m`, in layout order.
  std::vector<double> pack(const ModelPoint& m) const;
  /// `base` with its free parameters replaced by x (layout order).
  ModelPoint unpack(const std::vector<double>& x, const ModelPoint& base) const;

  /// The free parameters x with their standard errors and 95 % intervals (1.96 SE, within
  /// the bounds).
  std::vector<EffectParameterEstimate> with_intervals(const std::vector<double>& x,
                                                      const std::vector<double>& se) const;
};

/// The catalogue terms active in `e` (effect_active), in catalogue order.
std::vector<std::size_t> active_effects(const EffectParams<double>& e);

/// `base` with the term `effect` added, sorted (the free terms of a candidate's refit).
std::vector<std::size_t> with_effect(std::vector<std::size_t> base, std::size_t effect);

}  // namespace armfit
