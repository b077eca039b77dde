#include "diagnose/step_validate.hpp"

namespace armfit {

std::vector<double> cross_validate(const ConfigurationSet& set, const ModelPoint& start,
                                   const std::vector<std::size_t>& free_effects,
                                   const std::vector<std::size_t>& configs) {
  const LinearisedFit lin = set.linearise(start, free_effects, configs);
  if (!lin.ok()) return {};
  return lin.leave_one_out();
}

std::vector<double> cross_validate_choosing(const ConfigurationSet& set, const std::vector<ModelPoint>& variants,
                                            const std::vector<std::size_t>& free_effects,
                                            const std::vector<std::size_t>& configs,
                                            std::vector<std::size_t>* chosen) {
  if (chosen) chosen->clear();
  if (variants.size() == 1) {
    if (chosen) chosen->assign(configs.size(), 0);
    return cross_validate(set, variants[0], free_effects, configs);
  }
  std::vector<LinearisedFit> lins;
  for (const ModelPoint& v : variants) {
    lins.push_back(set.linearise(v, free_effects, configs));
    if (!lins.back().ok()) return {};
  }
  std::vector<double> out;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < configs.size(); ++i)
      if (i != c) others.push_back(i);
    std::size_t best = 0;
    double best_train = 0, best_left_out = 0;
    for (std::size_t k = 0; k < lins.size(); ++k) {
      const std::vector<double> x = lins[k].refit(others);
      double train = 0;
      for (std::size_t i : others) train += lins[k].predicted_mae(i, x);
      if (k == 0 || train < best_train) {
        best = k;
        best_train = train;
        best_left_out = lins[k].predicted_mae(c, x);
      }
    }
    out.push_back(best_left_out);
    if (chosen) chosen->push_back(best);
  }
  return out;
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
