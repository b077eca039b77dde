#include "diagnose/step_test.hpp"

#include <algorithm>

#include "diagnose/statistics.hpp"

namespace armfit {

NestedFTest nested_f_test(double chi2_base, double chi2_term, double n_eff, std::size_t base_parameters,
                          std::size_t q) {
  NestedFTest t;
  if (q == 0) return t;  // nothing added (a term replacing one it contains, one experiment fitted): no test
  t.nu = n_eff - static_cast<double>(base_parameters + q);
  if (t.nu >= 1 && chi2_term > 0) {
    t.F = ((chi2_base - chi2_term) / static_cast<double>(q)) / (chi2_term / t.nu);
    t.p = f_sf(t.F, static_cast<double>(q), t.nu);
  }
  return t;
}

double per_candidate_alpha(double alpha, std::size_t n_tested) {
  return alpha / static_cast<double>(std::max<std::size_t>(n_tested, 1));
}

}  // namespace armfit
