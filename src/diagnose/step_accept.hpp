// Step "accept": the decision on the candidates of a round, combining the F-test
// (step_test.hpp) and the cross-validation (step_validate.hpp): the significant candidates
// are examined most significant first, and the first whose cross-validated prediction is
// better is accepted. A tiny p never overrides a worse prediction. The consistency check
// (step_consistency.hpp) enters through the search's condition and the final verdict: a
// round runs while a mismatch remains or the parameters disagree, and disagreeing parameters
// left at the end make the verdict "unexplained".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "configurations.hpp"
#include "records.hpp"
#include "step_test.hpp"

namespace armfit {

/// What the F-test alone says of a refitted candidate tested at `alpha`: too_few_samples,
/// not_significant, or significant (still to be cross-validated).
CandidateOutcome test_outcome(const NestedFTest& test, double alpha);

/// The decision on a significant candidate from its cross-validation (cv_folds, cv_mae_base,
/// cv_mae): not_cross_validated without folds, cv_not_improved unless the mean fold MAE with
/// the term is lower than without it, accepted otherwise.
CandidateOutcome accept_decision(const CandidateResult& c);

/// The candidates (positions in `candidates`) with p_value < their alpha, most significant
/// first (ties in their order).
std::vector<std::size_t> significance_order(const std::vector<CandidateResult>& candidates);

/// Whether another round runs: fewer than `options.max_effects` terms accepted, a mismatch
/// located or the parameters inconsistent, and not stopped.
bool keep_searching(std::size_t accepted, const DiagnosisOptions& options, const std::vector<Mismatch>& located,
                    const ConsistencyCheck& consistency, bool stopped);

/// The verdict at the end: unexplained while a mismatch remains or the parameters disagree,
/// explained if terms were accepted, none otherwise.
Verdict final_verdict(bool mismatch_remains, bool consistent, bool effects_accepted);

/// Marks the mismatches of `first` (not yet explained) that no window of `now` overlaps
/// (same configuration, overlapping times) as explained by `term`.
void mark_explained(std::vector<Mismatch>& first, const std::vector<Mismatch>& now, const std::string& term);

/// The evidence of an accepted candidate `c` (refitted, tested, cross-validated) against the
/// base model's residual totals on the fitted configurations; `exp1_before`, `exp1_after`
/// the mean MAE on the held-out configurations without and with the term (-1: none held out).
EffectEvidence evidence_of(const CandidateResult& c, const ResidualTotals& base, std::size_t added_parameters,
                           double exp1_before, double exp1_after);

/// The estimates of the parameters of the catalogue term `effect` at `point` (`free_effects`
/// free), with standard errors and 95 % intervals from the sensitivity of the configurations
/// `targets` (fit/uncertainty.hpp). The term's profiled shapes are free columns of that
/// linearisation: a grid chose them, so the intervals allow for their uncertainty (an
/// amplitude correlated with a shape the grid only brackets gets the wider interval).
/// A per-experiment value of an experiment not among `targets` is listed as held
/// (EffectParameterEstimate::held), not estimated.
std::vector<EffectParameterEstimate> term_estimates(const ConfigurationSet& set, const ModelPoint& point,
                                                    const std::vector<std::size_t>& free_effects,
                                                    const std::vector<std::size_t>& targets, std::size_t effect);

}  // namespace armfit
