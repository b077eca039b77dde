#include "pipeline/subject_fit.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>

#include "diagnose/diagnosis.hpp"
#include "fit/fit_procedure.hpp"
#include "fit/mae_surfaces.hpp"
#include "fit/objective.hpp"
#include "fit/thread_pool.hpp"
#include "fit/uncertainty.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "io/yaml_document.hpp"
#include "pipeline/results_folder.hpp"
#include "pipeline/results_folder_name.hpp"
#include "recordings/coverage.hpp"
#include "recordings/session.hpp"
#include "report/diagnosis_report.hpp"
#include "report/fit_report.hpp"
#include "report/recordings_report.hpp"

namespace armfit {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

ConfigurationResults evaluate_group(Objective* objective, const PassiveParams<double>& p) {
  ConfigurationResults g;
  g.mae = std::nan("");
  if (!objective) return g;
  g.targets = objective->targets();
  g.mae = objective->evaluate(p, g.fits);
  return g;
}

void print_recordings(std::ostream& out, const std::string& subject, const RecordingsResult& r) {
  fmt::print(out, "{}: {} recordings\n", subject, r.trials.size());
  for (const auto& t : r.trials)
    if (!t.used) fmt::print(out, "  left out  {}: {}\n", t.file, t.reason);
  fmt::print(out, "  {:>4} {:>5} {:>7} {:>13} {:>18}\n", "exp", "load", "trials", "theta0 [deg]", "mean spread [deg]");
  for (const auto& a : r.averages) {
    double sd = 0;
    std::size_t n = 0;
    for (double v : a.sd)
      if (std::isfinite(v)) sd += v, ++n;
    fmt::print(out, "  {:>4} {:>5g} {:>7} {:>13.1f} {:>18.2f}\n", number(a.experiment), a.load_kg, a.n_trials,
               a.theta0_mean * 180 / M_PI, n ? sd / static_cast<double>(n) * 180 / M_PI : 0.0);
  }
}

/// The uncertainty of a run interrupted before it was estimated: unknown (NaN, written as
/// null), never the zeros of a default that would read as certainty.
ParameterUncertainty unknown_uncertainty() {
  const double nan = std::nan("");
  ParameterUncertainty u;
  u.se.fill(nan);
  u.se_residuals.fill(nan);
  u.se_trials.fill(nan);
  for (auto& row : u.correlation) row.fill(nan);
  u.residual_sd = u.lag1_correlation = u.effective_fraction = nan;
  u.samples = 0;
  return u;
}

/// Runs a writer into the staging folder; a failure (a full disk, gnuplot) becomes
/// ResultsNotWritten, saying that the earlier result is kept.
template <class Write>
void staged(const ResultsFolder& folder, Write&& write) {
  try {
    write();
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ResultsNotWritten(folder.not_written_message(e.what()));
  }
}

void print_table(std::ostream& out, const FitReport& r) {
  const auto p = r.outcome.params.as_array();
  static const char* labels[] = {"b_arm (Nms/rad)", "k_m1 (N/m)",      "b_m1 (Ns/m)",      "k_m2 (N/m)",
                                 "b_m2 (Ns/m)",     "k_lim (Nm/rad)",  "b_lim (Nms/rad)"};
  fmt::print(out, "\n{} fitted parameters{} (like the journal's Table 3)\n", r.subject,
             r.outcome.interrupted ? " - INTERRUPTED, best reached so far" : "");
  fmt::print(out, "  {:<17} {:>11} {:>11}  {}\n", "", "value", "+- SE", "determined by the data");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double se = r.uncertainty.se[i];
    fmt::print(out, "  {:<17} {:>11.4g} {:>11} {}\n", labels[i], p[i],
               std::isfinite(se) ? fmt::format("{:.2g}", se) : std::string(std::isnan(se) ? "n/a" : "inf"),
               std::isnan(se) ? "  not estimated" : r.uncertainty.determined[i] ? "  yes" : "  NO");
  }
  fmt::print(out, "  {:<17} {:>11.4g}   ({} configurations)\n", "MAE (rad)", r.fitted.mae, r.fitted.targets.size());
  if (std::isfinite(r.validation.mae)) {
    std::string held;
    for (const FitTarget& t : r.validation.targets) held += fmt::format(" {}/{:g} kg", number(t.experiment), t.load_kg);
    fmt::print(out, "  {:<17} {:>11.4g}   (held out, first {:g} s:{})\n", "validation MAE", r.validation.mae,
               r.settings.validation_window_s, held);
  }
  fmt::print(out, "  {} objective evaluations, {} simulations ({} failed), fit {:.2f} s on {} thread{}\n",
             r.timing.evaluations, r.timing.simulations, r.timing.failures, r.timing.wall_s, r.timing.threads,
             r.timing.threads == 1 ? "" : "s");
}

}  // namespace

SubjectRunSummary run_subject_fit(const SubjectRunOptions& o) {
  const auto t_start = clock_type::now();
  std::ostream* log = o.progress;
  LoadedSubject loaded = load_subject(o.subject_file);
  if (log)
    for (const auto& w : loaded.warnings) fmt::print(*log, "warning: {}\n", w);
  const FitSettings& fs = loaded.fit;
  if (fs.muscle_torque_sign) loaded.subject.sign = *fs.muscle_torque_sign;
  std::optional<PassiveParams<double>> earlier;
  if (fs.earlier_fit) earlier = load_params(*fs.earlier_fit);  // checked before any work

  SubjectRunSummary summary;
  summary.out_dir = o.out_dir;
  if (summary.out_dir.empty()) {  // results/<subject>/, the name made one safe path component
    const std::string folder = results_folder_name(loaded.subject.name);
    summary.out_dir = std::filesystem::path("results") / folder;
    if (log && folder != loaded.subject.name)
      fmt::print(*log, "warning: subject name {} is not usable as a folder name; results go to {}/ (--out "
                       "chooses the folder)\n",
                 quote_text(loaded.subject.name), summary.out_dir.string());
  }
  // The results folder, before any work (pipeline/results_folder.hpp): everything is
  // written into its staging folder, which replaces it only at the end.
  ResultsFolder folder(summary.out_dir);
  const double window = std::max(fs.window_s, fs.validation_window_s);
  const RecordingsResult recordings = process_recordings(loaded, window);
  const FitCoverage coverage = fit_coverage(loaded, recordings);  // throws when nothing is fitted
  std::vector<FitTarget> fit_targets = make_targets(recordings.averages, fs.experiments, fs.loads, fs.window_s,
                                                    fs.weight_by_spread, &recordings.trials);
  if (fit_targets.empty())
    throw InputError(loaded.file.string(), 0, "fit",
                     "no usable trial in any fitted configuration (experiments and loads of the fit section)");
  std::vector<FitTarget> val_targets =
      make_targets(recordings.averages, fs.validation_experiments, {0.0, 1.0, 2.0}, fs.validation_window_s, false);

  staged(folder, [&] { write_recordings_report(folder.staging(), loaded.subject.name, recordings); });
  if (log) print_recordings(*log, loaded.subject.name, recordings);
  if (log)
    for (const auto& w : coverage.warnings) fmt::print(*log, "warning: {}\n", w);

  ThreadPool pool(o.threads);
  Objective objective(loaded.subject, std::move(fit_targets), pool, o.solver);
  std::optional<Objective> validation;
  if (!val_targets.empty()) validation.emplace(loaded.subject, std::move(val_targets), pool, o.solver);

  std::vector<Seed> seeds;
  if (earlier) seeds.push_back({"earlier fit", *earlier});
  seeds.push_back({"physiological", physiological_seed()});
  seeds.push_back({"zeros", PassiveParams<double>{}});

  if (log)
    fmt::print(*log, "{}: fitting {} configurations ({} held out) on {} thread{}, {} seeds\n", loaded.subject.name,
               objective.targets().size(), validation ? validation->targets().size() : 0, pool.size(),
               pool.size() == 1 ? "" : "s", seeds.size());
  auto last_print = clock_type::now();
  const FitProgressFunction progress = [&](int stage, const std::string& run, std::size_t evals, double best) {
    if (!log || seconds_since(last_print) < 0.5) return;
    last_print = clock_type::now();
    fmt::print(*log, "  stage {} {:<14} {:>6} evaluations, best MAE {:.6g} rad\n", stage, run, evals, best);
    log->flush();
  };
  FitProcedureOptions fopt;
  fopt.local.algorithm = fs.algorithm;
  const auto t_fit = clock_type::now();
  FitReport r;
  r.outcome = fit_parameters(objective, seeds, fopt, o.stop, progress);
  r.timing.wall_s = seconds_since(t_fit);
  if (log) {
    for (const SeedOutcome& s : r.outcome.seeds)
      fmt::print(*log, "  stage 1 seed {:<14} MAE {:.6g} rad after {} evaluations{}\n", s.seed.name, s.run.mae,
                 s.run.evaluations, s.local_minimum ? "  <- worse local minimum" : "");
    fmt::print(*log, "  stage 2: {} restart{}, MAE {:.6g} rad{}\n", r.outcome.restarts.size(),
               r.outcome.restarts.size() == 1 ? "" : "s", r.outcome.mae,
               r.outcome.journal_rule_restart > 0
                   ? fmt::format(" (the journal's 3-s.f. rule would have stopped after restart {})",
                                 r.outcome.journal_rule_restart)
                   : std::string());
  }

  r.subject = loaded.subject.name;
  r.subject_file = o.subject_file.string();
  r.settings = fs;
  r.sign = loaded.subject.sign;
  r.solver = o.solver;
  r.recordings = &recordings;
  r.coverage = &coverage;
  r.warnings = loaded.warnings;
  r.warnings.insert(r.warnings.end(), coverage.warnings.begin(), coverage.warnings.end());
  r.fitted = evaluate_group(&objective, r.outcome.params);
  r.validation = evaluate_group(validation ? &*validation : nullptr, r.outcome.params);
  const bool stopped = o.stop && o.stop->load();
  r.uncertainty = stopped ? unknown_uncertainty() : estimate_uncertainty(objective, r.outcome.params);
  if (!stopped && o.surfaces) {
    if (log) fmt::print(*log, "  MAE surfaces: 21 pairs of {}x{} points\n", o.surface_points, o.surface_points);
    r.surfaces = mae_surfaces(objective, r.outcome.params, o.surface_points, o.stop);
  }
  Diagnosis diagnosis;
  if (!(o.stop && o.stop->load()) && o.diagnose) {
    // The held-out configurations over the fit's window, with their trials: the diagnosis
    // judges them like the fitted ones.
    DiagnosisInput in;
    in.subject = &loaded.subject;
    in.fitted = objective.targets();
    in.held_out = make_targets(recordings.averages, fs.validation_experiments, {0.0, 1.0, 2.0}, fs.window_s,
                               fs.weight_by_spread, &recordings.trials);
    in.params = r.outcome.params;
    if (log) fmt::print(*log, "{}: diagnosis of the fitted model\n", loaded.subject.name);
    const DiagnosisProgress say = [&](const std::string& line) {
      if (!log) return;
      fmt::print(*log, "  {}\n", line);
      log->flush();
    };
    diagnosis = diagnose(in, pool, o.diagnosis, o.solver, o.stop, say);
    r.diagnosis = &diagnosis;
  }
  r.outcome.interrupted = r.outcome.interrupted || (o.stop && o.stop->load());
  const ObjectiveCounters& c = objective.counters();
  r.timing.evaluations = c.evaluations;
  r.timing.simulations = c.simulations + (validation ? validation->counters().simulations : 0);
  r.timing.failures = c.failures + (validation ? validation->counters().failures : 0);
  r.timing.threads = pool.size();
  r.timing.total_s = seconds_since(t_start);
  staged(folder, [&] { write_fit_report(folder.staging(), r, o.stop); });
  const PublishedResults published = folder.publish(r.outcome.interrupted);
  summary.out_dir = published.folder;
  summary.beside_earlier = published.beside_earlier;
  summary.earlier = published.earlier;
  if (log) {
    print_table(*log, r);
    if (r.diagnosis) {
      fmt::print(*log, "\ndiagnosis ({}, {:.1f} s):\n", to_string(r.diagnosis->verdict), r.diagnosis->seconds);
      for (const std::string& line : diagnosis_summary(*r.diagnosis)) fmt::print(*log, "  {}\n", line);
    }
    fmt::print(*log, "results in {}/\n", summary.out_dir.string());
  }
  summary.interrupted = r.outcome.interrupted;
  summary.mae = r.fitted.mae;
  return summary;
}

}  // namespace armfit
