// Describe what the catalogue cannot explain: a sparse fit of dM(t) over a generic library
// of terms (powers of theta and theta', sign(theta'), exponentials beyond the limits, time
// since release, ...), chosen by forward selection with an F-test on effective samples, the
// base model's parameter columns always included (they may absorb part of dM).
#pragma once

#include <vector>

#include "records.hpp"
#include "screening.hpp"

namespace armfit {

/// Forward selection of at most `max_terms` library terms on the rows of `configs` (indices
/// into the problem's configurations), stopping when the next term's F-test p exceeds
/// `alpha`; `n_eff` is the effective number of independent samples of those rows.
/// explained_fraction receives the fraction of the weighted dM variance the chosen terms explain.
std::vector<SparseTerm> sparse_description(const ScreeningProblem& problem,
                                           const std::vector<ScreeningRows>& rows,
                                           const std::vector<std::size_t>& configs,
                                           const JointLimits<double>& limits, double n_eff,
                                           double& explained_fraction, int max_terms = 4,
                                           double alpha = 0.01);

}  // namespace armfit
