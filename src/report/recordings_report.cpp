#include "report/recordings_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "report/trial_figures.hpp"

namespace armfit {

std::string configuration_stem(Experiment e, double load_kg) {
  return fmt::format("exp{}_{:g}kg", number(e), load_kg);
}

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string averages_csv(const ConfigurationAverage& a) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "t,theta_mean,theta_sd,n\n");
  for (std::size_t i = 0; i < a.t.size(); ++i)
    fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", a.t[i], a.mean[i], a.sd[i], a.n[i]);
  return fmt::to_string(out);
}

std::string file_label(const std::string& file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string::npos ? file : file.substr(slash + 1);
}

}  // namespace

void write_recordings_report(const std::filesystem::path& dir, const std::string& subject,
                             const RecordingsResult& r) {
  std::filesystem::create_directories(dir);
  nlohmann::json j;
  j["subject"] = subject;
  j["trials"] = nlohmann::json::array();
  for (const ProcessedTrial& t : r.trials) {
    j["trials"].push_back({{"file", t.file},
                           {"experiment", number(t.experiment)},
                           {"load_kg", t.load_kg},
                           {"used", t.used},
                           {"reason", t.reason},
                           {"release_found", t.release_found},
                           {"release_t", number_or_null(t.release_found ? t.t_release : NAN)},
                           {"release_clarity", number_or_null(t.release.clarity)},
                           {"release_method", t.release_found || !t.release.reason.empty()
                                                  ? nlohmann::json(to_string(t.release.method))
                                                  : nlohmann::json()},
                           {"release_source", t.release.source},
                           {"format", t.format},
                           {"theta0", number_or_null(t.theta0)},
                           {"rest_sd", number_or_null(t.rest_sd)},
                           {"swing_deficit", number_or_null(t.quality.swing_deficit)}});
  }
  j["functional_centres"] = nlohmann::json::array();
  for (const auto& [name, f] : r.functional_centres) {
    j["functional_centres"].push_back({{"centre", name},
                                       {"method", f.method},
                                       {"hinge", f.hinge},
                                       {"local_m", f.local},
                                       {"rms_m", f.rms_m},
                                       {"centre_se_m", f.centre_se_m},
                                       {"range_of_motion_rad", f.range_of_motion_rad},
                                       {"frames_used", f.frames_used},
                                       {"warnings", f.warnings}});
  }
  j["configs"] = nlohmann::json::array();
  for (const ConfigurationAverage& a : r.averages) {
    double mean_sd = 0;
    std::size_t n = 0;
    for (double s : a.sd)
      if (std::isfinite(s)) mean_sd += s, ++n;
    j["configs"].push_back({{"experiment", number(a.experiment)},
                            {"load_kg", a.load_kg},
                            {"n_trials", a.n_trials},
                            {"theta0_mean", a.theta0_mean},
                            {"theta0_sd", a.theta0_sd},
                            {"mean_trial_sd", n ? mean_sd / static_cast<double>(n) : 0.0},
                            {"csv", "measured_" + configuration_stem(a.experiment, a.load_kg) + ".csv"}});
  }
  write_file_atomically(dir / "recordings.json", j.dump(2) + "\n");

  for (const ConfigurationAverage& a : r.averages) {
    const std::string stem = configuration_stem(a.experiment, a.load_kg);
    write_file_atomically(dir / ("measured_" + stem + ".csv"), averages_csv(a));
    ConfigurationFigure fig;
    fig.t = a.t;
    fig.mean = a.mean;
    fig.sd = a.sd;
    std::size_t listed = 0;
    for (const ProcessedTrial& t : r.trials) {
      if (t.experiment != a.experiment || std::abs(t.load_kg - a.load_kg) > 1e-9) continue;
      ++listed;
      if (t.t.empty()) continue;  // unreadable: nothing to draw, its reason is in the JSON
      fig.trials.push_back({file_label(t.file), t.t, t.theta, t.used, t.reason});
    }
    fig.title = fmt::format("{}: experiment {}, {:g} kg: {} of {} trials used", subject,
                            number(a.experiment), a.load_kg, a.n_trials, listed);
    plot_configuration(fig, dir / ("recordings_" + stem + ".png"));
  }
}

}  // namespace armfit
