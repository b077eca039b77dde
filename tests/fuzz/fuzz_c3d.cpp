// Fuzz target: the C3D reader (recordings/c3d.hpp parse_c3d) and, for what it accepts, the
// writer (format_c3d) and a second read. An InputError is the expected outcome of bad input
// (std::invalid_argument from format_c3d for markers it cannot write: names with ':' or
// control characters, frames from 0, ...); anything else (a crash, a sanitizer report,
// another exception escaping, a broken invariant) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/input_error.hpp"
#include "recordings/c3d.hpp"

namespace {

bool is_gap(const armfit::Point3& p) { return std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2]); }

/// What the reader promises of what it returns.
void check(const armfit::C3dFile& c) {
  const armfit::MarkerData& m = c.points;
  if (!(m.rate_hz >= 1 && m.rate_hz <= 1e5)) std::abort();
  if (m.names.empty() || m.frame.empty()) std::abort();
  if (m.xyz.size() != m.names.size() || m.line.size() != m.frame.size()) std::abort();
  if (c.residual_m.size() != m.names.size() || c.descriptions.size() != m.names.size()) std::abort();
  if (m.frame[0] != c.first_frame) std::abort();
  for (std::size_t i = 1; i < m.frame.size(); ++i)
    if (m.frame[i] != m.frame[i - 1] + 1) std::abort();
  for (std::size_t k = 0; k < m.names.size(); ++k) {
    if (m.names[k].empty() || m.xyz[k].size() != m.frame.size() || c.residual_m[k].size() != m.frame.size()) std::abort();
    for (const armfit::Point3& p : m.xyz[k]) {
      if (is_gap(p)) continue;
      for (const double v : p)
        if (!(std::fabs(v) <= 100)) std::abort();
    }
  }
  const std::size_t channels = c.analog.samples.size();
  if (c.analog.names.size() != channels || c.analog.units.size() != channels) std::abort();
  for (const auto& s : c.analog.samples) {
    if (s.size() != c.analog.samples[0].size() || s.size() % m.frame.size() != 0) std::abort();
    for (const double v : s)
      if (!std::isfinite(v)) std::abort();
  }
  for (const auto& e : c.events)
    if (!std::isfinite(e.time_s)) std::abort();
  if (c.processor != "Intel" && c.processor != "DEC" && c.processor != "MIPS") std::abort();
  if (c.float_storage != (c.point_scale < 0)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  armfit::C3dFile c;
  try {
    c = armfit::parse_c3d(bytes, "fuzz.c3d");
  } catch (const armfit::InputError&) {
    return 0;
  }
  check(c);
  if (!armfit::looks_like_c3d(bytes)) std::abort();
  // Written again in the processor type it came in, and read back: the same markers.
  std::string again;
  armfit::C3dWriteOptions o;
  o.processor = c.processor;
  o.units = c.units;
  try {
    again = armfit::format_c3d(c.points, o);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const armfit::C3dFile d = armfit::parse_c3d(again, "again.c3d");  // an InputError here is a finding
  check(d);
  if (d.points.names != c.points.names || d.points.frame != c.points.frame) std::abort();
  for (std::size_t k = 0; k < c.points.names.size(); ++k) {
    for (std::size_t i = 0; i < c.points.frame.size(); ++i) {
      const armfit::Point3& p = c.points.xyz[k][i];
      const armfit::Point3& q = d.points.xyz[k][i];
      if (is_gap(p) != is_gap(q)) std::abort();
      if (is_gap(p)) continue;
      for (std::size_t a = 0; a < 3; ++a)
        if (!(std::fabs(p[a] - q[a]) <= 1e-6 * std::fabs(p[a]) + 1e-12)) std::abort();
    }
  }
  return 0;
}
