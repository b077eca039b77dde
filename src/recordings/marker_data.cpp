#include "recordings/marker_data.hpp"

#include <cmath>
#include <unordered_set>

#include <fmt/format.h>

namespace armfit {

namespace {

constexpr double max_coordinate_m = 100;

/// Why a name (or, allow_empty, a prefix) cannot be written, or nullptr.
const char* bad_name(const std::string& s, bool allow_empty, std::string_view forbidden, std::size_t max_name,
                     std::string& why) {
  if (s.empty()) return allow_empty ? nullptr : "is empty";
  if (s.size() > max_name) {
    why = fmt::format("is longer than {} bytes", max_name);
    return why.c_str();
  }
  for (const char c : s) {
    if (forbidden.find(c) != std::string_view::npos) {
      why = "holds ";
      for (std::size_t i = 0; i < forbidden.size(); ++i)
        why += fmt::format("{}'{}'", i == 0 ? "" : i + 1 == forbidden.size() ? " or " : ", ", forbidden[i]);
      return why.c_str();
    }
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
  }
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  if (space(s.front()) || space(s.back())) return "starts or ends with a space";
  return nullptr;
}

}  // namespace

std::string unwritable_reason(const MarkerData& m, std::string_view forbidden, std::size_t max_name) {
  const std::size_t n = m.names.size(), frames = m.frame.size();
  if (n == 0) return "no markers";
  if (frames == 0) return "no frames";
  if (m.xyz.size() != n) return fmt::format("{} names but {} marker trajectories", n, m.xyz.size());
  std::string why;
  if (const char* w = bad_name(m.subject_prefix, true, forbidden, max_name, why))
    return fmt::format("subject prefix \"{}\" {}", m.subject_prefix, w);
  std::unordered_set<std::string_view> seen;
  for (std::size_t k = 0; k < n; ++k) {
    if (const char* w = bad_name(m.names[k], false, forbidden, max_name, why))
      return fmt::format("marker name \"{}\" {}", m.names[k], w);
    if (!seen.insert(m.names[k]).second) return fmt::format("marker name \"{}\" given twice", m.names[k]);
    if (m.xyz[k].size() != frames)
      return fmt::format("marker {} has {} points for {} frames", m.names[k], m.xyz[k].size(), frames);
  }
  for (std::size_t f = 1; f < frames; ++f)
    if (m.frame[f] <= m.frame[f - 1]) return fmt::format("frame {} after frame {}", m.frame[f], m.frame[f - 1]);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < n; ++k) {
      const Point3& p = m.xyz[k][f];
      const int nans = int(std::isnan(p[0])) + int(std::isnan(p[1])) + int(std::isnan(p[2]));
      if (nans == 3) continue;
      if (nans != 0) return fmt::format("marker {}, frame {}: only some coordinates are NaN", m.names[k], m.frame[f]);
      for (const double v : p)
        if (!(std::abs(v) <= max_coordinate_m))
          return fmt::format("marker {}, frame {}: coordinate {} m is not finite or beyond {} m", m.names[k], m.frame[f],
                             v, max_coordinate_m);
    }
  }
  return "";
}

}  // namespace armfit
