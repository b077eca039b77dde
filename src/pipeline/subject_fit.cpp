#include "pipeline/subject_fit.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>

#include "io/input_error.hpp"
#include "io/yaml_document.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/results_folder.hpp"
#include "pipeline/results_folder_name.hpp"
#include "report/diagnosis_report.hpp"
#include "report/fit_report.hpp"
#include "report/recordings_report.hpp"

namespace armfit {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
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


void print_table(std::ostream& out, const FitReport& r) {
  const auto p = r.outcome.params.as_array();
  fmt::print(out, "\n{} fitted parameters{} (like the journal's Table 3)\n", r.subject,
             r.outcome.interrupted ? " - INTERRUPTED, best reached so far" : "");
  fmt::print(out, "  {:<17} {:>11} {:>11}  {}\n", "", "value", "+- SE", "determined by the data");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double se = r.uncertainty.se[i];
    const ParamSpec& spec = passive_parameters[i];
    fmt::print(out, "  {:<17} {:>11.4g} {:>11} {}\n", fmt::format("{} ({})", spec.name, spec.unit), p[i],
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
  const SubjectInput input = read_subject_input(o.subject_file);  // the earlier fit too: before any work
  const LoadedSubject& loaded = input.loaded;
  if (log)
    for (const auto& w : loaded.warnings) fmt::print(*log, "warning: {}\n", w);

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
  const Recordings recordings = recordings_from_files(loaded);
  TargetSet targets = make_target_set(recordings, loaded);

  staged(folder, [&] { write_recordings_report(folder.staging(), loaded.subject.name, recordings.result); });
  if (log) print_recordings(*log, loaded.subject.name, recordings.result);
  if (log)
    for (const auto& w : recordings.coverage->warnings) fmt::print(*log, "warning: {}\n", w);

  FitProblem problem(loaded.subject, std::move(targets), o.threads, o.solver);
  const std::vector<Seed> seeds = fit_seeds(input.earlier);
  if (log)
    fmt::print(*log, "{}: fitting {} configurations ({} held out) on {} thread{}, {} seeds\n", loaded.subject.name,
               problem.objective.targets().size(), problem.validation ? problem.validation->targets().size() : 0,
               problem.pool.size(), problem.pool.size() == 1 ? "" : "s", seeds.size());
  auto last_print = clock_type::now();
  const FitProgressFunction progress = [&](int stage, const std::string& run, std::size_t evals, double best) {
    if (!log || seconds_since(last_print) < 0.5) return;
    last_print = clock_type::now();
    fmt::print(*log, "  stage {} {:<14} {:>6} evaluations, best MAE {:.6g} rad\n", stage, run, evals, best);
    log->flush();
  };
  const FitRun fit = run_fit(problem, seeds, fit_procedure_options(loaded.fit), o.stop, progress);
  if (log) {
    for (const SeedOutcome& s : fit.outcome.seeds)
      fmt::print(*log, "  stage 1 seed {:<14} MAE {:.6g} rad after {} evaluations{}\n", s.seed.name, s.run.mae,
                 s.run.evaluations, s.local_minimum ? "  <- worse local minimum" : "");
    fmt::print(*log, "  stage 2: {} restart{}, MAE {:.6g} rad{}\n", fit.outcome.restarts.size(),
               fit.outcome.restarts.size() == 1 ? "" : "s", fit.outcome.mae,
               fit.outcome.journal_rule_restart > 0
                   ? fmt::format(" (the journal's 3-s.f. rule would have stopped after restart {})",
                                 fit.outcome.journal_rule_restart)
                   : std::string());
  }

  const auto stopped = [&] { return o.stop && o.stop->load(); };
  AssessmentOptions ao;
  ao.uncertainty = !stopped();
  ao.surfaces = ao.uncertainty && o.surfaces;
  ao.surface_points = o.surface_points;
  if (log && ao.surfaces)
    fmt::print(*log, "  MAE surfaces: 21 pairs of {}x{} points\n", o.surface_points, o.surface_points);
  FitAssessment assessment = assess_fit(problem, fit.outcome.params, ao, o.stop);
  Diagnosis diagnosis;
  const bool diagnosed = !stopped() && o.diagnose;
  if (diagnosed) {
    if (log) fmt::print(*log, "{}: diagnosis of the fitted model\n", loaded.subject.name);
    const DiagnosisProgress say = [&](const std::string& line) {
      if (!log) return;
      fmt::print(*log, "  {}\n", line);
      log->flush();
    };
    diagnosis = diagnose_fit(problem, fit.outcome.params, o.diagnosis, o.stop, say);
  }
  FitReport r = make_report(input, o.subject_file, recordings, problem, fit, std::move(assessment),
                            diagnosed ? &diagnosis : nullptr);
  r.outcome.interrupted = r.outcome.interrupted || stopped();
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
