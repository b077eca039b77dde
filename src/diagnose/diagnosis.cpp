#include "diagnose/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "diagnose/inverse_dynamics.hpp"
#include "diagnose/linearised.hpp"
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
    for (std::size_t k = 0; k < PassiveParams<>::size; ++k) {
      names.emplace_back(PassiveParams<>::names[k]);
      units.emplace_back(PassiveParams<>::units[k]);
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

  /// The free parameters x (Layout order) with their standard errors and 95 % intervals
  /// (within the bounds).
  static std::vector<EffectParameterEstimate> with_intervals(const Layout& layout, const std::vector<double>& x,
                                                             const std::vector<double>& se) {
    std::vector<EffectParameterEstimate> out;
    for (std::size_t k = 0; k < x.size(); ++k) {
      EffectParameterEstimate e;
      e.name = layout.names[k];
      e.unit = layout.units[k];
      e.value = x[k];
      e.se = se[k];
      e.ci_low = std::max(e.value - 1.96 * e.se, layout.lo[k]);
      e.ci_high = std::min(e.value + 1.96 * e.se, layout.hi[k]);
      out.push_back(e);
    }
    return out;
  }

  /// Every free parameter of `point` with its standard error and 95 % interval, from the
  /// sensitivity of the simulated `targets` (fit/uncertainty.hpp).
  std::vector<EffectParameterEstimate> estimates(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                                                 const std::vector<std::size_t>& targets) {
    const LinearisedFit lin = linearise(point, free_effects, targets);
    std::vector<std::size_t> every(targets.size());
    for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
    return with_intervals(Layout(free_effects), lin.x(), lin.subset_uncertainty(every, lin.x()).se);
  }

  /// The estimates of one term's parameters.
  std::vector<EffectParameterEstimate> confidence(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                                                  const std::vector<std::size_t>& targets, std::size_t effect) {
    const std::vector<EffectParameterEstimate> all = estimates(point, free_effects, targets);
    std::vector<EffectParameterEstimate> out;
    const EffectInfo& info = effect_catalogue()[effect];
    for (std::size_t q = 0; q < info.n_params; ++q)
      for (const EffectParameterEstimate& e : all)
        if (e.name == info.params[q].name) out.push_back(e);
    return out;
  }

  /// The model at `point` (`free_effects` free) linearised over the configurations `configs`.
  LinearisedFit linearise(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                          const std::vector<std::size_t>& configs) {
    Objective objective(subject_, subset(configs), pool_, solver_);
    const Layout layout(free_effects);
    std::vector<ConfigurationFit> scratch;
    const SampleFunction simulate = [&](const std::vector<double>& x, std::vector<double>& out) {
      const ModelPoint m = layout.unpack(x, point);
      return simulated_samples(objective, m.passive, m.effects, out, scratch);
    };
    const std::vector<double> x = layout.pack(point);
    return LinearisedFit(objective.targets(), sample_jacobian(simulate, x, layout.lo, layout.hi, layout.scale), x,
                         layout.lo, layout.hi);
  }

  /// Absorbed effects (consistency.hpp): the model refitted to each load and to each
  /// experiment of `fit_set` alone (a Gauss-Newton step from `point`, linearised.hpp) and
  /// the parameters compared; those of `point` against their physiological ranges.
  ConsistencyCheck consistency(const ModelPoint& point, const std::vector<std::size_t>& free_effects,
                               const std::vector<std::size_t>& fit_set) {
    ConsistencyCheck check;
    const Layout layout(free_effects);
    const LinearisedFit lin = linearise(point, free_effects, fit_set);
    if (!lin.ok()) return check;
    std::vector<PartitionTest> partitions;
    const auto split = [&](const std::string& partition, auto key, auto label) {
      std::vector<double> keys;
      for (std::size_t i : fit_set)
        if (std::find(keys.begin(), keys.end(), key(all_[i])) == keys.end()) keys.push_back(key(all_[i]));
      if (keys.size() < 2) return;
      PartitionTest part;
      part.partition = partition;
      for (double k : keys) {
        std::vector<std::size_t> group;  // positions in fit_set
        for (std::size_t pos = 0; pos < fit_set.size(); ++pos)
          if (key(all_[fit_set[pos]]) == k) group.push_back(pos);
        GroupEstimate g;
        g.label = label(k);
        g.value = lin.refit(group);
        g.se = lin.subset_uncertainty(group, g.value).se;
        for (std::size_t pos : group)
          g.dof += static_cast<double>(std::max<std::size_t>(all_[fit_set[pos]].n_trials, 1) - 1);
        part.groups.push_back(g);
      }
      partitions.push_back(part);
    };
    split("load", [](const FitTarget& t) { return t.load_kg; },
          [](double k) { return fmt::format("{:g} kg", k); });
    split("experiment", [](const FitTarget& t) { return static_cast<double>(number(t.experiment)); },
          [](double k) { return fmt::format("experiment {:g}", k); });
    if (partitions.empty()) return check;
    test_agreement(check, partitions, layout.names, layout.scale, opt_.alpha / 2);
    std::vector<std::size_t> whole;
    for (std::size_t pos = 0; pos < fit_set.size(); ++pos) whole.push_back(pos);
    std::vector<double> lo, hi;
    for (const EffectParameterEstimate& e : with_intervals(layout, lin.x(), lin.subset_uncertainty(whole, lin.x()).se)) {
      lo.push_back(e.ci_low);
      hi.push_back(e.ci_high);
    }
    check.implausible = implausible_parameters(layout.names, layout.units, lin.x(), lo, hi);
    return check;
  }

  /// Leave-one-configuration-out cross-validation (linearised.hpp): each of `configs`
  /// predicted by the model (`free_effects` free) refitted from `start` to the others.
  /// Returns each fold's MAE on its left-out configuration, in `configs` order.
  std::vector<double> cross_validate(const ModelPoint& start, const std::vector<std::size_t>& free_effects,
                                     const std::vector<std::size_t>& configs) {
    const LinearisedFit lin = linearise(start, free_effects, configs);
    if (!lin.ok()) return {};
    return lin.leave_one_out();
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

/// "k_m1 differs between 0 kg (850 +- 40) and 2 kg (420 +- 30) N/m, ..." and "k_m2 = 900 N/m
/// (95 % CI 850 to 950) lies outside its physiological range 0-500".
std::string consistency_text(const ConsistencyCheck& c) {
  std::vector<std::string> parts;
  const std::size_t shown = std::min<std::size_t>(c.disagreements.size(), 3);
  for (std::size_t i = 0; i < shown; ++i) {
    const ParameterDisagreement& g = c.disagreements[i];
    parts.push_back(fmt::format("{} differs between {} ({:.3g} +- {:.2g}) and {} ({:.3g} +- {:.2g}; z = {:.1f}, "
                                "p = {:.1e} over {} comparisons)",
                                g.parameter, g.group_a, g.value_a, g.se_a, g.group_b, g.value_b, g.se_b, g.z,
                                g.p_value, c.comparisons));
  }
  if (c.disagreements.size() > shown) parts.push_back(fmt::format("{} more differences", c.disagreements.size() - shown));
  for (const ImplausibleParameter& p : c.implausible)
    parts.push_back(fmt::format("{} = {:.3g} {} (95 % CI {:.3g} to {:.3g}) lies outside its physiological range "
                                "{:g}-{:g}",
                                p.parameter, p.value, p.unit, p.ci_low, p.ci_high, p.range_low, p.range_high));
  std::string out = c.disagreements.empty() ? "" : "the parameters fitted to each load and experiment alone disagree: ";
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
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
  std::vector<std::size_t> every;  // all configurations: the cross-validation's folds
  for (std::size_t i = 0; i < all.size(); ++i) every.push_back(i);
  if (opt.check_consistency && !engine.stopped()) {
    say("diagnosis: fitting each load and each experiment alone");
    d.consistency_before = engine.consistency(current, active_effects(current.effects), fit_set);
    if (!d.consistency_before.consistent())
      say(fmt::format("diagnosis: parameters inconsistent ({} disagreement(s), {} implausible)",
                      d.consistency_before.disagreements.size(), d.consistency_before.implausible.size()));
  }
  ConsistencyCheck consistency = d.consistency_before;
  bool exp1_in_fit = false;

  while (static_cast<int>(d.effects.size()) < opt.max_effects && (!located.empty() || !consistency.consistent()) &&
         !engine.stopped()) {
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
      if (located.empty() && consistency.consistent()) {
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
    // Cross-validation over all configurations, each predicted from a fit without it: the
    // base model's once per round, each candidate's after its refit.
    const std::vector<double> base_cv = n_refit > 0 ? engine.cross_validate(current, base_active, every)
                                                    : std::vector<double>{};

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
      auto free_cv = base_active;
      free_cv.push_back(scores[k].effect);
      std::sort(free_cv.begin(), free_cv.end());
      const std::vector<double> term_cv = engine.cross_validate(t.fit.point, free_cv, every);
      if (!base_cv.empty() && term_cv.size() == base_cv.size()) {
        double before = 0, after = 0;
        for (std::size_t f = 0; f < base_cv.size(); ++f) {
          before += base_cv[f];
          after += term_cv[f];
          if (term_cv[f] < base_cv[f]) ++c.cv_folds_improved;
        }
        c.cv_folds = static_cast<int>(base_cv.size());
        c.cv_mae_base = before / static_cast<double>(base_cv.size());
        c.cv_mae = after / static_cast<double>(base_cv.size());
      }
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
      auto free = base_active;
      free.push_back(t.score.effect);
      std::sort(free.begin(), free.end());
      ev.cv_folds = c.cv_folds;
      ev.cv_folds_improved = c.cv_folds_improved;
      ev.cv_mae_before = c.cv_mae_base;
      ev.cv_mae_after = c.cv_mae;
      if (c.cv_folds == 0) {
        c.reason = fmt::format("significant (p = {:.2g}) but not cross-validated: a simulation failed", t.p);
        continue;
      }
      if (!(ev.cv_mae_after < ev.cv_mae_before)) {
        c.reason = fmt::format("significant (p = {:.2g}) but does not improve the cross-validated prediction "
                               "({:.4f} -> {:.4f} rad, better in {} of {} configurations left out)",
                               t.p, ev.cv_mae_before, ev.cv_mae_after, ev.cv_folds_improved, ev.cv_folds);
        continue;
      }
      c.accepted = true;
      c.reason = fmt::format("significant (F = {:.1f}, p = {:.2g} < {:.2g}) and improves the cross-validated "
                             "prediction ({:.4f} -> {:.4f} rad, better in {} of {} configurations left out)",
                             t.F, t.p, alpha_each, ev.cv_mae_before, ev.cv_mae_after, ev.cv_folds_improved,
                             ev.cv_folds);
      AcceptedEffect a;
      const EffectInfo& info = effect_catalogue()[t.score.effect];
      a.name = std::string(info.name);
      a.physics = std::string(info.physics);
      a.params = engine.confidence(t.fit.point, free, fit_set, t.score.effect);
      a.mae_before = base_mae;
      a.mae_after = mean_mae_on(t.analysis.residuals, fit_set);
      a.validation_mae_before = ev.cv_mae_before;
      a.validation_mae_after = ev.cv_mae_after;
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
    if (opt.check_consistency && !engine.stopped())
      consistency = engine.consistency(current, active_effects(current.effects), fit_set);
    for (Mismatch& m : d.mismatches)
      if (m.explained_by.empty() &&
          std::none_of(located.begin(), located.end(), [&](const Mismatch& n) { return overlaps(m, n); }))
        m.explained_by = d.effects.back().name;
  }
  d.interrupted = engine.stopped();
  d.consistency_after = consistency;
  d.passive_after = current.passive;
  d.effects_after = current.effects;
  d.residuals_after = analysis.residuals;
  d.moment_after = analysis.moments.empty() ? engine.analyse(current).moments : analysis.moments;
  for (const auto& s : analysis.sims) d.simulated_after.push_back(s.mean.theta);

  // What remains: described, never named.
  if (!located.empty() || !consistency.consistent()) {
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
    d.description = description;
    d.description_explained_fraction = explained;
  }
  d.verdict = !d.unexplained.empty() || !consistency.consistent() ? Verdict::unexplained
              : d.effects.empty()                                 ? Verdict::none
                                                                  : Verdict::explained;

  // Plain sentences.
  std::vector<std::string> s;
  if (d.mismatches.empty() && d.consistency_before.consistent()) {
    double worst = 1;
    for (const auto& r : d.residuals_before) worst = std::min(worst, r.p_value);
    const std::size_t judged = d.residuals_before.size() - unjudged.size();
    s.push_back(fmt::format(
        "No missing physics found: the residuals of {} are consistent with the "
        "trial-to-trial noise (smallest chi-square p = {:.2g}, before correction for {} tests).",
        unjudged.empty() ? fmt::format("all {} configurations", judged)
                         : fmt::format("the {} judged configuration{}", judged, judged == 1 ? "" : "s"),
        worst, judged));
  } else if (d.mismatches.empty()) {
    s.push_back(fmt::format(
        "Every configuration is followed within the trials' scatter, but {}: the model absorbs physics it "
        "leaves out.",
        consistency_text(d.consistency_before)));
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
  if (!consistency.consistent() && d.unexplained.empty()) {
    std::string formula;
    for (const SparseTerm& t : d.description)
      formula += fmt::format("{}{:+.3g} {}", formula.empty() ? "" : " ", t.coefficient, t.term);
    s.push_back(fmt::format("Unexplained: {}{}; no catalogue term removes it{}.",
                            d.effects.empty() ? "" : "with the accepted terms, ", consistency_text(consistency),
                            formula.empty() ? ""
                                            : fmt::format(" (over all configurations dM(t) ~ {}, {:.0f} % of its variance)",
                                                          formula, 100 * d.description_explained_fraction)));
  }
  if (d.interrupted) s.push_back("The diagnosis was interrupted; what it reached is reported.");
  d.summary.insert(d.summary.end(), s.begin(), s.end());
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return d;
}

}  // namespace armfit
