#include "diagnose/step_validate.hpp"

namespace armfit {

std::vector<double> cross_validate(const ConfigurationSet& set, const ModelPoint& start,
                                   const std::vector<std::size_t>& free_effects,
                                   const std::vector<std::size_t>& configs) {
  const LinearisedFit lin = set.linearise(start, free_effects, configs);
  if (!lin.ok()) return {};
  return lin.leave_one_out();
}

CrossValidation compare_folds(const std::vector<double>& base, const std::vector<double>& term) {
  CrossValidation cv;
  if (base.empty() || term.size() != base.size()) return cv;
  double before = 0, after = 0;
  for (std::size_t f = 0; f < base.size(); ++f) {
    before += base[f];
    after += term[f];
    if (term[f] < base[f]) ++cv.folds_improved;
  }
  cv.folds = static_cast<int>(base.size());
  cv.mae_base = before / static_cast<double>(base.size());
  cv.mae_term = after / static_cast<double>(base.size());
  return cv;
}

}  // namespace armfit
