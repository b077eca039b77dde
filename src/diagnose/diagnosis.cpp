#include "diagnose/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "diagnose/inverse_dynamics.hpp"
#include "diagnose/residuals.hpp"
#include "diagnose/screening.hpp"
#include "diagnose/sparse.hpp"
#include "diagnose/statistics.hpp"
#include "fit/uncertainty.hpp"

namespace armfit {

namespace {

// The free parameters of a refit: the seven passive ones and those of the listed terms.
struct Layout {
  std::vector<std::size_t> effect_params;  // indices into EffectParams::as_array()
  std::vector<double> lo, hi, scale;
  std::vector<std::string> names, units;

  explicit Layout(const std::vector<std::size_t>& effects) {
    const auto l = lower_bounds(), h = upper_bounds(), s = typical_scale();
    lo.assign(l.begin(), l.end());
    hi.assign(h.begin(), h.end());
    scale.assign(s.begin(), s.end());
    for (auto n : PassiveParams<>::names) {
      names.emplace_back(n);
      units.emplace_back("");
    }
    for (std::size_t e : effects) {
      const EffectInfo& info = effect_catalogue()[e];
      for (std::size_t q = 0; q < info.n_params; ++q) {
        const EffectParameterInfo& p = info.params[q];
        effect_params.push_back(p.index);
        lo.push_back(p.lower);
        hi.push_back(p.upper);
        scale.push_back(p.scale);
        names.emplace_back(p.name);
        units.emplace_back(p.unit);
      }
    }
  }
  std::vector<double> pack(const ModelPoint& m) const {
    const auto a = m.passive.as_array();
    std::vector<double> x(a.begin(), a.end());
    const auto e = m.effects.as_array();
    for (std::size_t i : effect_params) x.push_back(e[i]);
    return x;
  }
  ModelPoint unpack(const std::vector<double>& x, const ModelPoint& base) const {
    ModelPoint m = base;
    std::array<double, PassiveParams<>::size> a{};
    std::copy(x.begin(), x.begin() + PassiveParams<>::size, a.begin());
    m.passive = PassiveParams<double>::from_array(a);
    auto e = m.effects.as_array();
    for (std::size_t k = 0; k < effect_params.size(); ++k) e[effect_params[k]] = x[PassiveParams<>::size + k];
    m.effects = EffectParams<double>::from_array(e);
    return m;
  }
};

std::vector<std::size_t> active_effects(const EffectParams<double>& e) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < effect_count; ++i)
    if (effect_active(e, i)) out.push_back(i);
  return out;
}

struct Analysis {
  std::vector<TargetSimulations> sims;
  std::vector<ConfigurationResidual> residuals;
  std::vector<MomentDeviation> moments;
};

struct RefitResult {
  ModelPoint point;
  double mae = 0;
  std::size_t evaluations = 0;
  bool interrupted = false;
};

class Engine {
 public:
  Engine(const Subject& subject, std::vector<FitTarget> all, std::vector<bool> held_out, ThreadPool& pool,
         const DiagnosisOptions& opt, SolverOptions solver, const std::atomic<bool>* stop)
      : subject_(subject), all_(std::move(all)), held_out_(std::move(held_out)), pool_(pool), opt_(opt),
        solver_(solver), stop_(stop), trials_(subject, pool, solver) {}

  const std::vector<FitTarget>& all() const { return all_; }
  bool held_out(std::size_t i) const { return held_out_[i]; }
  bool stopped() const { return stop_ && stop_->load(); }

  Analysis analyse(const ModelPoint& point, bool moments = true) {
    Analysis a;
    a.sims = trials_.run(all_, point);
    for (std::size_t i = 0; i < all_.size(); ++i) {
      a.residuals.push_back(configuration_residual(subject_, all_[i], a.sims[i], point, held_out_[i]));
      if (moments) a.moments.push_back(moment_deviation(subject_, all_[i], a.sims[i], point, held_out_[i]));
    }
    moderate_noise(a.residuals);
    return a;
  }

  /// The moment deviations of an analysis made without them (from its simulations).
  void add_moments(Analysis& a, const ModelPoint& point) {
    a.moments.clear();
    for (std::size_t i = 0; i < all_.size(); ++i)
      a.moments.push_back(moment_deviation(subject_, all_[i], a.sims[i], point, held_out_[i]));
  }

  std::vector<FitTarget> subset(const std::vector<std::size_t>& idx) const {
    std::vector<FitTarget> out;
    for (std::size_t i : idx) out.push_back(all_[i]);
    return out;
  }

  RefitResult refit(const ModelPoint& start, const std::vector<std::size_t>& free_effects,
                    const std::vector<std::size_t>& targets, int restarts) {
    Objective objective(subject_, subset(targets), pool_, solver_);
    const Layout layout(free_effects);
    const VectorObjective f = [&](const std::vector<double>& x) {
      const ModelPoint m = layout.unpack(x, start);
      return objective(m.passive, m.effects);
    };
    LocalRunOptions local = opt_.local;
    local.algorithm = FitAlgorithm::subplex;
    VectorRunResult best = minimise_vector(f, layout.pack(start), layout.lo, layout.hi, layout.scale, local, stop_);
    RefitResult r;
    r.evaluations = best.evaluations;
    for (int k = 0; k < restarts && !best.interrupted; ++k) {
      local.algorithm = k % 2 == 0 ? FitAlgorithm::nelder_mead : FitAlgorithm::subplex;
      VectorRunResult next = minimise_vector(f, best.x, layout.lo, layout.hi, layout.scale, local, stop_);
      r.evaluations += next.evaluations;
      const bool stalled = next.value > best.value * (1 - 1e-5);
      if (next.value < best.value) best = std::move(next);
      if (stalled) break;
    }
    r.point = layout.unpack(best.x, start);
    r.mae = best.value;
    r.interrupted = best.interrupted;
    return r;
  }

  /// Mean configuration MAE of a point on some targets (averaged trajectories).
  double mae_on(const ModelPoint& point, const std::vector<std::size_t>& targets) {
    if (targets.empty()) return -1;
    Objective objective(subject_, subset(targets), pool_, solver_);
    return objective(point.passive, point.effects);
  }

  std::vector<EffectParameterEstimate> confidence(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                                                  const std::vector<std::size_t>& targets, std::size_t effect) {
    Objective objective(subject_, subset(targets), pool_, solver_);
    const Layout layout(free_effects);
    std::vector<ConfigurationFit> scratch;
    const SampleFunction simulate = [&](const std::vector<double>& x, std::vector<double>& out) {
      const ModelPoint m = layout.unpack(x, point);
      return simulated_samples(objective, m.passive, m.effects, out, scratch);
    };
    const std::vector<double> x = layout.pack(point);
    const VectorUncertainty u =
        estimate_uncertainty_vector(objective.targets(), simulate, x, layout.lo, layout.hi, layout.scale);
    std::vector<EffectParameterEstimate> out;
    const EffectInfo& info = effect_catalogue()[effect];
    for (std::size_t q = 0; q < info.n_params; ++q) {
      const auto it = std::find(layout.effect_params.begin(), layout.effect_params.end(), info.params[q].index);
      const std::size_t k = PassiveParams<>::size + static_cast<std::size_t>(it - layout.effect_params.begin());
      EffectParameterEstimate e;
      e.name = std::string(info.params[q].name);
      e.unit = std::string(info.params[q].unit);
      e.value = x[k];
      e.se = u.se[k];
      // 95 % interval, within the parameter's bounds.
      e.ci_low = std::max(e.value - 1.96 * e.se, layout.lo[k]);
      e.ci_high = std::min(e.value + 1.96 * e.se, layout.hi[k]);
      out.push_back(e);
    }
    return out;
  }

 private:
  const Subject& subject_;
  std::vector<FitTarget> all_;
  std::vector<bool> held_out_;
  ThreadPool& pool_;
  DiagnosisOptions opt_;
  SolverOptions solver_;
  const std::atomic<bool>* stop_;
  TrialSimulator trials_;
};

ResidualTotals totals_on(const std::vector<ConfigurationResidual>& r, const std::vector<std::size_t>& idx) {
  std::vector<ConfigurationResidual> sub;
  for (std::size_t i : idx) sub.push_back(r[i]);
  return residual_totals(sub);
}

double mean_mae_on(const std::vector<ConfigurationResidual>& r, const std::vector<std::size_t>& idx) {
  if (idx.empty()) return -1;
  double s = 0;
  for (std::size_t i : idx) s += r[i].mae;
  return s / static_cast<double>(idx.size());
}

std::string config_name(Experiment e, double load) {
  return fmt::format("experiment {} at {:g} kg", number(e), load);
}

double deg(double rad) { return rad * 180 / M_PI; }

std::string describe_mismatch(const Mismatch& m) {
  return fmt::format(
      "{}{} disagrees from {:.2f} to {:.2f} s after release ({:.0f}-{:.0f} deg, {}, {}, {} taut): "
      "{:.1f} mrad on average, {:.1f} times the noise (p = {:.1e})",
      config_name(m.experiment, m.load_kg), m.held_out ? " (held out)" : "", m.t_start, m.t_end,
      deg(m.theta_min), deg(m.theta_max), m.direction, m.zone, m.taut, 1e3 * m.size_rad, m.size_noise,
      m.p_value);
}

bool overlaps(const Mismatch& a, const Mismatch& b) {
  return a.experiment == b.experiment && std::abs(a.load_kg - b.load_kg) < 1e-9 && a.t_start <= b.t_end &&
         b.t_start <= a.t_end;
}

}  // namespace

Diagnosis diagnose(const DiagnosisInput& input, ThreadPool& pool, const DiagnosisOptions& opt,
                   SolverOptions solver, const std::atomic<bool>* stop, const DiagnosisProgress& progress) {
  const auto clock_start = std::chrono::steady_clock::now();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  Diagnosis d;
  std::vector<FitTarget> all = input.fitted;
  std::vector<bool> held(input.fitted.size(), false);
  for (const FitTarget& t : input.held_out) {
    all.push_back(t);
    held.push_back(true);
  }
  Engine engine(*input.subject, all, held, pool, opt, solver, stop);
  std::vector<std::size_t> fit_set, hold_set;
  for (std::size_t i = 0; i < all.size(); ++i) (held[i] ? hold_set : fit_set).push_back(i);

  ModelPoint current{input.params, {}};
  Analysis analysis = engine.analyse(current);
  d.residuals_before = analysis.residuals;
  d.moment_before = analysis.moments;
  for (const auto& s : analysis.sims) d.simulated_before.push_back(s.mean.theta);
  // Only a configuration with two or more trials has a noise estimate to test its residual
  // against; one with a single trial is reported, never judged.
  std::vector<std::string> unjudged;
  for (const ConfigurationResidual& r : d.residuals_before)
    if (!(r.n_trials >= 2 && r.n_eff > 0 && r.noise_dof > 0))
      unjudged.push_back(config_name(r.experiment, r.load_kg) + (r.held_out ? " (held out)" : ""));
  const auto unjudged_list = [&] {
    std::string s;
    for (std::size_t i = 0; i < unjudged.size(); ++i) s += (i ? ", " : "") + unjudged[i];
    return s;
  };
  if (unjudged.size() == d.residuals_before.size()) {
    d.verdict = Verdict::cannot_judge;
    d.summary.push_back(fmt::format(
        "Cannot judge: no configuration has two or more usable trials ({}), so there is no trial-to-trial "
        "noise to test the residuals against; record at least two trials per configuration.",
        unjudged_list()));
    d.passive_after = current.passive;
    d.residuals_after = d.residuals_before;
    d.moment_after = d.moment_before;
    d.simulated_after = d.simulated_before;
    d.interrupted = engine.stopped();
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    return d;
  }
  d.mismatches = locate_mismatches(analysis.residuals, opt.alpha);
  std::vector<Mismatch> located = d.mismatches;
  say(fmt::format("diagnosis: {} mismatch(es) located", located.size()));
  bool exp1_in_fit = false;

  while (static_cast<int>(d.effects.size()) < opt.max_effects && !located.empty() && !engine.stopped()) {
    DiagnosisRound round;
    round.mismatches = located;
    const bool held_mismatch =
        std::any_of(located.begin(), located.end(), [](const Mismatch& m) { return m.held_out; });
    if (held_mismatch && !exp1_in_fit && !hold_set.empty()) {
      // A mismatch in what the fit did not see: bring it into the fit (with the base model
      // first, so the comparison stays nested) and judge the terms on all configurations.
      exp1_in_fit = true;
      fit_set.insert(fit_set.end(), hold_set.begin(), hold_set.end());
      std::sort(fit_set.begin(), fit_set.end());
      hold_set.clear();
      say("diagnosis: refitting with the held-out configurations included");
      const RefitResult base = engine.refit(current, active_effects(current.effects), fit_set, opt.refit_restarts);
      current = base.point;
      analysis = engine.analyse(current);
      located = locate_mismatches(analysis.residuals, opt.alpha);
      if (located.empty()) {
        d.summary.push_back(
            "Fitted together with the held-out configurations, the journal's model follows all of them: "
            "the held-out mismatch came from poorly determined parameters, not from missing physics.");
        d.rounds.push_back(round);
        break;
      }
    }
    const ResidualTotals base_tot = totals_on(analysis.residuals, fit_set);
    const double base_mae = mean_mae_on(analysis.residuals, fit_set);
    const double base_val = mean_mae_on(analysis.residuals, hold_set);
    const auto base_active = active_effects(current.effects);
    std::size_t p_free = PassiveParams<>::size;
    for (std::size_t e : base_active) p_free += effect_catalogue()[e].n_params;

    // Screen.
    std::vector<ScreeningRows> rows;
    for (std::size_t i = 0; i < all.size(); ++i) rows.push_back({&engine.all()[i], &analysis.moments[i]});
    const ScreeningProblem problem = build_screening_problem(*input.subject, rows, current);
    std::vector<CandidateScore> scores = screen_candidates(problem, current);
    scores.erase(std::remove_if(scores.begin(), scores.end(),
                                [&](const CandidateScore& c) {
                                  return std::find(opt.excluded_terms.begin(), opt.excluded_terms.end(),
                                                   effect_catalogue()[c.effect].name) != opt.excluded_terms.end();
                                }),
                 scores.end());
    // The candidates refitted: the best few by the screen. Each is tested at alpha over their
    // number (Bonferroni); the screen's choice among all terms is guarded by the prediction
    // check, and a false alarm on clean data is decided by the location, not here.
    std::size_t n_refit = 0;
    while (n_refit < scores.size() && static_cast<int>(n_refit) < opt.refit_candidates &&
           scores[n_refit].score > 1e-3 && scores[n_refit].score >= opt.refit_score_ratio * scores[0].score)
      ++n_refit;
    const double alpha_each = opt.alpha / static_cast<double>(std::max<std::size_t>(n_refit, 1));

    struct Tried {
      CandidateScore score;
      RefitResult fit;
      Analysis analysis;
      ResidualTotals tot;
      double val = -1;
      double F = 0, p = 1;
      std::size_t q = 0;
    };
    std::vector<Tried> tried;
    for (const CandidateScore& s : scores) {
      CandidateResult c;
      c.name = std::string(effect_catalogue()[s.effect].name);
      c.screening_score = s.score;
      round.candidates.push_back(c);
    }
    for (std::size_t k = 0; k < n_refit && !engine.stopped(); ++k) {
      Tried t;
      t.score = scores[k];
      const EffectInfo& info = effect_catalogue()[scores[k].effect];
      t.q = info.n_params;
      say(fmt::format("diagnosis: refitting with {}", info.name));
      auto free = base_active;
      free.push_back(scores[k].effect);
      std::sort(free.begin(), free.end());
      ModelPoint start = current;
      start.effects = scores[k].estimate;
      t.fit = engine.refit(start, free, fit_set, opt.refit_restarts);
      t.analysis = engine.analyse(t.fit.point, false);
      t.tot = totals_on(t.analysis.residuals, fit_set);
      t.val = mean_mae_on(t.analysis.residuals, hold_set);
      const double nu = base_tot.n_eff - static_cast<double>(p_free + t.q);
      CandidateResult& c = round.candidates[k];
      c.refitted = true;
      c.mae = mean_mae_on(t.analysis.residuals, fit_set);
      c.chi2 = t.tot.chi2;
      c.validation_mae = t.val;
      if (nu >= 1 && t.tot.chi2 > 0) {
        t.F = ((base_tot.chi2 - t.tot.chi2) / static_cast<double>(t.q)) / (t.tot.chi2 / nu);
        t.p = f_sf(t.F, static_cast<double>(t.q), nu);
      }
      c.f_statistic = t.F;
      c.p_value = t.p;
      if (nu < 1) c.reason = "too few effective samples to test";
      else if (!(t.p < alpha_each))
        c.reason = fmt::format("improvement not significant (F = {:.2f}, p = {:.2g} >= {:.2g})", t.F, t.p, alpha_each);
      tried.push_back(std::move(t));
    }
    // Significant candidates, most significant first.
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < tried.size(); ++k)
      if (tried[k].p < alpha_each) order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tried[a].p < tried[b].p; });

    bool accepted = false;
    for (std::size_t k : order) {
      if (engine.stopped()) break;
      Tried& t = tried[k];
      CandidateResult& c = round.candidates[k];
      EffectEvidence ev;
      ev.screening_score = t.score.score;
      ev.chi2_before = base_tot.chi2;
      ev.chi2_after = t.tot.chi2;
      ev.n_eff = base_tot.n_eff;
      ev.added_parameters = static_cast<int>(t.q);
      ev.f_statistic = t.F;
      ev.p_value = t.p;
      ev.alpha = alpha_each;
      if (!hold_set.empty()) {
        ev.exp1_mae_before = base_val;
        ev.exp1_mae_after = t.val;
      }
      // Prediction of a load the fit does not see.
      std::vector<std::size_t> minus, left;
      for (std::size_t i : fit_set)
        (std::abs(all[i].load_kg - opt.left_out_load_kg) < 1e-9 ? left : minus).push_back(i);
      if (!left.empty() && !minus.empty()) {
        say(fmt::format("diagnosis: checking {} on a left-out load of {:g} kg", c.name, opt.left_out_load_kg));
        auto free = base_active;
        free.push_back(t.score.effect);
        std::sort(free.begin(), free.end());
        const RefitResult b = engine.refit(current, base_active, minus, 0);
        const RefitResult a = engine.refit(t.fit.point, free, minus, 0);
        ev.left_out_load_kg = opt.left_out_load_kg;
        ev.left_out_mae_before = engine.mae_on(b.point, left);
        ev.left_out_mae_after = engine.mae_on(a.point, left);
      }
      double before = 0, after = 0;
      int parts = 0;
      if (ev.exp1_mae_before >= 0) {
        before += ev.exp1_mae_before;
        after += ev.exp1_mae_after;
        ++parts;
      }
      if (ev.left_out_mae_before >= 0) {
        before += ev.left_out_mae_before;
        after += ev.left_out_mae_after;
        ++parts;
      }
      if (parts > 0 && !(after < before)) {
        c.reason = fmt::format("significant (p = {:.2g}) but does not improve the prediction of unseen data "
                               "({:.4f} -> {:.4f} rad)", t.p, before / parts, after / parts);
        continue;
      }
      c.accepted = true;
      c.reason = fmt::format("significant (F = {:.1f}, p = {:.2g} < {:.2g}) and improves the prediction of unseen data",
                             t.F, t.p, alpha_each);
      AcceptedEffect a;
      const EffectInfo& info = effect_catalogue()[t.score.effect];
      a.name = std::string(info.name);
      a.physics = std::string(info.physics);
      auto free = base_active;
      free.push_back(t.score.effect);
      std::sort(free.begin(), free.end());
      a.params = engine.confidence(t.fit.point, free, fit_set, t.score.effect);
      a.mae_before = base_mae;
      a.mae_after = mean_mae_on(t.analysis.residuals, fit_set);
      a.validation_mae_before = parts > 0 ? before / parts : -1;
      a.validation_mae_after = parts > 0 ? after / parts : -1;
      a.evidence = ev;
      a.passive_after = t.fit.point.passive;
      a.fitted_with_exp1 = exp1_in_fit;
      d.effects.push_back(a);
      say(fmt::format("diagnosis: accepted {}", a.name));
      current = t.fit.point;
      analysis = std::move(t.analysis);  // the accepted refit's simulations: not run again
      engine.add_moments(analysis, current);
      accepted = true;
      break;
    }
    d.rounds.push_back(round);
    if (!accepted) break;
    located = locate_mismatches(analysis.residuals, opt.alpha);
    for (Mismatch& m : d.mismatches)
      if (m.explained_by.empty() &&
          std::none_of(located.begin(), located.end(), [&](const Mismatch& n) { return overlaps(m, n); }))
        m.explained_by = d.effects.back().name;
  }
  d.interrupted = engine.stopped();
  d.passive_after = current.passive;
  d.effects_after = current.effects;
  d.residuals_after = analysis.residuals;
  d.moment_after = analysis.moments.empty() ? engine.analyse(current).moments : analysis.moments;
  for (const auto& s : analysis.sims) d.simulated_after.push_back(s.mean.theta);

  // What remains: described, never named.
  if (!located.empty()) {
    std::vector<ScreeningRows> rows;
    for (std::size_t i = 0; i < all.size(); ++i) rows.push_back({&engine.all()[i], &d.moment_after[i]});
    const ScreeningProblem problem = build_screening_problem(*input.subject, rows, current);
    // The shape of dM over all configurations: missing physics acts everywhere, and one
    // configuration alone has too few effective samples to describe it.
    std::vector<std::size_t> configs;
    double n_eff = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      configs.push_back(i);
      n_eff += analysis.residuals[i].n_eff;
    }
    double explained = 0;
    const std::vector<SparseTerm> description =
        sparse_description(problem, rows, configs, input.subject->limits, n_eff, explained);
    for (const Mismatch& m : located) {
      UnexplainedMismatch u;
      u.where = m;
      u.description = description;
      u.explained_fraction = explained;
      d.unexplained.push_back(u);
    }
  }
  d.verdict = !d.unexplained.empty() ? Verdict::unexplained : d.effects.empty() ? Verdict::none : Verdict::explained;

  // Plain sentences.
  std::vector<std::string> s;
  if (d.mismatches.empty()) {
    double worst = 1;
    for (const auto& r : d.residuals_before) worst = std::min(worst, r.p_value);
    const std::size_t judged = d.residuals_before.size() - unjudged.size();
    s.push_back(fmt::format(
        "No missing physics found: the residuals of {} are consistent with the "
        "trial-to-trial noise (smallest chi-square p = {:.2g}, before correction for {} tests).",
        unjudged.empty() ? fmt::format("all {} configurations", judged)
                         : fmt::format("the {} judged configuration{}", judged, judged == 1 ? "" : "s"),
        worst, judged));
  } else {
    const std::size_t shown = std::min<std::size_t>(d.mismatches.size(), 4);
    for (std::size_t i = 0; i < shown; ++i) s.push_back(describe_mismatch(d.mismatches[i]) + ".");
    if (d.mismatches.size() > shown)
      s.push_back(fmt::format("... and {} more mismatch windows (result.json, diagnosis.md).", d.mismatches.size() - shown));
  }
  for (const AcceptedEffect& a : d.effects) {
    std::string values;
    for (const auto& p : a.params)
      values += fmt::format("{}{} = {:.4g} (95 % CI {:.4g} to {:.4g}) {}", values.empty() ? "" : ", ", p.name,
                            p.value, p.ci_low, p.ci_high, p.unit);
    s.push_back(fmt::format("Missing physics: {}. Added {} with {}{}.", a.physics, a.name, values,
                            a.fitted_with_exp1 ? ", fitted on all three experiments" : ""));
    s.push_back(fmt::format(
        "MAE on the fitted configurations {:.4f} -> {:.4f} rad; on unseen data {:.4f} -> {:.4f} rad "
        "(F = {:.1f}, p = {:.2g}).",
        a.mae_before, a.mae_after, a.validation_mae_before, a.validation_mae_after, a.evidence.f_statistic,
        a.evidence.p_value));
  }
  for (std::size_t i = 0; i < d.unexplained.size(); ++i) {
    const UnexplainedMismatch& u = d.unexplained[i];
    if (i == 3) {
      s.push_back(fmt::format("... and {} more unexplained windows (result.json, diagnosis.md).", d.unexplained.size() - 3));
      break;
    }
    std::string formula;
    for (const SparseTerm& t : u.description)
      formula += fmt::format("{}{:+.3g} {}", formula.empty() ? "" : " ", t.coefficient, t.term);
    s.push_back(fmt::format(
        "Unexplained: {} remains and no catalogue term explains it{}.", describe_mismatch(u.where),
        formula.empty() ? ""
                        : fmt::format("; over all configurations dM(t) ~ {} (explains {:.0f} % of its variance)", formula,
                                      100 * u.explained_fraction)));
  }
  if (!unjudged.empty())
    s.push_back(fmt::format("Not judged: {} (fewer than two usable trials, so no noise estimate).", unjudged_list()));
  if (d.interrupted) s.push_back("The diagnosis was interrupted; what it reached is reported.");
  d.summary.insert(d.summary.end(), s.begin(), s.end());
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return d;
}

}  // namespace armfit
