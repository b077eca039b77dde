// The orchestrator: locate, check consistency, then rounds of screen, refit, test,
// validate, accept until nothing is left to explain, and describe what remains. Each step is
// a function of its own file (diagnose/step_*.hpp); this file only sequences them and
// reports progress.
#include "diagnose/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "diagnose/configurations.hpp"
#include "diagnose/parameter_layout.hpp"
#include "diagnose/residuals.hpp"
#include "diagnose/shape_grid.hpp"
#include "diagnose/step_accept.hpp"
#include "diagnose/step_consistency.hpp"
#include "diagnose/step_describe.hpp"
#include "diagnose/step_refit.hpp"
#include "diagnose/step_screen.hpp"
#include "diagnose/step_test.hpp"
#include "diagnose/step_validate.hpp"

namespace armfit {

namespace {

// Wall time per step, summed over the rounds (Diagnosis::step_seconds).
class StepClock {
 public:
  // Runs f() and adds its wall time to step `name`; returns what f returns.
  template <class F>
  decltype(auto) time(const char* name, F&& f) {
    struct Add {
      StepClock& c;
      const char* name;
      std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
      ~Add() { c.add(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()); }
    } add{*this, name};
    return f();
  }
  void add(const char* name, double seconds) {
    for (auto& [n, s] : steps_)
      if (n == name) {
        s += seconds;
        return;
      }
    steps_.emplace_back(name, seconds);
  }
  const std::vector<std::pair<std::string, double>>& steps() const { return steps_; }

 private:
  std::vector<std::pair<std::string, double>> steps_;
};

// The state the rounds carry: the model, its analysis, the mismatches it leaves, the
// consistency of its parameters, and which configurations are fitted.
struct Search {
  ModelPoint current;
  Analysis analysis;
  std::vector<Mismatch> located;
  ConsistencyCheck consistency;
  std::vector<std::size_t> fit_set, hold_set;
  std::vector<std::size_t> every;  // all configurations: the cross-validation's folds
  bool exp1_in_fit = false;
};

// A candidate refitted: its refit and the analysis of the refitted model.
struct Tried {
  CandidateScore score;
  RefitResult fit;
  Analysis analysis;
  double val = -1;  // mean MAE on the held-out configurations
  std::size_t added = 0;  // parameters the term adds to the base model's (as tested)
  std::vector<ModelPoint> variants;  // its refits at the shape-grid points tried (fit.point among them)
};

// Profiled shapes of the term `effect` counted as parameters with its shapes as in `at`: all
// of them when the data moved them from their fixed values, else none (shape_grid.hpp).
std::size_t moved_shapes(std::size_t effect, const EffectParams<double>& at, const DiagnosisOptions& opt) {
  return opt.profile_shapes ? counted_parameters(effect, at) - effect_catalogue()[effect].n_params : 0;
}

// The profiled shapes of term `effect` at `e`, with their grids.
std::vector<ShapeChoice> shape_choices(const EffectParams<double>& e, std::size_t effect) {
  std::vector<ShapeChoice> out;
  for (const EffectParameterInfo& p : profiled_shapes(effect))
    out.push_back({std::string(p.name), std::string(p.unit), e.v[p.index],
                   std::vector<double>(p.grid.begin(), p.grid.begin() + static_cast<long>(p.grid_size))});
  return out;
}

// One round of screen, refit, test, validate and accept on the base model `s.current`.
// Returns whether a term was accepted (then `s` holds the new model and its analysis).
bool run_round(ConfigurationSet& set, Search& s, DiagnosisRound& round, Diagnosis& d, const DiagnosisOptions& opt,
               const DiagnosisProgress& say, StepClock& clock) {
  const ResidualTotals base_tot = totals_on(s.analysis.residuals, s.fit_set);
  const double base_mae = mean_mae_on(s.analysis.residuals, s.fit_set);
  const double base_val = mean_mae_on(s.analysis.residuals, s.hold_set);
  const auto base_active = active_effects(s.current.effects);
  // Parameters counted as the fit sees them (a per-experiment one once per fitted experiment),
  // and the profiled shapes the data moved.
  std::size_t p_free = set.layout(base_active, s.fit_set).size();
  for (std::size_t e : base_active) p_free += moved_shapes(e, s.current.effects, opt);

  const ScreenResult screen = clock.time("screen", [&] {
    return screen_step(
        screening_problem_of(set.subject(), set.all(), s.analysis.moments, s.current, opt.profile_shapes), s.current,
        opt);
  });
  const double alpha_each = per_candidate_alpha(opt.alpha, screen.n_refit);
  // The base model's cross-validation once per round, each candidate's after its refit.
  // (Computed on first need in a second pass when the screen chose none.)
  std::vector<double> base_cv = screen.n_refit > 0 ? clock.time("cross_validation", [&] {
    return cross_validate(set, s.current, base_active, s.every);
  })
                                                    : std::vector<double>{};
  for (const CandidateScore& sc : screen.ranked) {
    CandidateResult c;
    c.name = std::string(effect_catalogue()[sc.effect].name);
    c.screening_score = sc.score;
    round.candidates.push_back(c);
  }

  std::vector<Tried> tried(screen.ranked.size());
  // The starts of candidate k: the profile of its shapes, the screen's best `shape_refits`
  // grid points and the fixed shapes (if the screen found them feasible); without profiled
  // shapes, the one start.
  const auto starts_of = [&](std::size_t k) {
    const CandidateScore& sc = screen.ranked[k];
    std::vector<EffectParams<double>> starts{sc.estimate};
    const auto add_start = [&](const EffectParams<double>& e) {
      for (const EffectParams<double>& x : starts)
        if (same_shapes(x, e, sc.effect)) return;
      starts.push_back(e);
    };
    for (const ShapeVariant& v : sc.variants)
      if (static_cast<int>(starts.size()) < std::max(opt.shape_refits, 1)) add_start(v.estimate);
    for (const ShapeVariant& v : sc.variants)
      if (fixed_shapes(v.estimate, sc.effect)) add_start(v.estimate);
    return starts;
  };
  // Judge candidate k from its refits `fits` (one per start): kept is the most significant,
  // each tested with its own parameter count (ties: the lower chi2, then the screen's order);
  // test it at `alpha`; cross-validate it always (the screen's choices) or only when
  // significant (the second pass: the folds cost a refit each).
  const auto judge = [&](std::size_t k, std::vector<RefitResult>& fits, double alpha, bool always_validate) {
    Tried& t = tried[k];
    t.score = screen.ranked[k];
    const auto free = with_effect(base_active, t.score.effect);
    // The term's fitted parameters as the fit sees them; net of a term it contains.
    const std::size_t layout_added = set.layout(free, s.fit_set).size() - set.layout(base_active, s.fit_set).size();
    ResidualTotals tot;
    NestedFTest test;
    for (std::size_t v = 0; v < fits.size() && (v == 0 || !set.stopped()); ++v) {
      RefitResult& fit = fits[v];
      Analysis analysis = clock.time("refit", [&] { return set.analyse(fit.point, false); });
      const ResidualTotals vt = totals_on(analysis.residuals, s.fit_set);
      const std::size_t vq = layout_added + moved_shapes(t.score.effect, fit.point.effects, opt);
      const NestedFTest vtest = nested_f_test(base_tot.chi2, vt.chi2, base_tot.n_eff, p_free, vq);
      t.variants.push_back(fit.point);
      if (v == 0 || vtest.p < test.p || (vtest.p == test.p && vt.chi2 < tot.chi2)) {
        tot = vt;
        test = vtest;
        t.added = vq;
        t.fit = std::move(fit);
        t.analysis = std::move(analysis);
      }
    }
    t.val = mean_mae_on(t.analysis.residuals, s.hold_set);
    CandidateResult& c = round.candidates[k];
    c.shapes = shape_choices(t.fit.point.effects, t.score.effect);
    c.shape_variants_screened = static_cast<int>(t.score.variants.size());
    c.shape_variants_refitted = static_cast<int>(t.variants.size());
    c.refitted = true;
    c.mae = mean_mae_on(t.analysis.residuals, s.fit_set);
    c.chi2 = tot.chi2;
    c.validation_mae = t.val;
    c.f_statistic = test.F;
    c.p_value = test.p;
    c.alpha = alpha;
    c.outcome = test_outcome(test, alpha);
    if (always_validate || c.outcome == CandidateOutcome::significant) {
      std::vector<std::size_t> chosen;
      const CrossValidation cv = clock.time("cross_validation", [&] {
        if (base_cv.empty()) base_cv = cross_validate(set, s.current, base_active, s.every);
        // Each fold chooses the shape variant on its own training configurations.
        return compare_folds(base_cv, cross_validate_choosing(set, t.variants, free, s.every, &chosen));
      });
      for (std::size_t f : chosen)
        if (!same_shapes(t.variants[f].effects, t.fit.point.effects, t.score.effect)) ++c.cv_folds_other_shape;
      c.cv_folds = cv.folds;
      c.cv_folds_improved = cv.folds_improved;
      c.cv_mae_base = cv.mae_base;
      c.cv_mae = cv.mae_term;
    }
  };
  // Candidate k's refit jobs: one per start.
  const auto jobs_of = [&](std::size_t k) {
    const auto free = with_effect(base_active, screen.ranked[k].effect);
    std::vector<RefitJob> jobs;
    for (const EffectParams<double>& e : starts_of(k)) {
      ModelPoint start = s.current;
      start.effects = e;
      jobs.push_back({start, free});
    }
    return jobs;
  };
  const auto refit = [&](const std::vector<std::vector<RefitJob>>& groups, const LocalRunOptions& local, int restarts) {
    return clock.time("refit", [&] { return refit_groups(set, groups, s.fit_set, local, restarts); });
  };
  const auto say_refitting = [&](std::size_t k) {
    say(fmt::format("diagnosis: refitting with {}", effect_catalogue()[screen.ranked[k].effect].name));
  };
  // Candidates [first, last) refitted to convergence, all side by side (refit_steps: the same
  // results as one after the other), then each judged in the screen's order.
  const auto try_candidates = [&](std::size_t first, std::size_t last, double alpha, bool always_validate) {
    std::vector<std::vector<RefitJob>> groups;
    for (std::size_t k = first; k < last; ++k) {
      say_refitting(k);
      groups.push_back(jobs_of(k));
    }
    std::vector<std::vector<RefitResult>> fits = refit(groups, opt.local, opt.refit_restarts);
    for (std::size_t k = first; k < last; ++k) {
      if (k > first && set.stopped()) break;  // interrupted: what was reached
      judge(k, fits[k - first], alpha, always_validate);
    }
  };
  // The same by successive halving: one short run each, the quick_kept of lowest MAE
  // continued to convergence from where their short runs ended, the others judged from
  // their short runs.
  const auto try_candidates_halving = [&](std::size_t first, std::size_t last, double alpha, bool always_validate) {
    say(fmt::format("diagnosis: short refits of {} candidates", last - first));
    std::vector<std::vector<RefitJob>> groups;
    for (std::size_t k = first; k < last; ++k) groups.push_back(jobs_of(k));
    LocalRunOptions quick = opt.local;
    quick.max_evaluations = opt.quick_evaluations;
    std::vector<std::vector<RefitResult>> fits = refit(groups, quick, 0);
    if (set.stopped()) return;
    const std::vector<std::size_t> kept =
        lowest_mae_groups(fits, static_cast<std::size_t>(std::max(opt.quick_kept, 1)));
    std::vector<std::vector<RefitJob>> continued;
    for (std::size_t i : kept) {
      say_refitting(first + i);
      continued.emplace_back();
      for (std::size_t v = 0; v < fits[i].size(); ++v) continued.back().push_back({fits[i][v].point, groups[i][v].free_effects});
    }
    std::vector<std::vector<RefitResult>> full = refit(continued, opt.local, opt.refit_restarts);
    for (std::size_t i = 0; i < kept.size(); ++i) fits[kept[i]] = std::move(full[i]);
    for (std::size_t i = 0; i < fits.size(); ++i) {
      if (i > 0 && set.stopped()) break;  // interrupted: what was reached
      round.candidates[first + i].quick_refit = std::find(kept.begin(), kept.end(), i) == kept.end();
      judge(first + i, fits[i], alpha, always_validate);
    }
  };
  if (!set.stopped()) try_candidates(0, screen.n_refit, alpha_each, true);
  // The accept step over the candidates refitted so far from position `first` on; true when one was accepted.
  const auto accept_from = [&](std::size_t first) {
    for (std::size_t k : significance_order(round.candidates)) {
      if (k < first) continue;
      if (set.stopped()) break;
      CandidateResult& c = round.candidates[k];
      c.outcome = accept_decision(c);
      if (c.outcome != CandidateOutcome::accepted) continue;
      c.accepted = true;
      Tried& t = tried[k];
      const EffectInfo& info = effect_catalogue()[t.score.effect];
      const auto free = with_effect(base_active, t.score.effect);
      AcceptedEffect a;
      a.name = std::string(info.name);
      a.physics = std::string(info.physics);
      a.params = clock.time("uncertainty", [&] { return term_estimates(set, t.fit.point, free, s.fit_set, t.score.effect); });
      a.shapes = c.shapes;
      a.mae_before = base_mae;
      a.mae_after = c.mae;
      a.validation_mae_before = c.cv_mae_base;
      a.validation_mae_after = c.cv_mae;
      a.evidence = evidence_of(c, base_tot, t.added, base_val, t.val);
      a.passive_after = t.fit.point.passive;
      a.fitted_with_exp1 = s.exp1_in_fit;
      d.effects.push_back(a);
      say(fmt::format("diagnosis: accepted {}", a.name));
      s.current = t.fit.point;
      s.analysis = std::move(t.analysis);  // the accepted refit's simulations: not run again
      set.add_moments(s.analysis, s.current);
      if (opt.refit_base) set.set_spread_correction(s.analysis);
      return true;
    }
    return false;
  };
  if (accept_from(0)) return true;
  if (!opt.refit_beyond_screen || screen.n_refit >= screen.ranked.size() || set.stopped()) return false;
  // Second pass: none of the screen's choices was accepted; refit the rest of the
  // catalogue, each at alpha over every candidate of the round.
  const double alpha_all = per_candidate_alpha(opt.alpha, screen.ranked.size());
  say("diagnosis: none of the screened terms accepted; refitting the other candidates");
  const std::size_t rest = screen.ranked.size() - screen.n_refit;
  if (opt.quick_evaluations > 0 && rest > static_cast<std::size_t>(std::max(opt.quick_kept, 1)))
    try_candidates_halving(screen.n_refit, screen.ranked.size(), alpha_all, false);
  else
    try_candidates(screen.n_refit, screen.ranked.size(), alpha_all, false);
  for (std::size_t k = screen.n_refit; k < screen.ranked.size(); ++k)
    if (round.candidates[k].refitted) round.candidates[k].beyond_screen = true;
  return accept_from(screen.n_refit);
}

// A mismatch in what the fit did not see: bring the held-out configurations into the fit
// (with the base model first, so the comparison stays nested) and judge the terms on all of
// them. Returns false when, refitted with them, the base model leaves nothing to explain.
bool include_held_out(ConfigurationSet& set, Search& s, const DiagnosisOptions& opt, const DiagnosisProgress& say) {
  s.exp1_in_fit = true;
  s.fit_set.insert(s.fit_set.end(), s.hold_set.begin(), s.hold_set.end());
  std::sort(s.fit_set.begin(), s.fit_set.end());
  s.hold_set.clear();
  say("diagnosis: refitting with the held-out configurations included");
  const RefitResult base =
      refit_step(set, s.current, active_effects(s.current.effects), s.fit_set, opt.local, opt.refit_restarts);
  s.current = base.point;
  s.analysis = set.analyse(s.current);
  s.located = locate_mismatches(s.analysis.residuals, opt.alpha);
  return !(s.located.empty() && s.consistency.consistent());
}

}  // namespace

Diagnosis diagnose(const DiagnosisInput& input, ThreadPool& pool, const DiagnosisOptions& opt,
                   SolverOptions solver, const std::atomic<bool>* stop, const DiagnosisProgress& progress) {
  const auto clock_start = std::chrono::steady_clock::now();
  const DiagnosisProgress say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  };
  Diagnosis d;
  std::vector<FitTarget> all = input.fitted;
  std::vector<bool> held(input.fitted.size(), false);
  for (const FitTarget& t : input.held_out) {
    all.push_back(t);
    held.push_back(true);
  }
  ConfigurationSet set(*input.subject, all, held, pool, solver, stop);
  StepClock clock;
  Search s;
  for (std::size_t i = 0; i < all.size(); ++i) {
    (held[i] ? s.hold_set : s.fit_set).push_back(i);
    s.every.push_back(i);
  }

  // Locate.
  s.current = ModelPoint{input.params, {}};
  s.analysis = clock.time("locate", [&] { return set.analyse(s.current); });
  // Whether any configuration has a noise estimate (its trial count, not the parameters).
  const bool judgeable = std::any_of(s.analysis.residuals.begin(), s.analysis.residuals.end(), has_noise_estimate);
  // The fitted model refitted to what the residuals test: each trial from its own rest angle
  // (ConfigurationSet::set_spread_correction).
  if (opt.refit_base && judgeable && !set.stopped()) {
    set.set_spread_correction(s.analysis);
    say("diagnosis: refitting the model to the trials' own rest angles");
    const RefitResult base = clock.time("base_refit", [&] {
      return refit_step(set, s.current, active_effects(s.current.effects), s.fit_set, opt.local, opt.refit_restarts);
    });
    if (!base.interrupted) {
      d.base_refitted = true;
      d.passive_base = base.point.passive;
      s.current = base.point;
      s.analysis = clock.time("locate", [&] { return set.analyse(s.current); });
      set.set_spread_correction(s.analysis);
    }
  }
  d.residuals_before = s.analysis.residuals;
  d.moment_before = s.analysis.moments;
  for (const auto& sim : s.analysis.sims) d.simulated_before.push_back(sim.mean.theta);
  if (!judgeable) {
    d.verdict = Verdict::cannot_judge;
    d.passive_after = s.current.passive;
    d.residuals_after = d.residuals_before;
    d.moment_after = d.moment_before;
    d.simulated_after = d.simulated_before;
    d.interrupted = set.stopped();
    d.seconds = elapsed();
    d.step_seconds = clock.steps();
    return d;
  }
  d.mismatches = locate_mismatches(s.analysis.residuals, opt.alpha);
  s.located = d.mismatches;
  say(fmt::format("diagnosis: {} mismatch(es) located", s.located.size()));

  // Consistency of the fitted model's parameters.
  if (opt.check_consistency && !set.stopped()) {
    say("diagnosis: fitting each load and each experiment alone");
    d.consistency_before = clock.time("consistency", [&] {
      return consistency_step(set, s.current, active_effects(s.current.effects), s.fit_set, opt.alpha, opt.local,
                              opt.refit_restarts);
    });
    if (!d.consistency_before.consistent())
      say(fmt::format("diagnosis: parameters inconsistent ({} disagreement(s), {} implausible)",
                      d.consistency_before.disagreements.size(), d.consistency_before.implausible.size()));
  }
  s.consistency = d.consistency_before;

  // Rounds: screen, refit, test, validate, accept.
  while (keep_searching(d.effects.size(), opt, s.located, s.consistency, set.stopped())) {
    DiagnosisRound round;
    round.mismatches = s.located;
    const bool held_mismatch =
        std::any_of(s.located.begin(), s.located.end(), [](const Mismatch& m) { return m.held_out; });
    if (held_mismatch && !s.exp1_in_fit && !s.hold_set.empty() &&
        !clock.time("held_out", [&] { return include_held_out(set, s, opt, say); })) {
      d.held_out_absorbed = true;
      d.rounds.push_back(round);
      break;
    }
    const bool accepted = run_round(set, s, round, d, opt, say, clock);
    d.rounds.push_back(round);
    if (!accepted) break;
    s.located = locate_mismatches(s.analysis.residuals, opt.alpha);
    if (opt.check_consistency && !set.stopped())
      s.consistency = clock.time("consistency", [&] {
        return consistency_step(set, s.current, active_effects(s.current.effects), s.fit_set, opt.alpha, opt.local,
                                opt.refit_restarts);
      });
    mark_explained(d.mismatches, s.located, d.effects.back().name);
  }
  d.interrupted = set.stopped();
  d.consistency_after = s.consistency;
  d.passive_after = s.current.passive;
  d.effects_after = s.current.effects;
  d.residuals_after = s.analysis.residuals;
  d.moment_after = s.analysis.moments.empty() ? set.analyse(s.current).moments : s.analysis.moments;
  for (const auto& sim : s.analysis.sims) d.simulated_after.push_back(sim.mean.theta);

  // Describe what remains.
  if (!s.located.empty() || !s.consistency.consistent()) {
    const Description description =
        clock.time("describe", [&] { return describe_step(set, d.moment_after, s.analysis.residuals, s.current); });
    for (const Mismatch& m : s.located) d.unexplained.push_back({m, description.terms, description.explained_fraction});
    d.description = description.terms;
    d.description_explained_fraction = description.explained_fraction;
  }
  d.verdict = final_verdict(!d.unexplained.empty(), s.consistency.consistent(), !d.effects.empty());
  d.seconds = elapsed();
  d.step_seconds = clock.steps();
  return d;
}

}  // namespace armfit
