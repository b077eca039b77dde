// Step "test": is a candidate's improvement of the fit significant? A nested F-test of the
// residual statistic chi2 (residuals.hpp) before and after adding the term's q parameters,
// over the fitted configurations' effective samples; each of the candidates refitted in a
// round is tested at alpha over their number (Bonferroni).
#pragma once

#include <cstddef>

namespace armfit {

struct NestedFTest {
  double nu = 0;  ///< denominator degrees of freedom: n_eff - (base parameters + q)
  double F = 0;   ///< ((chi2_base - chi2_term) / q) / (chi2_term / nu); 0 if not computed
  double p = 1;   ///< P(F(q, nu) > F); 1 if not computed
  /// Enough effective samples for the test (nu >= 1).
  bool testable() const { return nu >= 1; }
};

/// The F-test of the term's q added parameters on top of `base_parameters` free ones. F and
/// p are computed when q >= 1, nu >= 1 and chi2_term > 0 (otherwise nu 0: not testable).
NestedFTest nested_f_test(double chi2_base, double chi2_term, double n_eff, std::size_t base_parameters,
                          std::size_t q);

/// The level each of `n_tested` candidates is tested at: alpha / max(n_tested, 1).
double per_candidate_alpha(double alpha, std::size_t n_tested);

}  // namespace armfit
