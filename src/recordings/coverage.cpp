#include "recordings/coverage.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "recordings/quality.hpp"

namespace armfit {

namespace {

std::string experiments_text(const std::vector<Experiment>& es) {
  std::string s;
  for (std::size_t i = 0; i < es.size(); ++i) s += (i ? ", " : "") + std::to_string(number(es[i]));
  return s;
}

std::string loads_text(const std::vector<double>& loads) {
  std::string s;
  for (std::size_t i = 0; i < loads.size(); ++i) s += fmt::format("{}{:g}", i ? ", " : "", loads[i]);
  return s;
}

/// "its only trial was left out" / "all 5 of its trials were left out".
std::string all_left_out(std::size_t n) {
  return n == 1 ? std::string("its only trial was left out") : fmt::format("all {} of its trials were left out", n);
}

}  // namespace

std::string list_left_out(const LoadedSubject& subject, const RecordingsResult& recordings,
                          const std::vector<std::size_t>& which) {
  std::string out;
  for (std::size_t i : which) {
    const ProcessedTrial& t = recordings.trials[i];
    const int line = i < subject.recordings.size() ? subject.recordings[i].line : 0;
    out += fmt::format("\n  recordings[{}] ({}{}): {}", i + 1, line > 0 ? fmt::format("line {}, ", line) : "",
                       t.file, t.reason);
  }
  return out;
}

FitCoverage fit_coverage(const LoadedSubject& subject, const RecordingsResult& recordings) {
  const FitSettings& fs = subject.fit;
  FitCoverage c;
  std::vector<std::size_t> in_fit;  // trials of the fitted configurations
  for (Experiment e : fs.experiments) {
    std::size_t listed_e = 0, used_e = 0;
    for (double load : fs.loads) {
      ConfigurationCoverage cc;
      cc.experiment = e;
      cc.load_kg = load;
      for (std::size_t i = 0; i < recordings.trials.size(); ++i) {
        const ProcessedTrial& t = recordings.trials[i];
        // The tolerance of make_targets (fit/objective.cpp), which decides what is fitted.
        if (t.experiment != e || std::abs(t.load_kg - load) >= 1e-9) continue;
        ++cc.listed;
        cc.used += t.used;
        in_fit.push_back(i);
      }
      listed_e += cc.listed;
      used_e += cc.used;
      if (cc.listed > 0) c.configurations.push_back(cc);
    }
    if (used_e > 0) {
      c.fitted_experiments.push_back(e);
      for (const ConfigurationCoverage& cc : c.configurations)
        if (cc.experiment == e && cc.used == 0)
          c.warnings.push_back(fmt::format("fit: experiment {} at {:g} kg is not fitted: {} (see recordings.json)",
                                           number(e), cc.load_kg, all_left_out(cc.listed)));
    } else if (listed_e > 0) {
      c.warnings.push_back(fmt::format(
          "fit: experiment {} is not fitted: at the fitted loads ({} kg) {} (see recordings.json)", number(e),
          loads_text(fs.loads), all_left_out(listed_e)));
    } else {
      c.warnings.push_back(fmt::format(
          "fit: experiment {} is not fitted: no recording of it at the fitted loads ({} kg) is listed", number(e),
          loads_text(fs.loads)));
    }
  }
  if (!c.fitted_experiments.empty()) return c;

  const std::string what = fmt::format("the fitted configurations (fit.experiments {} at fit.loads {} kg)",
                                       experiments_text(fs.experiments), loads_text(fs.loads));
  if (in_fit.empty()) {
    std::vector<std::string> have;
    for (const ConfigurationAverage& a : recordings.averages)
      have.push_back(fmt::format("experiment {} at {:g} kg", number(a.experiment), a.load_kg));
    std::string usable;
    for (std::size_t i = 0; i < have.size(); ++i) usable += (i ? ", " : "") + have[i];
    throw InputError(subject.file.string(), 0, "fit",
                     fmt::format("no recording of {} is listed; the usable recordings are of {}: change "
                                 "fit.experiments or fit.loads, or list recordings of them",
                                 what, usable.empty() ? "no configuration" : usable));
  }
  std::sort(in_fit.begin(), in_fit.end());
  throw InputError(subject.file.string(), 0, "recordings",
                   fmt::format("no usable trial in {}: {}:{}", what,
                               in_fit.size() == 1 ? std::string("the only trial listed there was left out")
                                                  : fmt::format("all {} listed there were left out", in_fit.size()),
                               list_left_out(subject, recordings, in_fit)));
}

}  // namespace armfit
