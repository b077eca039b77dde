// Step "screen": ranks the catalogue's candidate terms by how much of the moment deviation
// dM(t) their signatures explain (screening.hpp), drops the excluded ones, and picks the few
// worth refitting.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "records.hpp"
#include "screening.hpp"

namespace armfit {

struct ScreenResult {
  std::vector<CandidateScore> ranked;  ///< best first, excluded terms removed
  std::size_t n_refit = 0;             ///< the first n_refit of `ranked` are refitted
};

/// The candidates of `problem` not in `point` ranked (screen_candidates) without those named
/// in `excluded`, and how many to refit: at most `options.refit_candidates`, each scoring
/// above 1e-3 and at least `options.refit_score_ratio` times the best score.
ScreenResult screen_step(const ScreeningProblem& problem, const ModelPoint& point, const DiagnosisOptions& options);

/// The screening problem of every configuration at `point` from their moment deviations
/// (with the candidates' shape grids if `profile_shapes`).
ScreeningProblem screening_problem_of(const Subject& subject, const std::vector<FitTarget>& configurations,
                                      const std::vector<MomentDeviation>& moments, const ModelPoint& point,
                                      bool profile_shapes = false);

}  // namespace armfit
