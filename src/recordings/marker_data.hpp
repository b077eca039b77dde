// Marker trajectories of one motion-capture trial, as read from (or written to) a Vicon
// Nexus CSV export.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace armfit {

/// A 3-D marker position in the lab frame [m]. A gap (marker not seen) is all NaN.
using Point3 = std::array<double, 3>;

/// The markers of one trial, each sampled at every frame.
struct MarkerData {
  std::string file;                       ///< where it came from, for messages
  double rate_hz = 0;                     ///< frame rate [Hz], > 0
  std::string subject_prefix;             ///< "P1" of "P1:ShoTop"; empty when the file has none
  std::vector<std::string> names;         ///< marker names without prefix, in file order
  std::vector<long> frame;                ///< frame numbers, strictly increasing
  std::vector<int> line;                  ///< 1-based file line of each frame (0 if generated)
  std::vector<std::vector<Point3>> xyz;   ///< xyz[marker][frame] [m]; NaN where a gap

  std::size_t frames() const { return frame.size(); }
  /// Index of a marker by name (without prefix), or nothing.
  std::optional<std::size_t> find(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    return std::nullopt;
  }
};

}  // namespace armfit
