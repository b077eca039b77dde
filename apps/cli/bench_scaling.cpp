#include "bench_scaling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/subject_file.hpp"
#include "pipeline/pipeline.hpp"
#include "recordings/averaging.hpp"
#include "recordings/quality.hpp"
#include "synth/protocol.hpp"
#include "synth/truth_file.hpp"

namespace armfit_bench {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// `copies` generated protocols of P1 (seeds seed, seed + 1, ...) with recordings of
// `window` seconds after the release. Merged: their trials averaged together (more trials
// per configuration); otherwise each protocol's configurations fitted as targets of their own
// (more configurations).
armfit::TargetSet scaled_targets(armfit::LoadedSubject& subject, const armfit::SyntheticTruth& truth,
                                 std::uint64_t seed, int copies, bool merge, double window,
                                 std::size_t& trials_used) {
  subject.fit.window_s = window;
  armfit::ProtocolOptions po = armfit::protocol_options_for(subject.subject);
  po.qc_window = window;
  po.frames = static_cast<int>((po.release_max + window + 1.0) * po.rate_hz);
  std::vector<armfit::Recordings> parts;
  for (int c = 0; c < copies; ++c) {
    armfit::GeneratorRun run;
    run.seed = seed + static_cast<std::uint64_t>(c);
    const armfit::GeneratedProtocol p = armfit::generate_protocol(subject.subject, truth, run, po);
    parts.push_back(armfit::recordings_from_protocol(subject, p, armfit::recordings_window(subject.fit)));
  }
  armfit::TargetSet all;
  trials_used = 0;
  auto count_used = [&](const armfit::TargetSet& t) {
    for (const armfit::FitTarget& f : t.fitted) trials_used += f.n_trials;
  };
  if (merge) {
    armfit::Recordings merged;
    for (armfit::Recordings& r : parts)
      for (armfit::ProcessedTrial& t : r.result.trials) merged.result.trials.push_back(std::move(t));
    armfit::apply_quality_control(merged.result.trials);
    merged.result.averages = armfit::average_configurations(merged.result.trials);
    all = armfit::make_target_set(merged, subject);
    count_used(all);
    return all;
  }
  for (const armfit::Recordings& r : parts) {
    armfit::TargetSet t = armfit::make_target_set(r, subject);
    count_used(t);
    for (armfit::FitTarget& f : t.fitted) all.fitted.push_back(std::move(f));
    if (all.validation.empty()) all.validation = std::move(t.validation);
    for (armfit::FitTarget& f : t.held_out) all.held_out.push_back(std::move(f));
  }
  return all;
}

// The first demo truth (data/demo/truth/, in name order) of subject P1 that hides a term: a
// diagnosis that names something, the costly case.
std::string hidden_term_truth() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator("data/demo/truth")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& f : files) {
    const armfit::SyntheticTruth t = armfit::load_truth(f);
    if (t.subject == "P1" && !t.effect_names.empty()) return f.string();
  }
  throw std::runtime_error("no demo truth of P1 with a hidden term in data/demo/truth/");
}

// One table: the journal's protocol, then each dimension at 2x and 4x.
void scaling_table(const armfit::LoadedSubject& base, const armfit::SyntheticTruth& truth,
                   const ScalingBenchOptions& o) {
  fmt::print("| varied | factor | fitted configurations | trials fitted | window [s] | simulated s per evaluation "
             "| evaluations | fit [s] | per evaluation [ms] | diagnosis [s] | verdict, first term |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct Case {
    const char* varied;
    int factor;
    int copies;
    bool merge;
    double window;
  };
  const std::vector<Case> cases{{"(journal's protocol)", 1, 1, true, 2.0},
                                {"trials", 2, 2, true, 2.0},         {"trials", 4, 4, true, 2.0},
                                {"configurations", 2, 2, false, 2.0}, {"configurations", 4, 4, false, 2.0},
                                {"recording length", 2, 1, true, 4.0}, {"recording length", 4, 1, true, 8.0}};
  for (const Case& c : cases) {
    armfit::LoadedSubject subject = base;
    std::size_t trials = 0;
    armfit::TargetSet targets = scaled_targets(subject, truth, o.seed, c.copies, c.merge, c.window, trials);
    const std::size_t n_configs = targets.fitted.size();
    double simulated_s = 0;
    for (const armfit::FitTarget& t : targets.fitted) simulated_s += t.t.back() - t.t.front();
    armfit::FitProblem problem(subject.subject, std::move(targets), o.threads);
    const armfit::FitRun fit =
        armfit::run_fit(problem, armfit::fit_seeds(std::nullopt), armfit::fit_procedure_options(subject.fit));
    const std::size_t evaluations = problem.objective.counters().evaluations;
    const auto start = clock_type::now();
    const armfit::Diagnosis d = armfit::diagnose_fit(problem, fit.outcome.params, armfit::DiagnosisOptions{});
    const double diagnosis_s = seconds_since(start);
    fmt::print("| {} | {}x | {} | {} | {:g} | {:.0f} | {} | {:.2f} | {:.2f} | {:.2f} | {}, {} |\n", c.varied, c.factor,
               n_configs, trials, c.window, simulated_s, evaluations, fit.wall_s,
               1e3 * fit.wall_s / static_cast<double>(evaluations), diagnosis_s, armfit::to_string(d.verdict),
               d.effects.empty() ? "none" : d.effects.front().name);
    std::fflush(stdout);
  }
}

}  // namespace

void run_scaling_benchmark(const ScalingBenchOptions& o) {
  const armfit::LoadedSubject base = armfit::load_subject("data/P1.yaml");
  fmt::print("cost against the study's size: generated P1 protocols (seeds from {}), {} threads; fit: both "
             "stages from the physiological and zero seeds; diagnosis: armfit's default options\n",
             o.seed, o.threads);
  for (const std::string& truth_file : {std::string("data/synthetic/P1.truth.yaml"), hidden_term_truth()}) {
    const armfit::SyntheticTruth truth = armfit::load_truth(truth_file);
    fmt::print("\n{} ({})\n\n", truth_file, truth.effect_names.empty() ? "no hidden term" : "hidden: " + truth.effect_names.front());
    scaling_table(base, truth, o);
  }
}

}  // namespace armfit_bench
