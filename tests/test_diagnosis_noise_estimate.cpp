// The diagnosis tests residuals against the trial-to-trial noise; a configuration with one
// trial has none. With one trial everywhere it must say it cannot judge (never "agrees within
// the trials' scatter"); with some configurations judged it must name the others.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "diagnose/diagnosis.hpp"
#include "report/diagnosis_report.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

namespace {

const armfit::PassiveParams<double> truth{0.3, 150, 1, 150, 1, 10, 0.5};

/// A configuration of subject P1 whose n trials are the simulation plus a deterministic
/// wiggle of 1 mrad (different per trial), on 0..1 s at 200 Hz.
armfit::FitTarget target(const armfit::Subject& s, armfit::Experiment e, double load, std::size_t n) {
  armfit::Simulator sim;
  armfit::FitTarget t;
  t.experiment = e;
  t.load_kg = load;
  t.theta0 = armfit::nominal_theta0(e, s.limits.theta_lim1) - 0.02;
  t.t = armfit::uniform_grid(1.0, 200);
  armfit::Trajectory tr;
  REQUIRE(sim.simulate(armfit::make_model(s, truth, e, load), t.theta0, t.t, tr).ok());
  t.mean.assign(t.t.size(), 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> th(t.t.size());
    for (std::size_t k = 0; k < th.size(); ++k)
      th[k] = tr.theta[k] + 1e-3 * std::sin(0.37 * static_cast<double>(k) * static_cast<double>(j + 1) + static_cast<double>(j));
    for (std::size_t k = 0; k < th.size(); ++k) t.mean[k] += th[k] / static_cast<double>(n);
    t.trials.push_back(th);
    t.trial_theta0.push_back(t.theta0);
  }
  t.n_trials = n;
  t.sd.assign(t.t.size(), 0.0);
  t.weight.assign(t.t.size(), 1.0 / static_cast<double>(t.t.size()));
  return t;
}

}  // namespace

TEST_CASE("diagnosis: one trial per configuration gives the verdict cannot_judge", "[diagnose]") {
  const armfit::Subject s = armfit_test::subject(1);
  armfit::DiagnosisInput in;
  in.subject = &s;
  in.fitted = {target(s, armfit::Experiment::flexion_horizontal, 0.0, 1),
               target(s, armfit::Experiment::extension_leaned, 0.0, 1)};
  in.params = truth;
  armfit::ThreadPool pool(1);
  const armfit::Diagnosis d = armfit::diagnose(in, pool, {});
  CHECK(d.verdict == armfit::Verdict::cannot_judge);
  CHECK(std::string(armfit::to_string(d.verdict)) == "cannot_judge");
  CHECK(d.mismatches.empty());
  CHECK(d.effects.empty());
  CHECK_FALSE(d.base_refitted);  // nothing to judge, so nothing refitted
  const std::vector<std::string> summary = armfit::diagnosis_summary(d);
  REQUIRE(summary.size() == 1);
  CHECK_THAT(summary[0], Catch::StartsWith("Cannot judge: no configuration has two or more usable trials "
                                             "(experiment 2 at 0 kg, experiment 3 at 0 kg)"));
  const std::string md = armfit::format_diagnosis_text(d, "P1");
  CHECK_THAT(md, Catch::Contains("**Verdict: cannot_judge** - no configuration has two or more trials"));
  CHECK_THAT(md, !Catch::Contains("within the trials' scatter"));
  // Untested configurations have no p-value (null), not p = 1.
  const auto j = armfit::diagnosis_json(d);
  CHECK(j["verdict"] == "cannot_judge");
  CHECK(j["configurations"][0]["p_value_before"].is_null());
}

TEST_CASE("diagnosis: configurations with a single trial are named as not judged", "[diagnose]") {
  const armfit::Subject s = armfit_test::subject(1);
  armfit::DiagnosisInput in;
  in.subject = &s;
  in.fitted = {target(s, armfit::Experiment::flexion_horizontal, 0.0, 4),
               target(s, armfit::Experiment::extension_leaned, 0.0, 1)};
  in.params = truth;
  armfit::ThreadPool pool(1);
  armfit::DiagnosisOptions o;
  o.max_effects = 0;  // only the location is under test here
  const armfit::Diagnosis d = armfit::diagnose(in, pool, o);
  CHECK(d.verdict != armfit::Verdict::cannot_judge);
  const std::vector<std::string> summary = armfit::diagnosis_summary(d);
  bool named = false;
  for (const std::string& line : summary)
    named = named || line == "Not judged: experiment 3 at 0 kg (fewer than two usable trials, so no noise estimate).";
  CHECK(named);
  // The steps' wall times: the base refit and the location were run, and their sum is
  // part of the whole diagnosis's time.
  double sum = 0;
  bool base = false, locate = false;
  for (const auto& [step, seconds] : d.step_seconds) {
    CHECK(seconds >= 0);
    sum += seconds;
    base = base || step == "base_refit";
    locate = locate || step == "locate";
  }
  CHECK(base);
  CHECK(locate);
  CHECK(d.base_refitted);
  CHECK(sum <= d.seconds);
  if (d.mismatches.empty()) {
    CHECK_THAT(summary[0], Catch::StartsWith("No missing physics found: the residuals of the 1 judged configuration are"));
    CHECK_THAT(armfit::format_diagnosis_text(d, "P1"),
               Catch::Contains("where it could be judged; 1 configuration with fewer than two trials could not be"));
  }
}
