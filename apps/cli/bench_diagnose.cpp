#include "bench_diagnose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "diagnose/diagnosis.hpp"
#include "exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "io/subject_file.hpp"
#include "pipeline/pipeline.hpp"
#include "synth/protocol.hpp"
#include "synth/random.hpp"
#include "synth/truth_file.hpp"

namespace armfit_bench {

namespace {

using clock_type = std::chrono::steady_clock;

// Each term's first fitted parameter is drawn log-uniformly over its physiological range
// (ParamSpec::phys_low..phys_high, from hardly detectable to obvious), with either sign if
// two-sided. The second parameter of two-parameter terms stays 0 (one muscle, one limit),
// except for terms declaring draw_side, whose side (muscle) is drawn.

struct Draw {
  std::string truth_effect;  // "none" or catalogue name
  double magnitude = 0;      // |value| relative position in its range, 0..1 (log scale)
  double value = 0;
  std::string subject;
  std::uint64_t seed = 0;
  std::string verdict, named;  // named: first accepted term or "none"
  double seconds = 0;
  double mae_before = 0;
};

}  // namespace

void run_diagnose_benchmark(const DiagnoseBenchOptions& o) {
  armfit::Rng rng(o.seed);
  const char* subjects[] = {"P1", "P2", "P3", "P4"};
  std::vector<Draw> plan;
  for (const armfit::EffectInfo& info : armfit::effect_catalogue()) {
    const armfit::EffectParameterInfo& r = info.params.at(0);
    for (int i = 0; i < o.draws_per_effect; ++i) {
      Draw d;
      d.truth_effect = std::string(info.name);
      d.magnitude = rng.uniform();
      d.value = r.phys_low * std::pow(r.phys_high / r.phys_low, d.magnitude);
      if (r.two_sided && rng.uniform() < 0.5) d.value = -d.value;
      d.subject = subjects[static_cast<std::size_t>(rng.uniform() * 4) % 4];
      d.seed = 1000 + static_cast<std::uint64_t>(rng.uniform() * 1e6);
      plan.push_back(d);
    }
  }
  for (int i = 0; i < o.null_draws; ++i) {
    Draw d;
    d.truth_effect = "none";
    d.subject = subjects[static_cast<std::size_t>(rng.uniform() * 4) % 4];
    d.seed = 1000 + static_cast<std::uint64_t>(rng.uniform() * 1e6);
    plan.push_back(d);
  }
  // --only keeps the draws of one term: the same draws as in the full run.
  if (!o.only.empty())
    plan.erase(std::remove_if(plan.begin(), plan.end(), [&](const Draw& d) { return d.truth_effect != o.only; }),
               plan.end());
  fmt::print("diagnosis benchmark: {} draws ({} per term, {} without), 2 threads\n", plan.size(), o.draws_per_effect,
             o.null_draws);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    Draw& d = plan[k];
    const auto t0 = clock_type::now();
    const armfit::LoadedSubject s = armfit::load_subject("data/" + d.subject + ".yaml");
    armfit::SyntheticTruth truth = armfit::load_truth("data/synthetic/" + d.subject + ".truth.yaml");
    truth.gaps_explicit = false;
    truth.gap_count = 0;
    truth.not_relaxed.reset();
    if (d.truth_effect != "none") {
      const std::size_t e = armfit::find_effect(d.truth_effect);
      const armfit::EffectInfo& info = armfit::effect_catalogue()[e];
      std::size_t q = 0;
      if (info.draw_side && info.n_params > 1 && (d.seed % 2) == 1) q = 1;
      auto a = truth.effects.as_array();
      a[info.params[q].index] = d.value;
      // A per-experiment parameter: a different size and sign in each experiment (fixed
      // factors, so the plan's random draws stay those of the other terms), the largest in
      // experiment 2.
      if (info.params[q].experiment != 0) {
        constexpr double factor[armfit::experiment_slots] = {0.5, 1.0, -0.7};
        const std::size_t first = info.params[q].index - static_cast<std::size_t>(info.params[q].experiment - 1);
        for (std::size_t j = 0; j < armfit::experiment_slots; ++j) a[first + j] = d.value * factor[j];
      }
      truth.effects = armfit::EffectParams<double>::from_array(a);
      truth.effect_names = {d.truth_effect};
    }
    armfit::GeneratorRun run;
    run.seed = d.seed;
    const armfit::GeneratedProtocol p =
        armfit::generate_protocol(s.subject, truth, run, armfit::protocol_options_for(s.subject));
    // The generated recordings, then the stages of `armfit_cli diagnose` (no earlier fit).
    const armfit::Recordings rec = armfit::recordings_from_protocol(s, p, armfit::recordings_window(s.fit));
    armfit::FitProblem problem(s.subject, armfit::make_target_set(rec, s), 2);
    const armfit::FitRun fit =
        armfit::run_fit(problem, armfit::fit_seeds(std::nullopt), armfit::fit_procedure_options(s.fit));
    const armfit::Diagnosis diag = armfit::diagnose_fit(problem, fit.outcome.params, armfit::DiagnosisOptions{});
    d.verdict = armfit::to_string(diag.verdict);
    d.named = diag.effects.empty() ? "none" : diag.effects.front().name;
    d.seconds = std::chrono::duration<double>(clock_type::now() - t0).count();
    d.mae_before = fit.outcome.mae;
    fmt::print("  {:>3}/{} {:<24} {:>9.4g} {} seed {:>7}: MAE {:.4f}, {:<11} first {:<24} ({:.1f} s; diagnosis {:.1f} s)\n",
               k + 1, plan.size(), d.truth_effect, d.value, d.subject, d.seed, d.mae_before, d.verdict, d.named,
               d.seconds, diag.seconds);
    std::fflush(stdout);
  }

  // Confusion matrix: rows the hidden term, columns the first term named ("none": none
  // accepted; verdict unexplained counted apart).
  std::vector<std::string> names;
  for (const auto& info : armfit::effect_catalogue()) names.emplace_back(info.name);
  names.emplace_back("none");
  std::string t = "| hidden \\ named | " ;
  for (std::size_t j = 0; j < names.size(); ++j) t += fmt::format("{} | ", j < names.size() - 1 ? std::to_string(j + 1) : "none");
  t += "unexplained | detected (low / mid / high magnitude) |\n|---|";
  for (std::size_t j = 0; j <= names.size(); ++j) t += "---|";
  t += "---|\n";
  std::size_t null_total = 0, null_flagged = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::vector<int> counts(names.size(), 0);
    int unexplained = 0, n = 0;
    std::array<int, 3> hit{0, 0, 0}, tot{0, 0, 0};
    for (const Draw& d : plan) {
      if (d.truth_effect != names[i]) continue;
      ++n;
      const auto j = static_cast<std::size_t>(std::find(names.begin(), names.end(), d.named) - names.begin());
      if (j < counts.size()) ++counts[j];
      if (d.verdict == "unexplained") ++unexplained;
      const int b = std::min(2, static_cast<int>(d.magnitude * 3));
      ++tot[static_cast<std::size_t>(b)];
      if (d.named == names[i]) ++hit[static_cast<std::size_t>(b)];
      if (names[i] == "none") {
        ++null_total;
        if (d.verdict != "none") ++null_flagged;
      }
    }
    if (n == 0) continue;
    t += fmt::format("| {}{} | ", i < names.size() - 1 ? fmt::format("{}. ", i + 1) : "", names[i]);
    for (int c : counts) t += fmt::format("{} | ", c ? std::to_string(c) : "·");
    t += fmt::format("{} | ", unexplained);
    if (names[i] == "none")
      t += fmt::format("false positives {}/{} |\n", null_flagged, null_total);
    else
      t += fmt::format("{}/{} ({}/{}, {}/{}, {}/{}) |\n", hit[0] + hit[1] + hit[2], n, hit[0], tot[0], hit[1], tot[1],
                       hit[2], tot[2]);
  }
  std::vector<double> secs;
  for (const Draw& d : plan) secs.push_back(d.seconds);
  std::sort(secs.begin(), secs.end());
  t += fmt::format("\n{} draws; time per draw (generate, process, fit, diagnose) median {:.1f} s, max {:.1f} s.\n",
                   plan.size(), secs[secs.size() / 2], secs.back());
  t += "\nMagnitude ranges (log-uniform; low / mid / high = thirds of the log range):";
  for (const armfit::EffectInfo& info : armfit::effect_catalogue()) {
    const armfit::EffectParameterInfo& r = info.params.at(0);
    t += fmt::format(" {} {:g}-{:g}{};", info.name, r.phys_low, r.phys_high, r.two_sided ? " (either sign)" : "");
  }
  t += "\n";
  fmt::print("\n{}", t);
  if (!o.table_file.empty()) armfit_cli::write_output("--table", [&] { armfit::write_file_atomically(o.table_file, t); });
}

}  // namespace armfit_bench
