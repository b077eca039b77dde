#include "recordings/quality.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "recordings/median.hpp"

namespace armfit {

namespace {

std::string configuration_name(const ProcessedTrial& p) {
  return fmt::format("experiment {}, {:g} kg", number(p.experiment), p.load_kg);
}

// What a relaxed trial starting at theta0 = x would show, from the other trials (x_j, y_j):
// with three or more, a Theil-Sen line (median of the pairwise slopes, then the median
// intercept), since the first swing depends on the resting angle where the start lies in a
// limit zone (experiment 3 starts inside the flexion limit, experiment 2 at the extension
// limit) and one tense trial among the others must not tilt the line; with fewer, their
// median.
double expected_for(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.size() >= 3) {
    std::vector<double> slopes;
    for (std::size_t a = 0; a < xs.size(); ++a)
      for (std::size_t b = a + 1; b < xs.size(); ++b)
        if (std::fabs(xs[b] - xs[a]) > 1e-9) slopes.push_back((ys[b] - ys[a]) / (xs[b] - xs[a]));
    if (!slopes.empty()) {
      const double slope = median_of(slopes);
      std::vector<double> icpt(xs.size());
      for (std::size_t a = 0; a < xs.size(); ++a) icpt[a] = ys[a] - slope * xs[a];
      return median_of(icpt) + slope * x;
    }
  }
  return median_of(ys);
}

// How much less y is than the other trials show: the smaller of the deficits against their
// median and against their trend over theta0, so that a trial counts as slow only when it is
// slow both ways (the trend alone extrapolates noise when theta0 hardly matters; the median
// alone mistakes a resting-angle effect for a tone when it matters).
double deficit(const std::vector<double>& xs, const std::vector<double>& ys, double x, double y) {
  return std::min(1.0 - y / median_of(ys), 1.0 - y / expected_for(xs, ys, x));
}

bool same_configuration(const ProcessedTrial& a, const ProcessedTrial& b) {
  return a.experiment == b.experiment && std::fabs(a.load_kg - b.load_kg) < same_load_kg;
}

// End of the first swing [s]: the first local maximum of the median over `group` of
// |theta - theta0|, on the trials' common grid; at least min_first_swing_s, at most the
// shortest trajectory.
double first_swing_end(const std::vector<ProcessedTrial>& trials, const std::vector<std::size_t>& group) {
  const ProcessedTrial& first = trials[group.front()];
  std::size_t len = first.t.size();
  for (std::size_t j : group) len = std::min(len, trials[j].t.size());
  if (len < 2) return min_first_swing_s;
  std::vector<double> med(len);
  std::vector<double> col;
  for (std::size_t k = 0; k < len; ++k) {
    col.clear();
    for (std::size_t j : group)
      if (std::isfinite(trials[j].theta[k])) col.push_back(std::fabs(trials[j].theta[k] - trials[j].theta0));
    med[k] = col.empty() ? std::nan("") : median_of(col);
  }
  for (std::size_t k = 1; k + 1 < len; ++k) {
    if (first.t[k] < min_first_swing_s) continue;
    if (med[k] >= med[k - 1] && med[k] > med[k + 1]) return first.t[k];
  }
  return first.t[len - 1];
}

}  // namespace

void apply_quality_control(std::vector<ProcessedTrial>& trials, const QualityOptions& o) {
  const std::size_t n = trials.size();
  std::vector<double> S(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<bool> candidate(n, false);

  // Rules 1-5.
  for (std::size_t i = 0; i < n; ++i) {
    ProcessedTrial& p = trials[i];
    p.quality = QualityOutcome{};
    p.quality.threshold = o.max_swing_deficit;
    std::string& why = p.quality.automatic;
    if (!p.release_found) {
      p.quality.check = QualityCheck::no_release;
      why = "no release detected: " + p.release.reason;
    } else if (!p.rest_complete) {
      p.quality.check = QualityCheck::incomplete_rest;
      why = p.recorded_before_release_s > 0
                ? fmt::format("the recording starts only {:.3f} s before the release, short of the {:g} s "
                              "rest window (its first frames missing?): theta0 cannot be measured",
                              p.recorded_before_release_s, rest_window_s)
                : fmt::format("the recording starts {:.3f} s after the release (its first frames missing?): "
                              "no rest before the release, theta0 cannot be measured",
                              -p.recorded_before_release_s);
    } else if (!p.window_complete) {
      p.quality.check = QualityCheck::incomplete_window;
      why = fmt::format(
          "the recording ends {:.3f} s after the release, before the end of the {:g} s "
          "analysis window", p.recorded_after_release_s, p.window_s);
    } else if (!p.missing_frames.empty()) {
      p.quality.check = QualityCheck::missing_frames;
      long count = 0;
      for (const auto& [a, b] : p.missing_frames) count += b - a + 1;
      // When, from the release: angle recordings number their samples from the first, so the
      // time is what their user knows.
      const auto after_release = [&](long f) {
        return p.angle.t.front() + static_cast<double>(f - p.angle.frame.front()) / p.rate_hz - p.t_release;
      };
      const auto [first, last] = p.missing_frames.front();
      why = fmt::format(
          "no rows for {} ({:.3f} s of the recording missing{}, {:.3f}-{:.3f} s after the release), inside the "
          "analysis window",
          describe_frame_runs(p.missing_frames), static_cast<double>(count) / p.rate_hz,
          p.missing_frames.size() > 1 ? "; the first" : "", after_release(first), after_release(last));
    } else if (p.gap_in_window) {
      p.quality.check = QualityCheck::gap_in_window;
      why = "missing samples of " + describe_gaps(p.gaps) + ", inside the analysis window";
    } else {
      candidate[i] = true;  // statistic below, once the configuration's window is known
    }
  }

  // The statistics' window per configuration: a fixed one if asked for, else the whole first
  // swing, up to the first turning point of the median excursion of the configuration's
  // candidate trials.
  std::vector<double> window(n, o.swing_window_s);
  if (!(o.swing_window_s > 0)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidate[i] || window[i] > 0) continue;
      std::vector<std::size_t> group;
      for (std::size_t j = i; j < n; ++j)
        if (candidate[j] && same_configuration(trials[i], trials[j])) group.push_back(j);
      const double w = first_swing_end(trials, group);
      for (std::size_t j : group) window[j] = w;
    }
  }
  // Two views of one slowing: the mean excursion over the first swing (how fast the arm
  // leaves theta0; it sees a tone even where a joint limit caps the swing, as in experiment
  // 1), and the peak excursion up to half a swing later (the swing's amplitude, which the
  // early push of a limit zone at the start hardly changes, as in experiment 3).
  std::vector<double> P(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    ProcessedTrial& p = trials[i];
    InitialSwing s = initial_swing(p.t, p.theta, p.theta0, window[i]);
    const InitialSwing wide = initial_swing(p.t, p.theta, p.theta0, first_swing_margin * window[i]);
    s.peak_excursion = wide.peak_excursion;
    p.swing = s;
    if (s.valid && wide.valid && s.mean_excursion > 0 && s.peak_excursion > 0) {
      S[i] = s.mean_excursion;
      P[i] = s.peak_excursion;
    } else {
      candidate[i] = false;
      p.quality.check = QualityCheck::not_checked;
      p.quality.automatic =
          fmt::format("ok (relaxation not checked: no initial swing over the first {:.3g} s)", window[i]);
    }
  }

  // Rule 6, per configuration, leave-one-out median.
  for (std::size_t i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    ProcessedTrial& p = trials[i];
    std::vector<double> others_theta0, others_mean, others_peak;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && candidate[j] && same_configuration(p, trials[j])) {
        others_theta0.push_back(trials[j].theta0);
        others_mean.push_back(S[j]);
        others_peak.push_back(P[j]);
      }
    p.quality.n_compared = others_mean.size();
    if (others_mean.empty()) {
      p.quality.check = QualityCheck::not_checked;
      p.quality.automatic = fmt::format(
          "ok (relaxation not checked: the only usable trial of {}, nothing to compare it with)",
          configuration_name(p));
      continue;
    }
    const double d_mean = deficit(others_theta0, others_mean, p.theta0, S[i]);
    const double d_peak = deficit(others_theta0, others_peak, p.theta0, P[i]);
    const double d = std::max(d_mean, d_peak);
    p.quality.swing_deficit = d;
    auto pct = [](double v) { return fmt::format("{:.1f} % {}", 100 * std::fabs(v), v >= 0 ? "less" : "more"); };
    const std::string stat = fmt::format(
        "first swing ({:.3g} s): mean excursion {:.4f} rad, {}, peak {:.4f} rad, {} than the {} other "
        "trial{} of {} (their median or their trend over theta0, whichever is closer)",
        window[i], S[i], pct(d_mean), P[i], pct(d_peak), others_mean.size(),
        others_mean.size() == 1 ? "" : "s", configuration_name(p));
    if (d > o.max_swing_deficit) {
      p.quality.check = QualityCheck::not_relaxed;
      p.quality.automatic = fmt::format(
          "not relaxed: {} (limit {:g} %): a resisting muscle tone (journal sec. 7.3, Fig. 9)",
          stat, 100 * o.max_swing_deficit);
    } else {
      p.quality.check = QualityCheck::ok;
      p.quality.automatic = fmt::format("ok ({}; limit {:g} % less)", stat, 100 * o.max_swing_deficit);
    }
  }

  // Rule 7: the subject file's override, last.
  for (ProcessedTrial& p : trials) {
    const QualityCheck c = p.quality.check;
    const bool auto_used = c == QualityCheck::ok || c == QualityCheck::not_checked;
    p.used = auto_used;
    p.reason = p.quality.automatic;
    if (!p.exclude) continue;
    if (*p.exclude) {
      p.used = false;
      p.quality.forced = true;
      p.reason = "forced out by the subject file (automatic check: " + p.quality.automatic + ")";
    } else {
      const bool usable = c != QualityCheck::no_release && !p.theta.empty() &&
                          std::isfinite(p.theta0);
      if (usable) {
        p.used = true;
        p.quality.forced = true;
        p.reason = "forced in by the subject file (automatic check: " + p.quality.automatic + ")";
      } else {
        p.used = false;
        p.reason = "cannot be forced in by the subject file (automatic check: " +
                   p.quality.automatic + ")";
      }
    }
  }
}

}  // namespace armfit
