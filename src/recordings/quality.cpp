#include "recordings/quality.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace armfit {

namespace {

double median_of(std::vector<double> v) {
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h), v.end());
  const double hi = v[h];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h));
  return 0.5 * (lo + hi);
}

std::string configuration_name(const ProcessedTrial& p) {
  return fmt::format("experiment {}, {:g} kg", number(p.experiment), p.load_kg);
}

}  // namespace

void apply_quality_control(std::vector<ProcessedTrial>& trials, const QualityOptions& o) {
  const std::size_t n = trials.size();
  std::vector<double> S(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<bool> candidate(n, false);

  // Rules 1-3.
  for (std::size_t i = 0; i < n; ++i) {
    ProcessedTrial& p = trials[i];
    p.quality = QualityOutcome{};
    p.quality.threshold = o.max_swing_deficit;
    std::string& why = p.quality.automatic;
    if (!p.release_found) {
      p.quality.check = QualityCheck::no_release;
      why = "no release detected: " + p.release.reason;
    } else if (!p.window_complete) {
      p.quality.check = QualityCheck::incomplete_window;
      why = fmt::format(
          "the recording ends {:.3f} s after the release, before the end of the {:g} s "
          "analysis window", p.recorded_after_release_s, p.window_s);
    } else if (p.gap_in_window) {
      p.quality.check = QualityCheck::gap_in_window;
      why = "missing samples of " + describe_gaps(p.gaps) + ", inside the analysis window";
    } else {
      InitialSwing s = p.swing;
      if (std::fabs(s.window_s - o.swing_window_s) > 1e-12)
        s = initial_swing(p.t, p.theta, p.theta0, o.swing_window_s);
      if (s.valid && s.mean_excursion > 0) {
        S[i] = s.mean_excursion;
        candidate[i] = true;
      } else {
        p.quality.check = QualityCheck::not_checked;
        why = fmt::format(
            "ok (relaxation not checked: no initial swing over the first {:g} s)", o.swing_window_s);
      }
    }
  }

  // Rule 4, per configuration, leave-one-out median.
  for (std::size_t i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    ProcessedTrial& p = trials[i];
    std::vector<double> others;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && candidate[j] && trials[j].experiment == p.experiment &&
          std::fabs(trials[j].load_kg - p.load_kg) < same_load_kg)
        others.push_back(S[j]);
    p.quality.n_compared = others.size();
    if (others.empty()) {
      p.quality.check = QualityCheck::not_checked;
      p.quality.automatic = fmt::format(
          "ok (relaxation not checked: the only usable trial of {}, nothing to compare it with)",
          configuration_name(p));
      continue;
    }
    const double ref = median_of(others);
    const double d = 1.0 - S[i] / ref;
    p.quality.swing_deficit = d;
    const std::string stat = fmt::format(
        "initial swing {:.4f} rad over the first {:g} s, {:.1f} % {} than the median of the {} "
        "other trial{} of {}",
        S[i], o.swing_window_s, 100 * std::fabs(d), d >= 0 ? "slower" : "faster", others.size(),
        others.size() == 1 ? "" : "s", configuration_name(p));
    if (d > o.max_swing_deficit) {
      p.quality.check = QualityCheck::not_relaxed;
      p.quality.automatic = fmt::format(
          "not relaxed: {} (limit {:g} %): a resisting muscle tone (journal sec. 7.3, Fig. 9)",
          stat, 100 * o.max_swing_deficit);
    } else {
      p.quality.check = QualityCheck::ok;
      p.quality.automatic = fmt::format("ok ({}; limit {:g} % slower)", stat, 100 * o.max_swing_deficit);
    }
  }

  // Rule 5: the subject file's override, last.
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
