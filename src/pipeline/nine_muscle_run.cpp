#include "pipeline/nine_muscle_run.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/yaml_document.hpp"
#include "nine_muscle/inverse.hpp"
#include "nine_muscle/nine_fit.hpp"
#include "nine_muscle/nine_params_file.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/results_folder.hpp"
#include "pipeline/results_folder_name.hpp"
#include "report/fit_figures.hpp"
#include "report/fit_report.hpp"
#include "report/nine_muscle_figures.hpp"
#include "report/recordings_report.hpp"

namespace armfit {

namespace {

using json = nlohmann::json;
using namespace nine_muscle;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}


/// One group of configurations (fitted or held out) at the fitted parameters.
struct Group {
  std::vector<FitTarget> targets;
  std::vector<NineConfigurationFit> fits;
  double mae = std::nan("");
  bool held_out = false;
};

Group evaluate(NineObjective* objective, const GroupParams& g, bool held_out) {
  Group r;
  r.held_out = held_out;
  if (!objective) return r;
  r.targets = objective->targets();
  r.mae = objective->evaluate(g, r.fits);
  return r;
}

std::string fit_csv(const FitTarget& t, const NineConfigurationFit& f) {
  std::string out = "t,theta_mean,theta_sd,theta_sim\n";
  for (std::size_t k = 0; k < t.t.size(); ++k)
    out += fmt::format("{},{},{},{}\n", t.t[k], t.mean[k], t.sd[k], k < f.theta.size() ? f.theta[k] : std::nan(""));
  return out;
}

json configs_json(const Group& g) {
  json a = json::array();
  for (std::size_t i = 0; i < g.targets.size(); ++i) {
    const FitTarget& t = g.targets[i];
    const NineConfigurationFit& f = g.fits[i];
    a.push_back({{"experiment", number(t.experiment)},
                 {"load_kg", t.load_kg},
                 {"mae", f.mae},
                 {"n_trials", t.n_trials},
                 {"theta0", t.theta0},
                 {"simulation", f.ok ? "ok" : "failed: " + f.message},
                 {"csv", "fit_" + configuration_stem(t.experiment, t.load_kg) + ".csv"}});
  }
  return a;
}

json groups_json(const GroupParams& g) {
  json j = json::object();
  const auto v = g.as_array();
  for (std::size_t i = 0; i < v.size(); ++i) j[GroupParams::names[i]] = v[i];
  return j;
}

json passive_json(const NinePassiveParams& p, const MuscleData& d, const std::vector<bool>& flexor) {
  json m = json::object();
  for (std::size_t i = 0; i < d.muscles.size(); ++i)
    m[d.muscles[i].name] = {{"kappa", p.kappa[i]}, {"eta", p.eta[i]}, {"group", flexor[i] ? "flexor" : "extensor"}};
  return {{"b_arm", p.b_arm}, {"K_lig", p.K_lig}, {"w_lig", p.w_lig}, {"muscles", m}};
}

// (a) moment arms from path_state, 0-150 deg.
void draw_moment_arms(const std::filesystem::path& dir, const MuscleData& d, const std::vector<bool>& flexor,
                      const std::string& subject) {
  MomentArmFigure fig;
  fig.title = fmt::format("{}: moment arms of the nine muscles (straight-line paths of {})", subject,
                          std::filesystem::path(d.file).filename().string());
  for (int a = 0; a <= 150; ++a) fig.alpha_deg.push_back(a);
  for (std::size_t i = 0; i < d.muscles.size(); ++i) {
    fig.names.push_back(d.muscles[i].name);
    std::vector<double> r;
    for (double a : fig.alpha_deg) r.push_back(-1000.0 * path_state(d.muscles[i].path, d.axis, a * M_PI / 180).dl);
    fig.r_mm.push_back(r);
  }
  fig.flexor = flexor;
  plot_moment_arms(fig, dir / "moment_arms.png");
}

// Tendon force of each muscle at each output sample (zero while slack).
std::vector<std::vector<double>> tendon_forces(const NineMuscleModel& m, const std::vector<double>& l0,
                                               const SimulationResult& r) {
  std::vector<std::vector<double>> f(m.muscles.size(), std::vector<double>(r.y.size(), 0.0));
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    const std::vector<double>& y = r.y[k];
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      const PathState<double> ps = path_state(m.muscles[i].path, m.k, y[0]);
      const double f0 = tendon_force(m.muscles[i].chain, y.data() + 2 + chain_states * i, ps.l - l0[i], ps.dl * y[1]);
      const bool taut = k < r.taut.size() && i < r.taut[k].size() ? r.taut[k][i] != 0 : f0 > 0;
      f[i][k] = taut ? f0 : 0.0;
    }
  }
  return f;
}

// (b) tendon forces during one free fall.
void draw_tendon_forces(const std::filesystem::path& dir, const NineObjective& objective, const Group& fitted,
                        const Group& validation, const NinePassiveParams& p, const std::string& subject) {
  const Group* g = &fitted;
  std::size_t idx = 0;
  bool found = false;
  for (const Group* c : {&fitted, &validation})
    for (std::size_t i = 0; i < c->targets.size() && !found; ++i)
      if (c->targets[i].experiment == Experiment::flexion_horizontal && c->targets[i].load_kg == 0) {
        g = c, idx = i, found = true;
      }
  if (g->targets.empty() || !g->fits[idx].ok) return;
  const FitTarget& t = g->targets[idx];
  const NineMuscleModel m = make_nine_muscle_model(objective.data(), objective.subject(), t.experiment, t.load_kg, p);
  const Start st = relaxed_start(m, M_PI - t.theta0);
  TendonForceFigure fig;
  fig.title = fmt::format("{}: tendon forces of the fitted nine-muscle model, free fall of experiment {}, {:g} kg", subject,
                          number(t.experiment), t.load_kg);
  fig.t = t.t;
  fig.force_N = tendon_forces(m, st.l0, g->fits[idx].sim);
  for (const MuscleSpec& mu : m.muscles) fig.names.push_back(mu.name);
  fig.flexor = objective.flexors();
  for (double th : g->fits[idx].theta) fig.theta_deg.push_back(th * 180 / M_PI);
  plot_tendon_forces(fig, dir / "tendon_forces.png");
}

/// Delta M of a sampled journal angle theta (uniform grid), or empty when too short.
std::vector<double> delta_m(const NineMuscleModel& m, const std::vector<double>& l0, const std::vector<double>& t,
                            const std::vector<double>& theta) {
  InverseOptions opt;
  if (t.size() < static_cast<std::size_t>(2 * opt.half_width + 1)) return {};
  std::vector<double> alpha;
  for (double th : theta) {
    if (!std::isfinite(th)) return {};
    alpha.push_back(M_PI - th);
  }
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  return passive_moment_deviation(m, l0, alpha, dt, {}, opt).delta_M;
}

// (c) Delta M(t) of the recordings under the fitted passive model.
std::vector<MomentDeviationPanel> moment_deviations(const NineObjective& objective, const Group& fitted,
                                                    const Group& validation, const NinePassiveParams& p) {
  std::vector<MomentDeviationPanel> panels;
  for (const Group* g : {&fitted, &validation})
    for (std::size_t i = 0; i < g->targets.size(); ++i) {
      const FitTarget& t = g->targets[i];
      const NineMuscleModel m =
          make_nine_muscle_model(objective.data(), objective.subject(), t.experiment, t.load_kg, p);
      const Start st = relaxed_start(m, M_PI - t.theta0);
      MomentDeviationPanel panel;
      panel.experiment = number(t.experiment);
      panel.load_kg = t.load_kg;
      panel.held_out = g->held_out;
      panel.measured = delta_m(m, st.l0, t.t, t.mean);
      if (panel.measured.empty()) continue;
      panel.t = t.t;
      if (g->fits[i].ok) panel.simulated = delta_m(m, st.l0, t.t, g->fits[i].theta);
      panels.push_back(std::move(panel));
    }
  return panels;
}

void print_table(std::ostream& out, const std::string& subject, const Group& fitted, const Group& validation,
                 const NineFitResult& fit, unsigned threads) {
  fmt::print(out, "\n{} nine-muscle fit{}\n", subject, fit.interrupted ? " - INTERRUPTED, best reached so far" : "");
  const auto v = fit.params.as_array();
  for (std::size_t i = 0; i < v.size(); ++i)
    fmt::print(out, "  {:<22} {:>11.5g} {}\n", fmt::format("{} ({})", GroupParams::names[i], GroupParams::units[i]),
               v[i], i < 3 ? fmt::format("(factor {:.4g})", std::exp(v[i])) : "");
  for (const Group* g : {&fitted, &validation})
    for (std::size_t i = 0; i < g->targets.size(); ++i)
      fmt::print(out, "  exp {} {:>3g} kg{:<11} MAE {:.5f} rad{}\n", number(g->targets[i].experiment),
                 g->targets[i].load_kg, g->held_out ? " (held out)" : "", g->fits[i].mae,
                 g->fits[i].ok ? "" : "  (simulation failed)");
  fmt::print(out, "  {:<22} {:>11.5g}   ({} configurations)\n", "MAE (rad)", fitted.mae, fitted.targets.size());
  if (std::isfinite(validation.mae)) fmt::print(out, "  {:<22} {:>11.5g}\n", "validation MAE (rad)", validation.mae);
  fmt::print(out, "  {} objective evaluations, fit {:.2f} s on {} thread{}\n", fit.evaluations, fit.wall_s, threads,
             threads == 1 ? "" : "s");
}

}  // namespace

NineMuscleRunSummary run_nine_muscle_fit(const NineMuscleRunOptions& o) {
  const auto t_start = clock_type::now();
  std::ostream* log = o.progress;
  const SubjectInput input = read_subject_input(o.subject_file);
  const LoadedSubject& loaded = input.loaded;
  if (log)
    for (const auto& w : loaded.warnings) fmt::print(*log, "warning: {}\n", w);
  const std::string data_file = o.muscle_data.empty() ? default_muscle_data_path() : o.muscle_data.string();
  MuscleData data = read_muscle_data(data_file);

  NineMuscleRunSummary summary;
  summary.out_dir = o.out_dir;
  if (summary.out_dir.empty())
    summary.out_dir = std::filesystem::path("results") / (results_folder_name(loaded.subject.name) + "-nine-muscle");
  ResultsFolder folder(summary.out_dir);
  const Recordings recordings = recordings_from_files(loaded);
  TargetSet targets = make_target_set(recordings, loaded);
  staged(folder, [&] { write_recordings_report(folder.staging(), loaded.subject.name, recordings.result); });

  ThreadPool pool(o.threads);
  NineObjective objective(data, loaded.subject, std::move(targets.fitted), pool, {}, o.solver);
  std::optional<NineObjective> validation;
  if (!targets.validation.empty()) validation.emplace(data, loaded.subject, std::move(targets.validation), pool,
                                                      NinePassiveParams{}, o.solver);
  const std::string statement = fitted_fixed_statement(objective.data(), objective.flexors());
  if (log)
    fmt::print(*log, "{}: nine-muscle fit of {} configurations ({} held out) on {} thread{}\n  {}\n",
               loaded.subject.name, objective.targets().size(), validation ? validation->targets().size() : 0,
               pool.size(), pool.size() == 1 ? "" : "s", statement);

  NineFitOptions fo;
  fo.local.algorithm = loaded.fit.algorithm;
  fo.local.max_evaluations = o.max_evaluations;
  fo.local.ftol_rel = 1e-5;
  fo.local.xtol_rel = 1e-5;
  fo.max_restarts = o.max_restarts;
  auto last_print = clock_type::now();
  const NineFitProgress progress = [&](const std::string& run, std::size_t evals, double best) {
    if (!log || seconds_since(last_print) < 2.0) return;
    last_print = clock_type::now();
    fmt::print(*log, "  {:<10} {:>5} evaluations, best MAE {:.6g} rad\n", run, evals, best);
    log->flush();
  };
  const NineFitResult fit = fit_nine_muscle(objective, fo, o.stop, progress);
  const bool interrupted = fit.interrupted || (o.stop && o.stop->load());

  const Group fitted = evaluate(&objective, fit.params, false);
  const Group held = evaluate(validation ? &*validation : nullptr, fit.params, true);

  const std::filesystem::path dir = folder.staging();
  const std::string& subject = loaded.subject.name;
  staged(folder, [&] {
    std::string mae_csv = "experiment,load_kg,group,mae_rad,simulation\n";
    FitFigure fig;
    fig.title = fmt::format("{}: measured (mean +- SD) and the fitted nine-muscle model{}", subject,
                            interrupted ? " (interrupted)" : "");
    fig.label = "nine-muscle model (fitted)";
    for (const Group* g : {&fitted, &held})
      for (std::size_t i = 0; i < g->targets.size(); ++i) {
        const FitTarget& t = g->targets[i];
        const NineConfigurationFit& f = g->fits[i];
        write_file_atomically(dir / ("fit_" + configuration_stem(t.experiment, t.load_kg) + ".csv"), fit_csv(t, f));
        mae_csv += fmt::format("{},{},{},{},{}\n", number(t.experiment), t.load_kg, g->held_out ? "held_out" : "fitted",
                               f.mae, f.ok ? "ok" : "failed");
        FitPanel panel;
        panel.experiment = number(t.experiment);
        panel.load_kg = t.load_kg;
        panel.t = t.t;
        panel.mean = t.mean;
        panel.sd = t.sd;
        if (f.ok) panel.simulated = f.theta;
        panel.mae = f.mae;
        panel.held_out = g->held_out;
        fig.panels.push_back(std::move(panel));
      }
    write_file_atomically(dir / "mae.csv", mae_csv);
    plot_fit(fig, dir / "fit.png");
    draw_moment_arms(dir, objective.data(), objective.flexors(), subject);
    draw_tendon_forces(dir, objective, fitted, held, fit.passive, subject);
    const std::vector<MomentDeviationPanel> dm = moment_deviations(objective, fitted, held, fit.passive);
    if (!dm.empty())
      plot_moment_deviations(
          fmt::format("{}: Delta M(t) (eq. 11) of the recordings under the fitted passive nine-muscle model", subject),
          dm, dir / "moment_deviation.png");
    const bool stopped = interrupted || (o.stop && o.stop->load());
    write_file_atomically(
        dir / "params.yaml",
        format_nine_params_yaml(fit.passive, fit.params, objective.data(), objective.flexors(), subject, statement,
                                fmt::format("fitted by armfit{} to {}, overall MAE {:.6g} rad",
                                            stopped ? " (INTERRUPTED)" : "", o.subject_file.string(), fitted.mae)));
    json j;
    j["model"] = "nine-muscle";
    j["subject"] = subject;
    j["subject_file"] = o.subject_file.string();
    j["muscle_data"] = objective.data().file;
    j["interrupted"] = stopped;
    j["fitted_and_fixed"] = statement;
    j["params"] = groups_json(fit.params);
    j["passive"] = passive_json(fit.passive, objective.data(), objective.flexors());
    j["mae"] = {{"overall", fitted.mae}, {"configs", configs_json(fitted)}};
    j["validation"] = {{"window_s", loaded.fit.validation_window_s},
                       {"mae", std::isfinite(held.mae) ? json(held.mae) : json()},
                       {"configs", configs_json(held)}};
    json runs = json::array();
    for (const NineFitRun& r : fit.runs)
      runs.push_back({{"start", groups_json(r.start)},
                      {"params", groups_json(r.params)},
                      {"mae", r.mae},
                      {"evaluations", r.evaluations},
                      {"stop_reason", r.stop_reason}});
    j["runs"] = runs;
    j["fit"] = {{"algorithm", loaded.fit.algorithm == FitAlgorithm::subplex ? "subplex" : "nelder_mead"},
                {"window_s", loaded.fit.window_s},
                {"loads", loaded.fit.loads},
                {"max_evaluations_per_run", o.max_evaluations},
                {"rtol", o.solver.rtol},
                {"atol", o.solver.atol}};
    j["timing"] = {{"fit_wall_s", fit.wall_s},
                   {"total_wall_s", seconds_since(t_start)},
                   {"objective_evaluations", fit.evaluations},
                   {"simulations", objective.counters().simulations},
                   {"failed_simulations", objective.counters().failures},
                   {"threads", pool.size()}};
    j["versions"] = armfit_version();
    write_file_atomically(dir / "result.json", j.dump(2) + "\n");
  });
  const PublishedResults published = folder.publish(interrupted);
  summary.out_dir = published.folder;
  summary.beside_earlier = published.beside_earlier;
  summary.earlier = published.earlier;
  summary.interrupted = interrupted;
  summary.mae = fitted.mae;
  summary.fit_wall_s = fit.wall_s;
  if (log) {
    print_table(*log, subject, fitted, held, fit, pool.size());
    fmt::print(*log, "results in {}/\n", summary.out_dir.string());
  }
  return summary;
}

}  // namespace armfit
