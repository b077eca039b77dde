// Fuzz target: the recording readers (recordings/vicon_csv.hpp parse_vicon_csv,
// recordings/angle_csv.hpp parse_angle_csv) and, for what they accept, the processing of one
// trial (elbow angle, release, resampling, gaps: recordings/trial.hpp). An InputError is the
// expected outcome of bad input; anything else (a crash, a sanitizer report, another
// exception escaping) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/input_error.hpp"
#include "recordings/angle_csv.hpp"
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
  return 0;
}
