#include "recordings/trial.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "recordings/joint_centres.hpp"
#include "recordings/median.hpp"
#include "recordings/release_method.hpp"

namespace armfit {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

/// Slope at the middle knot of the parabola through three knots.
double slope_mid(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double h0 = x1 - x0, h1 = x2 - x1;
  return (h1 * h1 * (y1 - y0) + h0 * h0 * (y2 - y1)) / (h0 * h1 * (h0 + h1));
}

/// Slope at the first knot of the parabola through three knots.
double slope_first(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double h0 = x1 - x0, h1 = x2 - x1;
  const double d0 = (y1 - y0) / h0, d1 = (y2 - y1) / h1;
  return d0 - h0 * (d1 - d0) / (h0 + h1);
}

constexpr double max_grid_samples = 1e8;

/// Everything after the angle trace and the release time: theta0, resampling, gaps, swing.
/// missing(k) lists the markers missing at sample k (only called where theta is NaN).
template <typename Missing>
void finish_trial(ProcessedTrial& p, const std::vector<double>& tt, const std::vector<double>& th,
                  const std::vector<long>& frames, double tr, Missing missing) {
  const std::size_t n = tt.size();
  const double dt = 1.0 / p.rate_hz;
  const double eps = 1e-9 * dt;

  // theta0: median of the rest samples in [tr - rest_window_s, tr].
  std::vector<double> rest;
  for (std::size_t k = 0; k < n; ++k)
    if (tt[k] >= tr - rest_window_s - eps && tt[k] <= tr + eps && std::isfinite(th[k]))
      rest.push_back(th[k]);
  p.rest_samples = rest.size();
  if (!rest.empty()) {
    p.theta0 = median_of(rest);
    double m = 0;
    for (double v : rest) m += v;
    m /= static_cast<double>(rest.size());
    double s = 0;
    for (double v : rest) s += (v - m) * (v - m);
    p.rest_sd = rest.size() > 1 ? std::sqrt(s / static_cast<double>(rest.size() - 1)) : 0.0;
  } else {
    for (std::size_t k = 0; k < n; ++k)
      if (tt[k] > tr && std::isfinite(th[k])) {
        p.theta0 = th[k];
        break;
      }
    p.rest_sd = nan_v;
  }

  // Knots: (0, theta0) with slope 0, then the samples after the release. A sample closer
  // than 0.2 frame to the release is dropped: it equals theta0 to within noise, and a knot
  // that close would amplify its noise into the slopes.
  std::vector<double> kx{0.0}, ky{p.theta0};
  for (std::size_t k = 0; k < n; ++k) {
    const double s = tt[k] - tr;
    if (s > 0.2 * dt && std::isfinite(th[k])) {
      kx.push_back(s);
      ky.push_back(th[k]);
    }
  }
  // The readers bound the rate; a caller's own rate or window could still ask for a grid
  // beyond memory (or beyond long).
  if (!(p.window_s * p.rate_hz >= 0 && p.window_s * p.rate_hz <= max_grid_samples)) {
    throw InputError(p.file, 0, "rate",
                     fmt::format("a {:.9g}-s window at {:.9g} Hz is more than {:.0f} samples", p.window_s, p.rate_hz,
                                 max_grid_samples));
  }
  const long K = std::lround(p.window_s * p.rate_hz);
  p.t.resize(static_cast<std::size_t>(K + 1));
  for (long k = 0; k <= K; ++k) p.t[static_cast<std::size_t>(k)] = static_cast<double>(k) / p.rate_hz;
  if (std::isfinite(p.theta0)) {
    p.theta = cubic_resample(kx, ky, p.t, 0.0);
    p.theta[0] = p.theta0;
  } else {
    p.theta.assign(p.t.size(), nan_v);
  }
  p.recorded_after_release_s = n ? tt[n - 1] - tr : 0.0;
  p.window_complete = p.recorded_after_release_s >= p.t.back() - eps;
  p.recorded_before_release_s = n ? tr - tt[0] : 0.0;
  p.rest_complete = n && tt[0] <= tr - rest_window_s + eps;

  // Gaps inside [tr - rest_window_s, tr + window], the window closed by the first frame at
  // or after tr + window (the end of the last interpolation interval).
  std::size_t k_end = 0;
  while (k_end + 1 < n && tt[k_end] < tr + p.t.back() - eps) ++k_end;

  // Frame numbers without a row, from the last frame at or before the window's start (so a
  // hole across the start counts) to its end.
  std::size_t k_start = 0;
  while (k_start + 1 < n && tt[k_start + 1] <= tr - rest_window_s + eps) ++k_start;
  for (std::size_t k = k_start + 1; k < n && k <= k_end; ++k)
    if (frames[k] > frames[k - 1] + 1) p.missing_frames.emplace_back(frames[k - 1] + 1, frames[k] - 1);
  std::map<std::string, std::vector<long>> by_marker;
  std::vector<std::string> order;
  for (std::size_t k = 0; k < n && k <= k_end; ++k) {
    if (tt[k] < tr - rest_window_s - eps) continue;
    if (std::isfinite(th[k])) continue;
    p.gap_frames.push_back(frames[k]);
    for (const std::string& m : missing(k)) {
      if (!by_marker.count(m)) order.push_back(m);
      by_marker[m].push_back(frames[k]);
    }
  }
  p.gap_in_window = !p.gap_frames.empty();
  for (const std::string& m : order) {
    const std::vector<long>& f = by_marker[m];
    std::size_t i = 0;
    while (i < f.size()) {
      std::size_t j = i;
      while (j + 1 < f.size() && f[j + 1] == f[j] + 1) ++j;
      p.gaps.push_back({m, f[i], f[j]});
      i = j + 1;
    }
  }

  p.swing = initial_swing(p.t, p.theta, p.theta0);
}

}  // namespace

const char* to_string(QualityCheck c) {
  switch (c) {
    case QualityCheck::pending: return "pending";
    case QualityCheck::ok: return "ok";
    case QualityCheck::not_checked: return "not_checked";
    case QualityCheck::no_release: return "no_release";
    case QualityCheck::incomplete_rest: return "incomplete_rest";
    case QualityCheck::incomplete_window: return "incomplete_window";
    case QualityCheck::missing_frames: return "missing_frames";
    case QualityCheck::gap_in_window: return "gap_in_window";
    case QualityCheck::not_relaxed: return "not_relaxed";
  }
  return "?";
}

InitialSwing initial_swing(const std::vector<double>& t, const std::vector<double>& theta,
                           double theta0, double window_s) {
  InitialSwing s;
  s.window_s = window_s;
  const std::size_t n = std::min(t.size(), theta.size());
  double sum = 0, peak = 0;
  bool finite = std::isfinite(theta0);
  for (std::size_t k = 0; k < n; ++k) {
    if (t[k] <= 0 || t[k] > window_s * (1 + 1e-12)) continue;
    if (!std::isfinite(theta[k])) finite = false;
    sum += std::fabs(theta[k] - theta0);
    peak = std::max(peak, std::fabs(theta[k] - theta0));
    ++s.samples;
  }
  const bool covered = n > 0 && t[n - 1] >= window_s * (1 - 1e-12);
  s.valid = finite && covered && s.samples > 0;
  s.mean_excursion = s.valid ? sum / static_cast<double>(s.samples) : nan_v;
  s.peak_excursion = s.valid ? peak : nan_v;
  const double deg20 = 20.0 * M_PI / 180.0;
  for (std::size_t k = 1; k < n && std::isfinite(theta0); ++k) {
    const double a = std::fabs(theta[k - 1] - theta0), b = std::fabs(theta[k] - theta0);
    if (!std::isfinite(a) || !std::isfinite(b)) break;
    if (b >= deg20) {
      s.time_to_20deg = t[k - 1] + (deg20 - a) / (b - a) * (t[k] - t[k - 1]);
      break;
    }
  }
  return s;
}

std::string describe_gaps(const std::vector<MarkerGap>& gaps) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> runs;
  for (const MarkerGap& g : gaps) {
    if (!runs.count(g.marker)) order.push_back(g.marker);
    runs[g.marker].push_back(g.first_frame == g.last_frame
                                 ? fmt::format("{}", g.first_frame)
                                 : fmt::format("{}-{}", g.first_frame, g.last_frame));
  }
  std::string out;
  for (const std::string& m : order) {
    const std::vector<std::string>& r = runs[m];
    const bool single = r.size() == 1 && r[0].find('-') == std::string::npos;
    std::string list;
    const std::size_t shown = std::min<std::size_t>(r.size(), 4);
    for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + r[i];
    if (r.size() > shown) list += fmt::format(" and {} more runs", r.size() - shown);
    out += (out.empty() ? "" : "; ") + m + (single ? " in frame " : " in frames ") + list;
  }
  return out;
}

std::string describe_frame_runs(const std::vector<std::pair<long, long>>& runs) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(runs.size(), 4);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto [a, b] = runs[i];
    out += (i ? ", " : "") + (a == b ? fmt::format("frame {}", a) : fmt::format("frames {}-{}", a, b));
  }
  if (runs.size() > shown) out += fmt::format(" and {} more runs", runs.size() - shown);
  return out;
}

ProcessedTrial process_trial(const MarkerData& data, const MarkerNameMap& names,
                             Experiment experiment, double load_kg, double window_s, const ReleaseSpec& release) {
  ProcessedTrial p;
  p.file = data.file;
  p.experiment = experiment;
  p.load_kg = load_kg;
  p.rate_hz = data.rate_hz;
  p.window_s = window_s;
  const auto cols = angle_marker_columns(data, names);  // throws InputError first
  p.angle = elbow_angle_trace(data, names);
  p.release = find_marker_release(data, names, p.angle.t, p.angle.theta, release);
  p.release_found = p.release.found;
  if (!p.release_found) return p;
  p.t_release = p.release.t;
  finish_trial(p, p.angle.t, p.angle.theta, p.angle.frame, p.t_release, [&](std::size_t k) {
    std::vector<std::string> m;
    for (std::size_t i = 0; i < 7; ++i) {
      const Point3& x = data.xyz[cols[i]][k];
      if (std::isnan(x[0]) || std::isnan(x[1]) || std::isnan(x[2]))
        m.push_back(angle_marker_names()[i]);
    }
    return m;
  });
  return p;
}

ProcessedTrial process_trial(const MarkerData& data, const MarkerNameMap& names, const ElbowAngleSpec& centres,
                             const RecordingEntry& entry, double window_s) {
  ProcessedTrial p;
  p.file = entry.file_as_written.empty() ? data.file : entry.file_as_written;
  p.experiment = entry.experiment;
  p.load_kg = entry.load_kg;
  p.rate_hz = data.rate_hz;
  p.window_s = window_s;
  p.exclude = entry.exclude;
  // The markers each centre reads, by file name (a functional centre: its reference markers).
  std::vector<std::string> used;
  for (const JointCentreSpec* c : {&centres.shoulder, &centres.elbow, &centres.wrist})
    for (const std::string& m : c->kind == JointCentreSpec::Kind::functional ? c->reference : c->markers)
      if (std::find(used.begin(), used.end(), m) == used.end()) used.push_back(m);
  p.angle.file = data.file;
  p.angle.rate_hz = data.rate_hz;
  p.angle.frame = data.frame;
  p.angle.theta = elbow_angle_series(data, centres);  // throws InputError for a marker not in the file
  p.angle.t.resize(data.frames());
  for (std::size_t k = 0; k < data.frames(); ++k)
    p.angle.t[k] = static_cast<double>(data.frame[k] - data.frame[0]) / data.rate_hz;
  p.release = find_marker_release(data, names, p.angle.t, p.angle.theta, entry.release);
  p.release_found = p.release.found;
  if (!p.release_found) return p;
  p.t_release = p.release.t;
  std::vector<std::size_t> cols;
  for (const std::string& m : used) cols.push_back(*data.find(m));
  finish_trial(p, p.angle.t, p.angle.theta, p.angle.frame, p.t_release, [&](std::size_t k) {
    std::vector<std::string> m;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const Point3& x = data.xyz[cols[i]][k];
      if (std::isnan(x[0]) || std::isnan(x[1]) || std::isnan(x[2])) m.push_back(used[i]);
    }
    return m;
  });
  return p;
}

ProcessedTrial process_trial(const MarkerData& data, const MarkerNameMap& names,
                             const RecordingEntry& entry, double window_s) {
  ProcessedTrial p = process_trial(data, names, entry.experiment, entry.load_kg, window_s, entry.release);
  if (!entry.file_as_written.empty()) p.file = entry.file_as_written;
  p.exclude = entry.exclude;
  return p;
}

namespace {

ProcessedTrial angle_trial(const std::vector<double>& t, const std::vector<double>& theta, Experiment experiment,
                           double load_kg, double window_s, double rate_hz, const std::string& file,
                           const Release* release) {
  ProcessedTrial p;
  p.file = file;
  p.experiment = experiment;
  p.load_kg = load_kg;
  p.window_s = window_s;
  const std::size_t n = std::min(t.size(), theta.size());
  if (rate_hz <= 0) {
    std::vector<double> d;
    for (std::size_t k = 1; k < n; ++k) d.push_back(t[k] - t[k - 1]);
    const double h = median_of(d);
    rate_hz = std::isfinite(h) && h > 0 ? 1.0 / h : 200.0;
  }
  p.rate_hz = rate_hz;
  p.angle.file = file;
  p.angle.rate_hz = rate_hz;
  p.angle.t.assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  p.angle.theta.assign(theta.begin(), theta.begin() + static_cast<std::ptrdiff_t>(n));
  // Sample numbers on the uniform grid: a step of m spacings skips m - 1 numbers (a hole in
  // the time column, found like deleted rows of a Vicon export).
  p.angle.frame.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    p.angle.frame[k] = k == 0 ? 0L : p.angle.frame[k - 1] + std::max(1L, std::lround((t[k] - t[k - 1]) * rate_hz));
  if (n == 0) {
    p.release.found = p.release_found = false;
    p.release.reason = "empty angle recording";
    return p;
  }
  if (release) {
    p.release = *release;
  } else {
    p.release.found = true;
    p.release.method = ReleaseMethod::file_zero;
    p.release.source = "the file's t = 0";
    p.release.t = 0.0;
    p.release.clarity = nan_v;  // not measured: the release is given
    std::size_t last = 0;
    while (last + 1 < n && t[last + 1] <= 0.0) ++last;
    p.release.frame = last;
  }
  p.release_found = p.release.found;
  if (!p.release_found) return p;
  p.t_release = p.release.t;
  finish_trial(p, p.angle.t, p.angle.theta, p.angle.frame, p.t_release,
               [](std::size_t) { return std::vector<std::string>{"theta"}; });
  // A file that begins at the release itself gives theta0 as its first sample, measured, not
  // guessed (a simulated trajectory cut to t,theta); one that begins after it has lost it.
  if (std::fabs(t[0] - p.t_release) <= 1e-9 / rate_hz) p.rest_complete = true;
  return p;
}

}  // namespace

ProcessedTrial process_angle_trial(const std::vector<double>& t, const std::vector<double>& theta,
                                   Experiment experiment, double load_kg, double window_s,
                                   double rate_hz, const std::string& file) {
  return angle_trial(t, theta, experiment, load_kg, window_s, rate_hz, file, nullptr);
}

ProcessedTrial process_angle_recording(const AngleRecording& a, const RecordingEntry& entry, double window_s) {
  const Release r = find_angle_release(a.t, a.theta, a.release_at_zero, entry.release);
  ProcessedTrial p =
      angle_trial(a.t, a.theta, entry.experiment, entry.load_kg, window_s, a.rate_hz, entry.file_as_written, &r);
  p.exclude = entry.exclude;
  return p;
}

std::vector<double> cubic_resample(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::vector<double>& xq, std::optional<double> first_slope) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<double> out(xq.size(), nan_v);
  if (n == 0) return out;
  std::vector<double> m(n, 0.0);
  if (n == 2) {
    m[0] = m[1] = (y[1] - y[0]) / (x[1] - x[0]);
  } else if (n >= 3) {
    m[0] = slope_first(x[0], y[0], x[1], y[1], x[2], y[2]);
    for (std::size_t i = 1; i + 1 < n; ++i)
      m[i] = slope_mid(x[i - 1], y[i - 1], x[i], y[i], x[i + 1], y[i + 1]);
    // The last slope: parabola through the last three knots, read at the last one.
    m[n - 1] = -slope_first(-x[n - 1], y[n - 1], -x[n - 2], y[n - 2], -x[n - 3], y[n - 3]);
  }
  if (first_slope && n >= 2) m[0] = *first_slope;
  std::size_t i = 0;
  for (std::size_t q = 0; q < xq.size(); ++q) {
    const double v = xq[q];
    if (!(v >= x[0] && v <= x[n - 1])) continue;
    if (n == 1) {
      out[q] = y[0];
      continue;
    }
    if (v < x[i]) i = 0;  // queries need not be sorted
    while (i + 2 < n && v > x[i + 1]) ++i;
    const double h = x[i + 1] - x[i];
    const double s = (v - x[i]) / h;
    const double s2 = s * s, s3 = s2 * s;
    out[q] = (2 * s3 - 3 * s2 + 1) * y[i] + (s3 - 2 * s2 + s) * h * m[i] +
             (-2 * s3 + 3 * s2) * y[i + 1] + (s3 - s2) * h * m[i + 1];
  }
  return out;
}

}  // namespace armfit
