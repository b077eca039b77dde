// All recordings of one subject, from the files its subject file lists to the averaged
// trajectory per configuration (journal sec. 4.5 and 5): read, process, check, average.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../io/subject_file.hpp"
#include "averaging.hpp"
#include "joint_centres.hpp"
#include "quality.hpp"
#include "trial.hpp"

namespace armfit {

struct RecordingsResult {
  /// One per entry of the subject file, in its order. A file that cannot be read, lacks a
  /// marker or has another frame rate than the others is kept here, left out, with the reason.
  std::vector<ProcessedTrial> trials;
  std::vector<ConfigurationAverage> averages;  ///< per (experiment, load) with a used trial
  /// The functional joint centres estimated from calibration recordings (joint_centres:),
  /// by centre name ("elbow"), in shoulder, elbow, wrist order.
  std::vector<std::pair<std::string, FunctionalCentreFit>> functional_centres;
};

/// The shoulder, elbow and wrist centres the subject's marker trials use: the subject file's
/// joint_centres (each functional one estimated from its calibration recording, read in any
/// recording format), the journal's (through markers:) for a centre not given. Nothing when
/// the subject file has no joint_centres (the journal's eqs. 13-15 path). Throws InputError
/// (the calibration file, field joint_centres.CENTRE) when a calibration cannot be read, holds
/// no markers or does not determine the centre.
std::optional<ElbowAngleSpec> subject_joint_centres(
    const LoadedSubject& subject, std::vector<std::pair<std::string, FunctionalCentreFit>>* fits = nullptr);

/// Reads every listed recording (any format of recordings/recording_file.hpp, told apart by
/// its content), processes it (recordings/trial.hpp), applies the quality control and
/// the subject file's overrides, and averages per configuration. Throws InputError when
/// nothing sensible can follow: no recordings listed, or no usable trial in any experiment
/// (the message then lists every trial with its reason, one per line).
RecordingsResult process_recordings(const LoadedSubject& subject, double window_s,
                                    const QualityOptions& quality = {});

}  // namespace armfit
