#include "recordings/release_method.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace armfit {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

Release given(ReleaseMethod m, double t, std::string source) {
  Release r;
  r.found = std::isfinite(t);
  r.method = m;
  r.t = t;
  r.clarity = nan_v;  // not measured: the release is given
  r.source = std::move(source);
  if (!r.found) r.reason = "release time not finite";
  return r;
}

/// The index of the last sample at or before t (0 when none).
std::size_t frame_before(const std::vector<double>& ts, double t) {
  std::size_t k = 0;
  while (k + 1 < ts.size() && ts[k + 1] <= t) ++k;
  return k;
}

Release not_found(ReleaseMethod m, std::string reason) {
  Release r;
  r.method = m;
  r.reason = std::move(reason);
  return r;
}

std::string list_or_none(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 12; ++i) s += (i ? ", " : "") + v[i];
  if (v.size() > 12) s += fmt::format(" and {} more", v.size() - 12);
  return s;
}

}  // namespace

Release find_marker_release(const MarkerData& data, const MarkerNameMap& names, const std::vector<double>& t,
                            const std::vector<double>& theta, const ReleaseSpec& spec) {
  const double offset = data.frames() ? static_cast<double>(data.frame[0] - 1) / data.rate_hz : 0.0;
  Release r;
  switch (spec.method) {
    case ReleaseMethod::automatic: {
      const bool has_trigger = data.find(names.in_file("TrigA")) || data.find(names.in_file("TrigB"));
      if (has_trigger) {
        ReleaseSpec trigger;
        trigger.method = ReleaseMethod::trigger;
        return find_marker_release(data, names, t, theta, trigger);
      }
      r = detect_release_from_motion(t, theta);
      if (!r.found) r.reason += " (no trigger markers in the file, so the release was looked for in the forearm's motion)";
      break;
    }
    case ReleaseMethod::trigger: r = detect_release(data, names); break;
    case ReleaseMethod::motion: r = detect_release_from_motion(t, theta); break;
    case ReleaseMethod::file_zero:
      return not_found(spec.method, "a marker recording has no time zero of its own; use release: {time: SECONDS}");
    case ReleaseMethod::time:
      r = given(spec.method, spec.time_s - offset, fmt::format("subject file, {:g} s on the file's clock", spec.time_s));
      break;
    case ReleaseMethod::event: {
      std::vector<std::string> labels;
      for (const FileEvent& e : data.events) {
        if (spec.event.empty() || e.label == spec.event) {
          r = given(spec.method, e.time_s - offset, fmt::format("event {} at {:g} s", e.label, e.time_s));
          break;
        }
        labels.push_back(e.label);
      }
      if (r.found) break;
      return not_found(spec.method, data.events.empty()
                                        ? std::string("the file has no events (only C3D files carry them)")
                                        : fmt::format("no event {} in the file (events: {})", spec.event,
                                                      list_or_none(labels)));
    }
    case ReleaseMethod::analog: {
      std::vector<std::string> channels;
      for (const AnalogChannel& c : data.analog) {
        if (c.name != spec.channel) {
          channels.push_back(c.name);
          continue;
        }
        std::vector<double> ct(c.v.size());
        for (std::size_t k = 0; k < ct.size(); ++k) ct[k] = c.t0_s - offset + static_cast<double>(k) / c.rate_hz;
        r = detect_release_in_analog(ct, c.v, spec.threshold, c.name);
        if (!r.found) return r;
        r.frame = frame_before(t, r.t);
        return r;
      }
      return not_found(spec.method, data.analog.empty()
                                        ? std::string("the file has no analog channels (only C3D files carry them)")
                                        : fmt::format("no analog channel {} in the file (channels: {})", spec.channel,
                                                      list_or_none(channels)));
    }
  }
  if (r.found && spec.method != ReleaseMethod::trigger && spec.method != ReleaseMethod::motion &&
      spec.method != ReleaseMethod::automatic)
    r.frame = frame_before(t, r.t);
  return r;
}

Release find_angle_release(const std::vector<double>& t, const std::vector<double>& theta, bool release_at_zero,
                           const ReleaseSpec& spec) {
  switch (spec.method) {
    case ReleaseMethod::automatic:
      if (release_at_zero || (!t.empty() && t.front() < 0)) {
        Release r = given(ReleaseMethod::file_zero, 0.0,
                          release_at_zero ? "the file's t = 0 (t,theta header)" : "the file's t = 0 (samples before it)");
        r.frame = frame_before(t, 0.0);
        return r;
      }
      {
        Release r = detect_release_from_motion(t, theta);
        if (!r.found)
          r.reason += " (the file's time starts at or after 0, so the release was looked for in the forearm's motion)";
        return r;
      }
    case ReleaseMethod::file_zero: {
      Release r = given(spec.method, 0.0, "the file's t = 0");
      r.frame = frame_before(t, 0.0);
      return r;
    }
    case ReleaseMethod::motion: return detect_release_from_motion(t, theta);
    case ReleaseMethod::time: {
      Release r = given(spec.method, spec.time_s, fmt::format("subject file, {:g} s on the file's clock", spec.time_s));
      r.frame = frame_before(t, r.t);
      return r;
    }
    case ReleaseMethod::trigger:
      return not_found(spec.method, "an angle recording has no trigger markers; use release: motion or {time: SECONDS}");
    case ReleaseMethod::event:
      return not_found(spec.method, "an angle recording has no events (only C3D files carry them)");
    case ReleaseMethod::analog:
      return not_found(spec.method, "an angle recording has no analog channels (only C3D files carry them)");
  }
  return not_found(spec.method, "unknown release method");
}

}  // namespace armfit
