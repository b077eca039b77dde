#include "recordings/session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "io/input_error.hpp"
#include "recordings/coverage.hpp"
#include "recordings/recording_file.hpp"

namespace armfit {

namespace {

ProcessedTrial left_out(const RecordingEntry& e, double window_s, std::string reason) {
  ProcessedTrial t;
  t.file = e.file_as_written;
  t.experiment = e.experiment;
  t.load_kg = e.load_kg;
  t.window_s = window_s;
  t.exclude = e.exclude;
  t.used = false;
  t.reason = std::move(reason);
  return t;
}

}  // namespace

std::optional<ElbowAngleSpec> subject_joint_centres(const LoadedSubject& subject,
                                                    std::vector<std::pair<std::string, FunctionalCentreFit>>* fits) {
  if (!subject.joint_centres.any()) return std::nullopt;
  ElbowAngleSpec s = journal_angle_spec(subject.markers);
  const std::pair<const char*, std::pair<const std::optional<JointCentreSpec>*, JointCentreSpec*>> centres[] = {
      {"shoulder", {&subject.joint_centres.shoulder, &s.shoulder}},
      {"elbow", {&subject.joint_centres.elbow, &s.elbow}},
      {"wrist", {&subject.joint_centres.wrist, &s.wrist}}};
  for (const auto& [name, slot] : centres) {
    if (!*slot.first) continue;
    JointCentreSpec spec = **slot.first;
    if (spec.kind == JointCentreSpec::Kind::functional && !spec.local) {
      const std::string field = fmt::format("joint_centres.{}", name);
      const RecordingFile cal = read_recording(spec.calibration_file);
      if (!cal.markers)
        throw InputError(spec.calibration_file, 0, field,
                         fmt::format("a calibration recording must hold marker trajectories, not an {}",
                                     to_string(cal.format)));
      const FunctionalCentreFit fit = estimate_functional_centre(*cal.markers, spec, field);
      spec = with_fit(spec, fit);
      if (fits) fits->emplace_back(name, fit);
    }
    *slot.second = spec;
  }
  return s;
}

RecordingsResult process_recordings(const LoadedSubject& subject, double window_s,
                                    const QualityOptions& quality) {
  const std::string subject_file = subject.file.string();
  if (subject.recordings.empty())
    throw InputError(subject_file, 0, "recordings", "no recordings listed: nothing to fit");
  std::vector<std::pair<std::string, FunctionalCentreFit>> fits;
  const std::optional<ElbowAngleSpec> centres = subject_joint_centres(subject, &fits);

  // Read and process every trial; a trial that cannot be read is kept aside with its reason.
  std::vector<ProcessedTrial> processed;
  std::vector<std::pair<std::size_t, ProcessedTrial>> unreadable;  // entry index, record
  std::vector<std::size_t> entry_of;                                // processed -> entry index
  // Frame rates and how many trials have each; rates within 1e-6 relative are one rate (an
  // angle file's rate is inferred from its times, which carry rounding).
  std::vector<std::pair<double, std::size_t>> rate_count;
  const auto same_rate = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(a, b); };
  for (std::size_t i = 0; i < subject.recordings.size(); ++i) {
    const RecordingEntry& e = subject.recordings[i];
    try {
      ProcessedTrial t;
      const RecordingFile f = read_recording(e.file, e.columns);
      if (f.angle)
        t = process_angle_recording(*f.angle, e, window_s);
      else if (centres)
        t = process_trial(*f.markers, subject.markers, *centres, e, window_s);
      else
        t = process_trial(*f.markers, subject.markers, e, window_s);
      t.file = e.file_as_written;
      t.format = to_string(f.format);
      const auto it = std::find_if(rate_count.begin(), rate_count.end(),
                                   [&](const auto& rc) { return same_rate(rc.first, t.rate_hz); });
      if (it == rate_count.end())
        rate_count.emplace_back(t.rate_hz, 1);
      else
        ++it->second;
      processed.push_back(std::move(t));
      entry_of.push_back(i);
    } catch (const InputError& err) {
      unreadable.emplace_back(i, left_out(e, window_s, fmt::format("cannot use: {}", err.what())));
    }
  }

  // Every trial must share one frame rate: the one most trials have. With no such rate (a
  // tie) the file order would decide which trials are used: that is for the user to say.
  if (!rate_count.empty()) {
    std::pair<double, std::size_t> common = rate_count.front();
    for (const auto& rc : rate_count)
      if (rc.second > common.second) common = rc;
    std::vector<std::string> tied;
    for (const auto& rc : rate_count) {
      if (rc.second != common.second) continue;
      std::vector<std::string> files;
      for (const ProcessedTrial& t : processed)
        if (same_rate(t.rate_hz, rc.first)) files.push_back(t.file);
      tied.push_back(fmt::format("{} Hz ({} trial{}: {})", rc.first, rc.second, rc.second == 1 ? "" : "s",
                                 fmt::join(files, ", ")));
    }
    if (tied.size() > 1)
      throw InputError(subject_file, 0, "recordings",
                       fmt::format("mixed frame rates and none is the majority: {}; every trial of a subject must "
                                   "have one rate (exclude one group, or resample it)",
                                   fmt::join(tied, " and ")));
    for (std::size_t k = processed.size(); k-- > 0;) {
      if (same_rate(processed[k].rate_hz, common.first)) continue;
      const RecordingEntry& e = subject.recordings[entry_of[k]];
      unreadable.emplace_back(entry_of[k],
                              left_out(e, window_s,
                                       fmt::format("frame rate {} Hz differs from the {} Hz of the "
                                                   "other trials",
                                                   processed[k].rate_hz, common.first)));
      processed.erase(processed.begin() + static_cast<long>(k));
      entry_of.erase(entry_of.begin() + static_cast<long>(k));
    }
  }

  apply_quality_control(processed, quality);

  // Back into the subject file's order.
  RecordingsResult r;
  std::vector<ProcessedTrial*> slot(subject.recordings.size(), nullptr);
  for (std::size_t k = 0; k < processed.size(); ++k) slot[entry_of[k]] = &processed[k];
  for (auto& [i, t] : unreadable) slot[i] = &t;
  for (ProcessedTrial* t : slot) r.trials.push_back(std::move(*t));

  r.functional_centres = std::move(fits);
  r.averages = average_configurations(r.trials);
  if (r.averages.empty()) {
    std::vector<std::size_t> all(r.trials.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    throw InputError(subject_file, 0, "recordings",
                     fmt::format("no usable trial in any experiment: {}:{}",
                                 all.size() == 1 ? std::string("the only trial listed was left out")
                                                 : fmt::format("all {} listed were left out", all.size()),
                                 list_left_out(subject, r, all)));
  }
  return r;
}

}  // namespace armfit
