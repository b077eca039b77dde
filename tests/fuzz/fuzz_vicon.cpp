// Fuzz target: the recording readers (recordings/vicon_csv.hpp parse_vicon_csv,
// recordings/angle_csv.hpp parse_angle_csv, recordings/trc.hpp parse_trc,
// recordings/opensim_storage.hpp parse_storage + storage_angle) and, for what they accept, the processing of one
// trial (elbow angle, release, resampling, gaps: recordings/trial.hpp). An InputError is the
// expected outcome of bad input; anything else (a crash, a sanitizer report, another
// exception escaping) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "io/input_error.hpp"
#include "recordings/angle_csv.hpp"
#include "recordings/opensim_storage.hpp"
#include "recordings/recording_file.hpp"
#include "recordings/trc.hpp"
#include "recordings/trial.hpp"
#include "recordings/vicon_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const armfit::MarkerData m = armfit::parse_vicon_csv(text, "fuzz.csv");
    // What the reader promises: one row per frame, frames strictly increasing, rate > 0.
    if (!(m.rate_hz > 0) || !std::isfinite(m.rate_hz)) std::abort();
    if (m.xyz.size() != m.names.size() || m.line.size() != m.frame.size()) std::abort();
    for (const auto& col : m.xyz)
      if (col.size() != m.frame.size()) std::abort();
    for (std::size_t i = 1; i < m.frame.size(); ++i)
      if (!(m.frame[i] > m.frame[i - 1])) std::abort();
    const armfit::ProcessedTrial t =
        armfit::process_trial(m, armfit::MarkerNameMap{}, armfit::Experiment::flexion_horizontal, 1.0, 0.5);
    (void)t;
  } catch (const armfit::InputError&) {
  }
  try {
    const armfit::AngleRecording a = armfit::parse_angle_csv(text, "fuzz.csv");
    if (a.t.size() != a.theta.size() || a.t.size() < 2) std::abort();
    const armfit::ProcessedTrial t = armfit::process_angle_trial(
        a.t, a.theta, armfit::Experiment::extension_leaned, 0.0, 0.5, a.rate_hz, a.file);
    (void)t;
  } catch (const armfit::InputError&) {
  }
  try {
    const armfit::MarkerData m = armfit::parse_trc(text, "fuzz.trc");
    // The same promises as the Vicon reader, and: what it read, format_trc writes (every
    // point all NaN or all within 100 m) and reads back to the same frames and names.
    if (!(m.rate_hz >= 1 && m.rate_hz <= 1e5) || m.names.empty() || m.frame.empty()) std::abort();
    if (m.xyz.size() != m.names.size() || m.line.size() != m.frame.size()) std::abort();
    for (const auto& col : m.xyz)
      if (col.size() != m.frame.size()) std::abort();
    for (std::size_t i = 1; i < m.frame.size(); ++i)
      if (!(m.frame[i] > m.frame[i - 1]) || !(m.line[i] > m.line[i - 1])) std::abort();
    std::string again;
    try {
      again = armfit::format_trc(m);
    } catch (const std::invalid_argument&) {
      // Names the TRC reader accepts but the writer refuses (a control character cannot
      // reach here: checked_text refuses them), e.g. an inner ':' is stripped: never.
      std::abort();
    }
    const armfit::MarkerData back = armfit::parse_trc(again, "again.trc");
    if (back.frame != m.frame || back.names != m.names || back.rate_hz != m.rate_hz) std::abort();
    const armfit::ProcessedTrial t =
        armfit::process_trial(m, armfit::MarkerNameMap{}, armfit::Experiment::flexion_horizontal, 1.0, 0.5);
    (void)t;
  } catch (const armfit::InputError&) {
  }
  try {
    const armfit::StorageTable s = armfit::parse_storage(text, "fuzz.sto");
    if (s.labels.empty() || s.columns.size() != s.labels.size() || s.line.empty()) std::abort();
    for (const auto& c : s.columns)
      if (c.size() != s.line.size()) std::abort();
    for (std::size_t i = 1; i < s.line.size(); ++i)
      if (!(s.columns[0][i] > s.columns[0][i - 1]) || !(s.line[i] > s.line[i - 1])) std::abort();
    for (const armfit::AngleUnit unit : {armfit::AngleUnit::from_file, armfit::AngleUnit::radians}) {
      try {
        const armfit::AngleRecording a = armfit::storage_angle(s, "", unit);
        if (a.t.size() != a.theta.size() || a.t.size() < 2 || a.line.size() != a.t.size()) std::abort();
        if (!(a.rate_hz >= 1 && a.rate_hz <= 1e5)) std::abort();
        for (const double th : a.theta)
          if (!(std::abs(th) <= 6.3)) std::abort();
      } catch (const armfit::InputError&) {
      }
    }
  } catch (const armfit::InputError&) {
  }
  // The dispatch by content (recordings/recording_file.hpp), and an angle recording's release
  // by each automatic rule.
  try {
    const armfit::RecordingFile f = armfit::parse_recording(text, "fuzz.dat");
    if (!f.markers == !f.angle) std::abort();  // exactly one of the two
    if (f.angle) {
      armfit::RecordingEntry e;
      e.experiment = armfit::Experiment::flexion_horizontal;
      (void)armfit::process_angle_recording(*f.angle, e, 0.5);
    }
  } catch (const armfit::InputError&) {
  }
  return 0;
}
