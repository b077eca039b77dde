#include "report/fit_report.hpp"

#include <Eigen/Core>
#include <fmt/format.h>
#include <nlopt.h>
#include <sundials/sundials_config.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "diagnose/diagnosis.hpp"
#include "io/atomic_file.hpp"
#include "recordings/opensim_storage.hpp"
#include "io/subject_file.hpp"
#include "report/diagnosis_figures.hpp"
#include "report/diagnosis_report.hpp"
#include "report/fit_figures.hpp"
#include "report/recordings_report.hpp"

#ifndef ARMFIT_VERSION
#define ARMFIT_VERSION "unknown"
#endif
#ifndef ARMFIT_YAML_CPP_VERSION
#define ARMFIT_YAML_CPP_VERSION "unknown"
#endif

namespace armfit {

namespace {

using json = nlohmann::json;

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(); }

json params_json(const PassiveParams<double>& p) {
  json j = json::object();
  const auto v = p.as_array();
  for (std::size_t i = 0; i < v.size(); ++i) j[std::string(PassiveParams<>::names[i])] = v[i];
  return j;
}

json configs_json(const ConfigurationResults& g) {
  json a = json::array();
  for (std::size_t i = 0; i < g.targets.size(); ++i) {
    const FitTarget& t = g.targets[i];
    const ConfigurationFit& f = g.fits[i];
    a.push_back({{"experiment", number(t.experiment)},
                 {"load_kg", t.load_kg},
                 {"mae", f.mae},
                 {"n_trials", t.n_trials},
                 {"theta0", t.theta0},
                 {"simulation", to_string(f.sim.status)},
                 {"csv", "fit_" + configuration_stem(t.experiment, t.load_kg) + ".csv"}});
  }
  return a;
}

json run_json(const LocalRunResult& r) {
  return {{"start", params_json(r.start)},   {"params", params_json(r.params)},
          {"mae", r.mae},                     {"evaluations", r.evaluations},
          {"stop_reason", r.stop_reason},     {"interrupted", r.interrupted}};
}

std::string fit_csv(const FitTarget& t, const ConfigurationFit& f) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "t,theta_mean,theta_sd,theta_sim\n");
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    const double sim = k < f.trajectory.theta.size() ? f.trajectory.theta[k] : std::nan("");
    fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", t.t[k], t.mean[k], t.sd[k], sim);
  }
  return fmt::to_string(out);
}

/// The fitted trajectory as an OpenSim storage: time, elbow_flex (simulated, rad), and the
/// measured mean and SD as extra columns; rows where any is not finite left out; "" if none.
std::string fit_sto(const FitTarget& t, const ConfigurationFit& f) {
  std::vector<std::vector<double>> c(4);
  for (std::size_t k = 0; k < t.t.size() && k < f.trajectory.theta.size(); ++k) {
    const double row[4] = {t.t[k], f.trajectory.theta[k], t.mean[k], t.sd[k]};
    if (!(std::isfinite(row[0]) && std::isfinite(row[1]) && std::isfinite(row[2]) && std::isfinite(row[3]))) continue;
    if (!c[0].empty() && !(row[0] > c[0].back())) continue;
    for (int j = 0; j < 4; ++j) c[static_cast<std::size_t>(j)].push_back(row[j]);
  }
  if (c[0].empty()) return "";
  return format_storage({"time", "elbow_flex", "measured_elbow_flex", "measured_elbow_flex_sd"}, c, "armfit fit", false);
}

/// Whether the diagnosis leaves a final model other than the fit's: terms were accepted.
bool has_final_model(const FitReport& r) { return r.diagnosis && !r.diagnosis->effects.empty(); }

std::string final_csv_name(const ConfigurationResidual& c) {
  return "final_" + configuration_stem(c.experiment, c.load_kg) + ".csv";
}

/// The final model's trajectory of one configuration beside the measured mean.
std::string final_csv(const ConfigurationResidual& c, const std::vector<double>& simulated) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "t,theta_mean,theta_final\n");
  for (std::size_t k = 0; k < c.t.size(); ++k) {
    const double sim = k < simulated.size() ? simulated[k] : std::nan("");
    fmt::format_to(std::back_inserter(out), "{},{},{}\n", c.t[k], c.measured[k], sim);
  }
  return fmt::to_string(out);
}

/// result.json's diagnosis.final_model: the file and, per configuration, the rest angle the
/// final trajectories start from (the mean of its trials', as the fit's) and their CSV.
json final_model_json(const FitReport& r) {
  if (!has_final_model(r)) return nullptr;
  const Diagnosis& d = *r.diagnosis;
  json configs = json::array();
  for (const ConfigurationResidual& c : d.residuals_after) {
    json theta0 = nullptr;
    if (r.recordings)
      for (const ConfigurationAverage& a : r.recordings->averages)
        if (a.experiment == c.experiment && a.load_kg == c.load_kg) theta0 = a.theta0_mean;
    configs.push_back({{"experiment", number(c.experiment)},
                       {"load_kg", c.load_kg},
                       {"held_out", c.held_out},
                       {"theta0", theta0},
                       {"csv", final_csv_name(c)}});
  }
  json terms = json::array();
  for (const AcceptedEffect& e : d.effects) terms.push_back(e.name);
  return {{"params", "params.final.yaml"}, {"terms", terms}, {"configs", configs}};
}

std::string unit_of(std::size_t i) { return std::string(passive_parameters[i].unit); }

}  // namespace

std::string sundials_build() { return fmt::format("SUNDIALS {} ({})", SUNDIALS_VERSION, ARMFIT_SUNDIALS_BUILD); }

std::string armfit_version() {
  int maj = 0, min = 0, bug = 0;
  nlopt_version(&maj, &min, &bug);
  return fmt::format("armfit {}; SUNDIALS {} ({}); NLopt {}.{}.{}; yaml-cpp {}; Eigen {}.{}.{}; fmt {}; "
                     "nlohmann_json {}.{}.{}",
                     ARMFIT_VERSION, SUNDIALS_VERSION, ARMFIT_SUNDIALS_BUILD, maj, min, bug, ARMFIT_YAML_CPP_VERSION,
                     EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, FMT_VERSION,
                     NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
}

std::string format_result_json(const FitReport& r) {
  json j;
  j["subject"] = r.subject;
  j["subject_file"] = r.subject_file;
  j["interrupted"] = r.outcome.interrupted;
  j["params"] = params_json(r.outcome.params);
  json unc = json::object();
  const auto p = r.outcome.params.as_array();
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Not estimated (an interrupted run, a report built without it): NaN, written as null.
    const double se = i < r.uncertainty.se.size() ? r.uncertainty.se[i] : std::nan("");
    unc[std::string(PassiveParams<>::names[i])] = {
        {"se", finite_or_null(se)},
        {"ci95", std::isfinite(se) ? json::array({p[i] - 1.96 * se, p[i] + 1.96 * se}) : json()},
        // NaN: not estimated (an interrupted run), so unknown, not "not determined"
        {"determined", std::isnan(se) || i >= r.uncertainty.determined.size() ? json()
                                                                              : json(r.uncertainty.determined[i])}};
  }
  j["uncertainty"] = {{"parameters", unc},
                      {"residual_sd", finite_or_null(r.uncertainty.residual_sd)},
                      {"lag1_correlation", finite_or_null(r.uncertainty.lag1_correlation)},
                      {"effective_sample_fraction", finite_or_null(r.uncertainty.effective_fraction)},
                      {"samples", r.uncertainty.samples},
                      {"method", "Gauss-Newton covariance with AR(1) correction for correlated samples"}};
  j["mae"] = {{"overall", r.fitted.mae}, {"configs", configs_json(r.fitted)}};
  j["validation"] = {{"window_s", r.settings.validation_window_s},
                     {"mae", finite_or_null(r.validation.mae)},
                     {"configs", configs_json(r.validation)}};
  json trials = json::array();
  if (r.recordings)
    for (const ProcessedTrial& t : r.recordings->trials)
      trials.push_back({{"file", t.file},
                        {"experiment", number(t.experiment)},
                        {"load_kg", t.load_kg},
                        {"used", t.used},
                        {"reason", t.reason}});
  j["trials"] = trials;
  json seeds = json::array();
  for (const SeedOutcome& s : r.outcome.seeds) {
    json sj = run_json(s.run);
    sj["name"] = s.seed.name;
    sj["local_minimum"] = s.local_minimum;
    seeds.push_back(sj);
  }
  j["seeds"] = seeds;
  json restarts = json::array();
  for (const LocalRunResult& rr : r.outcome.restarts) restarts.push_back(run_json(rr));
  j["restarts"] = restarts;
  j["journal_rule_restart"] = r.outcome.journal_rule_restart;
  j["fit"] = {{"experiments", json::array()},
              {"loads", r.settings.loads},
              {"window_s", r.settings.window_s},
              {"weight_by_spread", r.settings.weight_by_spread},
              {"algorithm", r.settings.algorithm == FitAlgorithm::subplex ? "subplex" : "nelder_mead"},
              {"muscle_torque_sign", std::string(to_string(r.sign))},
              {"rtol", r.solver.rtol},
              {"atol", r.solver.atol}};
  for (Experiment e : r.settings.experiments) j["fit"]["experiments"].push_back(number(e));
  // What was actually fitted: "experiments" is what the fit section asked for.
  if (r.coverage) {
    json fitted = json::array(), not_fitted = json::array();
    for (Experiment e : r.coverage->fitted_experiments) fitted.push_back(number(e));
    for (const ConfigurationCoverage& c : r.coverage->configurations)
      if (c.used == 0)
        not_fitted.push_back({{"experiment", number(c.experiment)}, {"load_kg", c.load_kg}, {"trials_listed", c.listed},
                              {"reason", "every listed trial was left out"}});
    for (Experiment e : r.settings.experiments)
      if (std::none_of(r.coverage->configurations.begin(), r.coverage->configurations.end(),
                       [&](const ConfigurationCoverage& c) { return c.experiment == e; }))
        not_fitted.push_back({{"experiment", number(e)}, {"load_kg", nullptr}, {"trials_listed", 0},
                              {"reason", "no recording listed at the fitted loads"}});
    j["fit"]["fitted_experiments"] = fitted;
    j["fit"]["not_fitted"] = not_fitted;
  }
  j["warnings"] = r.warnings;
  j["timing"] = {{"fit_wall_s", r.timing.wall_s},
                 {"total_wall_s", r.timing.total_s},
                 {"objective_evaluations", r.timing.evaluations},
                 {"simulations", r.timing.simulations},
                 {"failed_simulations", r.timing.failures},
                 {"threads", r.timing.threads}};
  j["versions"] = armfit_version();
  if (r.diagnosis) {
    json dj = diagnosis_json(*r.diagnosis);
    dj.erase("seconds");
    dj["final_model"] = final_model_json(r);
    j["timing"]["diagnosis_wall_s"] = finite_or_null(r.diagnosis->seconds);
    json steps = json::object();
    for (const auto& [name, seconds] : r.diagnosis->step_seconds) steps[name] = finite_or_null(seconds);
    j["timing"]["diagnosis_steps_s"] = steps;
    j["diagnosis"] = dj;
  } else {
    j["diagnosis"] = nullptr;
  }
  return j.dump(2) + "\n";
}

void write_fit_report(const std::filesystem::path& dir, FitReport& r, const std::atomic<bool>* stop) {
  std::filesystem::create_directories(dir);
  FitFigure fig;
  fig.title = fmt::format("{}: measured (mean +- SD) and simulated with the fitted parameters{}", r.subject,
                          r.outcome.interrupted ? " (interrupted)" : "");
  fig.label = "simulated (fitted)";
  for (const ConfigurationResults* g : {&r.fitted, &r.validation}) {
    for (std::size_t i = 0; i < g->targets.size(); ++i) {
      const FitTarget& t = g->targets[i];
      const ConfigurationFit& f = g->fits[i];
      write_file_atomically(dir / ("fit_" + configuration_stem(t.experiment, t.load_kg) + ".csv"), fit_csv(t, f));
      if (const std::string sto = fit_sto(t, f); !sto.empty())
        write_file_atomically(dir / ("fit_" + configuration_stem(t.experiment, t.load_kg) + ".sto"), sto);
      FitPanel panel;
      panel.experiment = number(t.experiment);
      panel.load_kg = t.load_kg;
      panel.t = t.t;
      panel.mean = t.mean;
      panel.sd = t.sd;
      panel.simulated = f.trajectory.theta;
      if (panel.simulated.size() != panel.t.size()) panel.simulated.clear();
      panel.mae = f.mae;
      panel.held_out = g == &r.validation;
      fig.panels.push_back(std::move(panel));
    }
  }
  plot_fit(fig, dir / "fit.png");
  if (!r.surfaces.empty()) {
    std::vector<MaeSurface> surfaces;
    const auto p = r.outcome.params.as_array();
    for (const MaeGrid& g : r.surfaces) {
      MaeSurface s;
      s.x_name = fmt::format("{} [{}]", PassiveParams<>::names[g.x_param], unit_of(g.x_param));
      s.y_name = fmt::format("{} [{}]", PassiveParams<>::names[g.y_param], unit_of(g.y_param));
      s.xs = g.xs;
      s.ys = g.ys;
      s.values = g.values;
      s.x_opt = p[g.x_param];
      s.y_opt = p[g.y_param];
      s.mae_opt = r.fitted.mae;
      surfaces.push_back(std::move(s));
    }
    plot_mae_surfaces(fmt::format("{}: MAE over pairs of parameters, the others at the optimum", r.subject),
                      surfaces, dir / "mae_surfaces.png");
  }
  if (r.diagnosis) {
    write_file_atomically(dir / "diagnosis.md", format_diagnosis_text(*r.diagnosis, r.subject));
    write_diagnosis_figures(dir, *r.diagnosis, r.subject);
  }
  if (has_final_model(r)) {
    const Diagnosis& d = *r.diagnosis;
    for (std::size_t k = 0; k < d.residuals_after.size(); ++k)
      write_file_atomically(dir / final_csv_name(d.residuals_after[k]),
                            final_csv(d.residuals_after[k], k < d.simulated_after.size() ? d.simulated_after[k]
                                                                                         : std::vector<double>{}));
  }
  if (stop && stop->load()) r.outcome.interrupted = true;
  write_file_atomically(dir / "params.yaml",
                        format_params_yaml(r.outcome.params, r.subject,
                                           fmt::format("fitted by armfit{} to {}, overall MAE {:.6g} rad",
                                                       r.outcome.interrupted ? " (INTERRUPTED)" : "",
                                                       r.subject_file, r.fitted.mae)));
  if (has_final_model(r)) {
    std::string terms;
    for (const AcceptedEffect& e : r.diagnosis->effects) terms += (terms.empty() ? "" : ", ") + e.name;
    ModelParams m;
    m.passive = r.diagnosis->passive_after;
    m.effects = r.diagnosis->effects_after;
    write_file_atomically(dir / "params.final.yaml",
                          format_model_params_yaml(
                              m, r.subject,
                              fmt::format("final model of armfit's diagnosis{} of {}: the fit with {}, MAE {:.6g} rad",
                                          r.outcome.interrupted ? " (INTERRUPTED)" : "", r.subject_file, terms,
                                          r.diagnosis->effects.back().mae_after)));
  }
  write_file_atomically(dir / "result.json", format_result_json(r));
}

}  // namespace armfit
