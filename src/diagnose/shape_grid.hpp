// The shape parameters the diagnosis profiles (ParamSpec::grid, armfit/terms/*.hpp): when a
// term is a candidate, each combination of its shapes' grid values is a variant of it that
// the screen scores and the refit tries; the best variant's shapes are the term's. A shape
// chosen from a grid is a parameter the data determined, and the F-test counts it as one.
#pragma once

#include <cstddef>
#include <vector>

#include "armfit/effects.hpp"

namespace armfit {

/// The profiled shape parameters of catalogue term `effect` (profiled(), in declaration order).
std::vector<EffectParameterInfo> profiled_shapes(std::size_t effect);

/// Parameters catalogue term `effect` adds to a model: its fitted ones and its profiled shapes.
std::size_t counted_parameters(std::size_t effect);

/// Parameters the term adds with its shapes as in `at`: its fitted ones, and its profiled
/// shapes if any of them differs from its fixed value. The fixed shapes are the catalogue's
/// hypothesis, stated before the data; a shape moved from it was chosen by the data.
std::size_t counted_parameters(std::size_t effect, const EffectParams<double>& at);

/// `base` with the profiled shapes of term `effect` set to every combination of their grid
/// values, the first shape varying slowest; { base } for a term without profiled shapes.
std::vector<EffectParams<double>> shape_grid(const EffectParams<double>& base, std::size_t effect);

/// Whether `e` holds term `effect`'s profiled shapes at their fixed values.
bool fixed_shapes(const EffectParams<double>& e, std::size_t effect);

/// Whether `a` and `b` hold the same values of term `effect`'s profiled shapes.
bool same_shapes(const EffectParams<double>& a, const EffectParams<double>& b, std::size_t effect);

}  // namespace armfit
