#include "diagnose/step_accept.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "diagnose/parameter_layout.hpp"
#include "diagnose/shape_grid.hpp"

namespace armfit {

CandidateOutcome test_outcome(const NestedFTest& test, double alpha) {
  if (!test.testable()) return CandidateOutcome::too_few_samples;
  if (!(test.p < alpha)) return CandidateOutcome::not_significant;
  return CandidateOutcome::significant;
}

CandidateOutcome accept_decision(const CandidateResult& c) {
  if (c.cv_folds == 0) return CandidateOutcome::not_cross_validated;
  if (!(c.cv_mae < c.cv_mae_base)) return CandidateOutcome::cv_not_improved;
  return CandidateOutcome::accepted;
}

std::vector<std::size_t> significance_order(const std::vector<CandidateResult>& candidates) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (candidates[k].refitted && candidates[k].p_value < candidates[k].alpha) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return candidates[a].p_value < candidates[b].p_value; });
  return order;
}

bool keep_searching(std::size_t accepted, const DiagnosisOptions& options, const std::vector<Mismatch>& located,
                    const ConsistencyCheck& consistency, bool stopped) {
  return static_cast<int>(accepted) < options.max_effects && (!located.empty() || !consistency.consistent()) &&
         !stopped;
}

Verdict final_verdict(bool mismatch_remains, bool consistent, bool effects_accepted) {
  if (mismatch_remains || !consistent) return Verdict::unexplained;
  return effects_accepted ? Verdict::explained : Verdict::none;
}

namespace {

bool overlaps(const Mismatch& a, const Mismatch& b) {
  return a.experiment == b.experiment && std::abs(a.load_kg - b.load_kg) < 1e-9 && a.t_start <= b.t_end &&
         b.t_start <= a.t_end;
}

}  // namespace

void mark_explained(std::vector<Mismatch>& first, const std::vector<Mismatch>& now, const std::string& term) {
  for (Mismatch& m : first)
    if (m.explained_by.empty() &&
        std::none_of(now.begin(), now.end(), [&](const Mismatch& n) { return overlaps(m, n); }))
      m.explained_by = term;
}

EffectEvidence evidence_of(const CandidateResult& c, const ResidualTotals& base, std::size_t added_parameters,
                           double exp1_before, double exp1_after) {
  EffectEvidence ev;
  ev.screening_score = c.screening_score;
  ev.chi2_before = base.chi2;
  ev.chi2_after = c.chi2;
  ev.n_eff = base.n_eff;
  ev.added_parameters = static_cast<int>(added_parameters);
  ev.f_statistic = c.f_statistic;
  ev.p_value = c.p_value;
  ev.alpha = c.alpha;
  ev.exp1_mae_before = exp1_before;
  ev.exp1_mae_after = exp1_after;
  ev.cv_folds = c.cv_folds;
  ev.cv_folds_improved = c.cv_folds_improved;
  ev.cv_mae_before = c.cv_mae_base;
  ev.cv_mae_after = c.cv_mae;
  return ev;
}

std::vector<EffectParameterEstimate> term_estimates(const ConfigurationSet& set, const ModelPoint& point,
                                                    const std::vector<std::size_t>& free_effects,
                                                    const std::vector<std::size_t>& targets, std::size_t effect) {
  ParameterLayout layout = set.layout(free_effects, targets);
  layout.add_shapes(profiled_shapes(effect));
  const LinearisedFit lin = set.linearise(point, layout, targets);
  std::vector<std::size_t> every(targets.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  const std::vector<EffectParameterEstimate> all =
      layout.with_intervals(lin.x(), lin.subset_uncertainty(every, lin.x()).se);
  std::vector<EffectParameterEstimate> out;
  const EffectInfo& info = effect_catalogue()[effect];
  const auto values = point.effects.as_array();
  for (std::size_t q = 0; q < info.n_params; ++q) {
    for (const EffectParameterEstimate& e : all)
      if (e.name == info.params[q].name) out.push_back(e);
    if (std::find(layout.held.begin(), layout.held.end(), info.params[q].index) != layout.held.end()) {
      EffectParameterEstimate e;
      e.name = std::string(info.params[q].name);
      e.unit = std::string(info.params[q].unit);
      e.value = values[info.params[q].index];
      e.se = e.ci_low = e.ci_high = std::numeric_limits<double>::quiet_NaN();
      e.held = true;
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace armfit
