#include "diagnose/step_screen.hpp"

#include <algorithm>

namespace armfit {

ScreenResult screen_step(const ScreeningProblem& problem, const ModelPoint& point, const DiagnosisOptions& options) {
  ScreenResult r;
  r.ranked = screen_candidates(problem, point);
  const auto excluded = [&](const CandidateScore& c) {
    const auto& names = options.excluded_terms;
    return std::find(names.begin(), names.end(), effect_catalogue()[c.effect].name) != names.end();
  };
  r.ranked.erase(std::remove_if(r.ranked.begin(), r.ranked.end(), excluded), r.ranked.end());
  // The best few by the screen; the screen's choice among all terms is guarded by the
  // cross-validation, and a false alarm on clean data is decided by the location, not here.
  while (r.n_refit < r.ranked.size() && static_cast<int>(r.n_refit) < options.refit_candidates &&
         r.ranked[r.n_refit].score > 1e-3 && r.ranked[r.n_refit].score >= options.refit_score_ratio * r.ranked[0].score)
    ++r.n_refit;
  return r;
}

ScreeningProblem screening_problem_of(const Subject& subject, const std::vector<FitTarget>& configurations,
                                      const std::vector<MomentDeviation>& moments, const ModelPoint& point,
                                      bool profile_shapes) {
  std::vector<ScreeningRows> rows;
  for (std::size_t i = 0; i < configurations.size(); ++i) rows.push_back({&configurations[i], &moments[i]});
  return build_screening_problem(subject, rows, point, 2, profile_shapes);
}

}  // namespace armfit
