#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fit/mae_surfaces.hpp"
#include "fit/uncertainty.hpp"
#include "io/input_error.hpp"
#include "recordings/averaging.hpp"
#include "recordings/quality.hpp"
#include "recordings/trial.hpp"
#include "recordings/vicon_csv.hpp"
#include "synth/protocol.hpp"

namespace armfit {

namespace {

ConfigurationResults evaluate_group(Objective* objective, const PassiveParams<double>& p) {
  ConfigurationResults g;
  g.mae = std::nan("");
  if (!objective) return g;
  g.targets = objective->targets();
  g.mae = objective->evaluate(p, g.fits);
  return g;
}

// The held-out prediction's experiments are judged at every load recorded.
const std::vector<double> all_loads{0.0, 1.0, 2.0};

}  // namespace

SubjectInput read_subject_input(const std::filesystem::path& subject_file) {
  SubjectInput in{load_subject(subject_file), std::nullopt};
  const FitSettings& fs = in.loaded.fit;
  if (fs.muscle_torque_sign) in.loaded.subject.sign = *fs.muscle_torque_sign;
  if (fs.earlier_fit) {
    // A final model (params.final.yaml) seeds the fit with its passive part; the fit is the
    // journal's model, and the diagnosis judges every term afresh.
    const ModelParams m = load_model_params(*fs.earlier_fit);
    in.earlier = m.passive;
    if (!m.terms.empty()) {
      std::string names;
      for (const std::string& t : m.terms) names += (names.empty() ? "" : ", ") + t;
      in.loaded.warnings.push_back(fmt::format("earlier_fit {} holds candidate terms ({}); the fit starts from its "
                                               "passive parameters only, and the diagnosis tests the terms afresh",
                                               fs.earlier_fit->string(), names));
    }
  }
  return in;
}

double recordings_window(const FitSettings& settings) {
  return std::max(settings.window_s, settings.validation_window_s);
}

Recordings recordings_from_files(const LoadedSubject& subject) {
  Recordings r;
  r.result = process_recordings(subject, recordings_window(subject.fit));
  r.coverage = fit_coverage(subject, r.result);  // throws when nothing is fitted
  return r;
}

Recordings recordings_from_protocol(const LoadedSubject& subject, const GeneratedProtocol& protocol,
                                    double window_s) {
  Recordings r;
  for (const TrialRecord& rec : protocol.trials) {
    const auto file = std::find_if(protocol.files.begin(), protocol.files.end(),
                                   [&](const GeneratedFile& f) { return f.name == rec.plan.file_name; });
    if (file == protocol.files.end())
      throw std::logic_error("generated protocol without the file of trial " + rec.plan.file_name);
    r.result.trials.push_back(process_trial(parse_vicon_csv(file->text, file->name), subject.markers,
                                            rec.plan.experiment, rec.plan.load_kg, window_s));
  }
  apply_quality_control(r.result.trials);
  r.result.averages = average_configurations(r.result.trials);
  return r;
}

TargetSet make_target_set(const Recordings& recordings, const LoadedSubject& subject) {
  const FitSettings& fs = subject.fit;
  const RecordingsResult& rec = recordings.result;
  TargetSet t;
  t.fitted = make_targets(rec.averages, fs.experiments, fs.loads, fs.window_s, fs.weight_by_spread, &rec.trials);
  if (t.fitted.empty())
    throw InputError(subject.file.string(), 0, "fit",
                     "no usable trial in any fitted configuration (experiments and loads of the fit section)");
  t.validation = make_targets(rec.averages, fs.validation_experiments, all_loads, fs.validation_window_s, false);
  t.held_out = make_targets(rec.averages, fs.validation_experiments, all_loads, fs.window_s, fs.weight_by_spread,
                            &rec.trials);
  return t;
}

FitProblem::FitProblem(const Subject& subject, TargetSet targets, unsigned threads, const SolverOptions& s)
    : solver(s), pool(threads), objective(subject, std::move(targets.fitted), pool, s),
      held_out(std::move(targets.held_out)) {
  if (!targets.validation.empty()) validation.emplace(subject, std::move(targets.validation), pool, s);
}

std::vector<Seed> fit_seeds(const std::optional<PassiveParams<double>>& earlier) {
  std::vector<Seed> seeds;
  if (earlier) seeds.push_back({"earlier fit", *earlier});
  seeds.push_back({"physiological", physiological_seed()});
  seeds.push_back({"zeros", PassiveParams<double>{}});
  return seeds;
}

FitProcedureOptions fit_procedure_options(const FitSettings& settings) {
  FitProcedureOptions o;
  o.local.algorithm = settings.algorithm;
  return o;
}

FitRun run_fit(FitProblem& problem, const std::vector<Seed>& seeds, const FitProcedureOptions& options,
               const std::atomic<bool>* stop, const FitProgressFunction& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  FitRun r;
  r.outcome = fit_parameters(problem.objective, seeds, options, stop, progress);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

FitAssessment assess_fit(FitProblem& problem, const PassiveParams<double>& params, const AssessmentOptions& o,
                         const std::atomic<bool>* stop) {
  FitAssessment a;
  a.fitted = evaluate_group(&problem.objective, params);
  a.validation = evaluate_group(problem.validation ? &*problem.validation : nullptr, params);
  a.uncertainty = o.uncertainty ? estimate_uncertainty(problem.objective, params)
                              : ParameterUncertainty::unknown(PassiveParams<>::size);
  if (o.surfaces) a.surfaces = mae_surfaces(problem.objective, params, o.surface_points, stop);
  return a;
}

Diagnosis diagnose_fit(FitProblem& problem, const PassiveParams<double>& params, const DiagnosisOptions& options,
                       const std::atomic<bool>* stop, const DiagnosisProgress& progress) {
  DiagnosisInput in;
  in.subject = &problem.objective.subject();
  in.fitted = problem.objective.targets();
  in.held_out = problem.held_out;
  in.params = params;
  return diagnose(in, problem.pool, options, problem.solver, stop, progress);
}

FitReport make_report(const SubjectInput& subject, const std::filesystem::path& subject_file,
                      const Recordings& recordings, const FitProblem& problem, const FitRun& fit,
                      FitAssessment assessment, const Diagnosis* diagnosis) {
  const LoadedSubject& loaded = subject.loaded;
  FitReport r;
  r.subject = loaded.subject.name;
  r.subject_file = subject_file.string();
  r.settings = loaded.fit;
  r.sign = loaded.subject.sign;
  r.solver = problem.solver;
  r.recordings = &recordings.result;
  r.coverage = recordings.coverage ? &*recordings.coverage : nullptr;
  r.warnings = loaded.warnings;
  if (recordings.coverage)
    r.warnings.insert(r.warnings.end(), recordings.coverage->warnings.begin(), recordings.coverage->warnings.end());
  r.outcome = fit.outcome;
  r.fitted = std::move(assessment.fitted);
  r.validation = std::move(assessment.validation);
  r.uncertainty = std::move(assessment.uncertainty);
  r.surfaces = std::move(assessment.surfaces);
  r.diagnosis = diagnosis;
  r.timing.wall_s = fit.wall_s;
  const ObjectiveCounters& c = problem.objective.counters();
  const Objective* v = problem.validation ? &*problem.validation : nullptr;
  r.timing.evaluations = c.evaluations;
  r.timing.simulations = c.simulations + (v ? v->counters().simulations : 0);
  r.timing.failures = c.failures + (v ? v->counters().failures : 0);
  r.timing.threads = problem.pool.size();
  return r;
}

}  // namespace armfit
