// What the fit will actually see: which of the configurations the `fit:` section asks for
// (experiments x loads) keep a usable trial after quality control, and, when none does, why
// each of their trials was left out. A fitted experiment must never drop out of the fit
// silently.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "armfit/experiment.hpp"
#include "../io/subject_file.hpp"
#include "session.hpp"

namespace armfit {

/// One configuration the fit asks for and of which at least one trial is listed.
struct ConfigurationCoverage {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;        ///< [kg]
  std::size_t listed = 0;    ///< trials listed in the subject file
  std::size_t used = 0;      ///< of them, used after quality control
};

struct FitCoverage {
  /// In fit.experiments order, then fit.loads order.
  std::vector<ConfigurationCoverage> configurations;
  /// Experiments of fit.experiments with at least one used trial at a fitted load: what is
  /// fitted (result.json "fit"."fitted_experiments").
  std::vector<Experiment> fitted_experiments;
  /// One sentence per fitted experiment or configuration that drops out of the fit, e.g.
  /// "fit: experiment 3 is not fitted: at the fitted loads (0, 1, 2 kg) all 5 of its trials
  /// were left out (see recordings.json)", "fit: experiment 2 at 1 kg is not fitted: its only
  /// trial was left out (see recordings.json)", "... no recording of it ... is listed".
  std::vector<std::string> warnings;
};

/// "  recordings[3] (line 9, trials/x.csv): REASON" for every trial index in `which`, one per
/// line, each line preceded by a newline: the reasons of a message that lists them.
std::string list_left_out(const LoadedSubject& subject, const RecordingsResult& recordings,
                          const std::vector<std::size_t>& which);

/// The coverage of the subject's `fit:` section by its recordings. Throws InputError when no
/// fitted configuration keeps a usable trial: field "recordings" with each listed trial's
/// reason when trials of them were listed but all left out, field "fit" when none is listed.
FitCoverage fit_coverage(const LoadedSubject& subject, const RecordingsResult& recordings);

}  // namespace armfit
