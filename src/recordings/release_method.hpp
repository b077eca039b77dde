// Which method finds a trial's release, as its subject-file entry says (io/recording_entry.hpp
// ReleaseSpec), and the release it gives on the trial's time base.
//
//   automatic  marker files: the trigger markers when the file has a column for one of them,
//              else the forearm's motion; angle recordings: the file's t = 0 when the file
//              marks it (the t,theta header, or samples before t = 0), else the motion
//   trigger    recordings/release.hpp detect_release (marker files only)
//   motion     detect_release_from_motion on the elbow angle trace
//   event      the first event of the file with the label (C3D), its time as recorded
//   analog     detect_release_in_analog on the named analog channel (C3D)
//   time       the subject file's time on the file's clock
//   file_zero  the angle file's own t = 0
//
// Time bases: a marker trial's trace runs t = (frame - frame[0]) / rate (elbow_angle.hpp);
// the file's clock has frame 1 at 0 s, so clock time c is trace time c - (frame[0] - 1) / rate.
// An angle recording's trace is its own clock.
#pragma once

#include <vector>

#include "../io/marker_names.hpp"
#include "../io/recording_entry.hpp"
#include "marker_data.hpp"
#include "release.hpp"

namespace armfit {

/// The release of a marker trial with elbow-angle trace (t, theta) on the trace's time base,
/// by `spec`. Not found: Release::found false with the reason (the trial is then left out by
/// quality control); a method the file cannot serve (an event or channel it does not have)
/// too, the reason naming what the file has.
Release find_marker_release(const MarkerData& data, const MarkerNameMap& names, const std::vector<double>& t,
                            const std::vector<double>& theta, const ReleaseSpec& spec);

/// The release of an angle recording (t on the file's clock) by `spec`; release_at_zero: the
/// file's format says t = 0 is the release (the t,theta header).
Release find_angle_release(const std::vector<double>& t, const std::vector<double>& theta, bool release_at_zero,
                           const ReleaseSpec& spec);

}  // namespace armfit
