#include "recordings/release.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "recordings/median.hpp"

namespace armfit {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

/// First index k >= from starting a run of `len` consecutive valid samples (NaN samples
/// skipped: they neither count nor break the run) all satisfying below(z), and, when
/// `descending`, with the last sample of the run lower than the first.
template <typename Pred>
std::optional<std::size_t> first_run(const std::vector<double>& z, std::size_t from, int len,
                                     bool descending, Pred below) {
  std::vector<std::size_t> valid;
  for (std::size_t k = from; k < z.size(); ++k)
    if (!std::isnan(z[k])) valid.push_back(k);
  const std::size_t L = static_cast<std::size_t>(len);
  for (std::size_t i = 0; i + L <= valid.size(); ++i) {
    bool ok = true;
    for (std::size_t j = 0; j < L && ok; ++j) ok = below(z[valid[i + j]]);
    if (ok && descending) ok = z[valid[i + L - 1]] < z[valid[i]];
    if (ok) return valid[i];
  }
  return std::nullopt;
}

/// Residual sum of squares of the profile fit at release time tr, and the best a.
struct Profile {
  double sse;
  double a;
};

Profile profile(const std::vector<double>& t, const std::vector<double>& D, double tr) {
  double sdq = 0, sqq = 0, sdd = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double u = t[i] > tr ? t[i] - tr : 0.0;
    const double q = u * u;
    sdq += D[i] * q;
    sqq += q * q;
    sdd += D[i] * D[i];
  }
  if (sqq <= 0) return {sdd, 0.0};
  return {sdd - sdq * sdq / sqq, 2.0 * sdq / sqq};
}

}  // namespace

Release detect_release_in_height(const std::vector<double>& t, const std::vector<double>& z,
                                 const ReleaseOptions& o) {
  Release r;
  const std::size_t n = std::min(t.size(), z.size());
  if (n < 3) {
    r.reason = "too few frames";
    return r;
  }
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);  // mean frame spacing

  // 2. Provisional rest level: median of the first 0.25 s of valid samples.
  std::vector<double> first;
  for (std::size_t k = 0; k < n && t[k] - t[0] <= 0.25; ++k)
    if (!std::isnan(z[k])) first.push_back(z[k]);
  if (first.empty()) {
    for (std::size_t k = 0; k < n && first.size() < 50; ++k)
      if (!std::isnan(z[k])) first.push_back(z[k]);
  }
  if (first.empty()) {
    r.reason = fmt::format("{} missing (never seen in the trial)", o.markers);
    return r;
  }
  const double z_prov = median_of(first);
  const auto coarse = first_run(z, 0, o.sustain_frames, false,
                                [&](double v) { return v < z_prov - o.coarse_drop_m; });
  if (!coarse) {
    double lowest = z_prov;
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isnan(z[k])) lowest = std::min(lowest, z[k]);
    r.reason = fmt::format("{} never {} more than {:.0f} {} (for {} frames; largest {} {:.1f} {})", o.what, o.moved,
                           o.coarse_drop_m * o.unit, o.unit_name, o.sustain_frames, o.change,
                           (z_prov - lowest) * o.unit, o.unit_name);
    return r;
  }

  // 3. Rest statistics from the frames well before the coarse onset.
  std::vector<double> rest;
  for (std::size_t k = 0; k < *coarse && t[k] <= t[*coarse] - o.rest_guard_s; ++k)
    if (!std::isnan(z[k])) rest.push_back(z[k]);
  if (rest.size() < 5) {
    rest.clear();  // release very early: use what there is before the coarse onset
    for (std::size_t k = 0; k + 3 < *coarse; ++k)
      if (!std::isnan(z[k])) rest.push_back(z[k]);
  }
  if (rest.size() < 5) {
    r.reason = fmt::format("too few frames before the release ({}) to establish the rest level",
                           rest.size());
    return r;
  }
  const double z0 = median_of(rest);
  for (double& v : rest) v = std::fabs(v - z0);
  const double sigma = 1.4826 * median_of(rest);
  const double sig = std::max(sigma, o.noise_floor_m);
  r.rest_z = z0;
  r.noise_sd = sigma;

  // 4. Onset: the first sustained, still-descending run below the fine threshold.
  const double thr = std::max(o.noise_factor * sig, o.min_drop_m);
  std::size_t from = 0;
  {
    // Search from the end of the rest frames (a noise spike inside them is not a release).
    const double t_end = t[*coarse] - o.rest_guard_s;
    while (from < *coarse && t[from] <= t_end) ++from;
  }
  auto onset = first_run(z, from, o.sustain_frames, true, [&](double v) { return v < z0 - thr; });
  if (!onset || *onset > *coarse) onset = coarse;
  r.onset_frame = *onset;

  // 5a. Start value from the linearisation sqrt(z0 - z) = sqrt(a/2) (t - t_r), weighted by
  // the drop (the variance of sqrt(D) is sigma^2 / (4 D)).
  const std::size_t lin_lo = *onset > 10 ? *onset - 10 : 0;
  const std::size_t lin_hi = std::min(n, *onset + static_cast<std::size_t>(o.fit_after) + 1);
  double sw = 0, swt = 0, swy = 0, swtt = 0, swty = 0;
  for (std::size_t k = lin_lo; k < lin_hi; ++k) {
    if (std::isnan(z[k])) continue;
    const double D = z0 - z[k];
    if (D <= 3 * sig) continue;
    const double y = std::sqrt(D), w = D, tk = t[k] - t[*onset];
    sw += w;
    swt += w * tk;
    swy += w * y;
    swtt += w * tk * tk;
    swty += w * tk * y;
  }
  double tr = t[*onset] - dt;
  const double det = sw * swtt - swt * swt;
  if (sw > 0 && det > 0) {
    const double beta = (sw * swty - swt * swy) / det;
    const double alpha = (swy - beta * swt) / sw;
    if (beta > 0) {
      const double cand = t[*onset] - alpha / beta;
      if (std::isfinite(cand) && cand > t[lin_lo] - 5 * dt && cand < t[*onset] + dt) tr = cand;
    }
  }

  // 5b. Profile least squares on (t_r, a), fit window centred on the current t_r; twice.
  std::vector<double> ft, fD;
  Profile best{0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    std::size_t kr = 0;  // last frame at or before tr
    while (kr + 1 < n && t[kr + 1] <= tr) ++kr;
    const std::size_t lo = kr >= static_cast<std::size_t>(o.fit_before) ? kr - o.fit_before : 0;
    const std::size_t hi = std::min(n, kr + static_cast<std::size_t>(o.fit_after) + 1);
    ft.clear();
    fD.clear();
    int after = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      if (std::isnan(z[k])) continue;
      ft.push_back(t[k]);
      fD.push_back(z0 - z[k]);
      if (t[k] > tr) ++after;
    }
    if (after < 3) {
      r.reason = fmt::format("{} missing around the release (fewer than 3 samples in the {} frames after the onset)",
                             o.markers, o.fit_after);
      return r;
    }
    // Scan t_r over +-3 frames at 1/50 frame, then golden-section refinement.
    const double span = 3 * dt, step = dt / 50;
    double bt = tr, bs = std::numeric_limits<double>::infinity();
    for (double c = tr - span; c <= tr + span + 0.5 * step; c += step) {
      const Profile p = profile(ft, fD, c);
      if (p.a > 0 && p.sse < bs) {
        bs = p.sse;
        bt = c;
      }
    }
    double a = bt - step, b = bt + step;
    const double gr = 0.5 * (std::sqrt(5.0) - 1);
    double c1 = b - gr * (b - a), c2 = a + gr * (b - a);
    double f1 = profile(ft, fD, c1).sse, f2 = profile(ft, fD, c2).sse;
    for (int it = 0; it < 40; ++it) {
      if (f1 < f2) {
        b = c2;
        c2 = c1;
        f2 = f1;
        c1 = b - gr * (b - a);
        f1 = profile(ft, fD, c1).sse;
      } else {
        a = c1;
        c1 = c2;
        f1 = f2;
        c2 = a + gr * (b - a);
        f2 = profile(ft, fD, c2).sse;
      }
    }
    const double cand = 0.5 * (a + b);
    const Profile pc = profile(ft, fD, cand);
    tr = (pc.a > 0 && pc.sse <= bs) ? cand : bt;
    best = profile(ft, fD, tr);
  }
  if (!(best.a > 0)) {
    r.reason = fmt::format("the {}'s movement does not fit a start from rest with constant acceleration", o.what);
    return r;
  }

  r.found = true;
  r.method = ReleaseMethod::trigger;
  r.t = tr;
  r.accel = best.a;
  r.fit_rms = std::sqrt(std::max(0.0, best.sse) / static_cast<double>(ft.size()));
  std::size_t kr = 0;
  while (kr + 1 < n && t[kr + 1] <= tr) ++kr;
  r.frame = kr;
  const double tc = o.clarity_frames * dt;
  r.clarity = 0.5 * best.a * tc * tc / sig;
  return r;
}

Release detect_release(const MarkerData& data, const MarkerNameMap& names,
                       const ReleaseOptions& o) {
  std::vector<std::size_t> cols;
  for (const char* c : {"TrigA", "TrigB"}) {
    const std::string& f = names.in_file(c);
    if (const auto i = data.find(f))
      cols.push_back(*i);
  }
  Release r;
  if (cols.empty()) {
    r.reason = fmt::format("trigger markers missing (no column {} or {} in the file)",
                           names.in_file("TrigA"), names.in_file("TrigB"));
    return r;
  }
  std::string source;
  for (std::size_t c : cols) source += (source.empty() ? "" : ", ") + data.names[c];
  const std::size_t n = data.frames();
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k)
    t[k] = static_cast<double>(data.frame[k] - data.frame[0]) / data.rate_hz;

  // Step 1: each marker relative to its own rest level, averaged over those seen. The rest
  // levels are first the medians of the first 0.25 s, then (second pass) of the rest frames
  // the first pass found.
  std::vector<double> level(cols.size(), nan_v);
  for (std::size_t m = 0; m < cols.size(); ++m) {
    std::vector<double> v;
    for (std::size_t k = 0; k < n && (t[k] <= 0.25 || v.size() < 5); ++k) {
      const double zk = data.xyz[cols[m]][k][2];
      if (!std::isnan(zk)) v.push_back(zk);
    }
    level[m] = median_of(v);
  }
  auto height = [&]() {
    std::vector<double> d(n, nan_v);
    for (std::size_t k = 0; k < n; ++k) {
      double s = 0;
      int c = 0;
      for (std::size_t m = 0; m < cols.size(); ++m) {
        const double zk = data.xyz[cols[m]][k][2];
        if (std::isnan(zk) || std::isnan(level[m])) continue;
        s += zk - level[m];
        ++c;
      }
      if (c) d[k] = s / c;
    }
    return d;
  };
  r = detect_release_in_height(t, height(), o);
  if (!r.found) return r;
  // Second pass with per-marker rest levels from the rest frames before the release.
  const double rest_end = r.t - o.rest_guard_s;
  bool changed = false;
  for (std::size_t m = 0; m < cols.size(); ++m) {
    std::vector<double> v;
    for (std::size_t k = 0; k < n && t[k] <= rest_end; ++k) {
      const double zk = data.xyz[cols[m]][k][2];
      if (!std::isnan(zk)) v.push_back(zk);
    }
    if (v.size() >= 5) {
      level[m] = median_of(v);
      changed = true;
    }
  }
  if (changed) {
    const Release r2 = detect_release_in_height(t, height(), o);
    if (r2.found) r = r2;
  }
  r.source = source;
  return r;
}

ReleaseOptions motion_release_options() {
  ReleaseOptions o;
  constexpr double deg = M_PI / 180;
  o.coarse_drop_m = 1.5 * deg;
  o.onset_window_m = 20 * deg;
  o.min_drop_m = 0.1 * deg;
  o.noise_floor_m = 1e-4;
  o.what = "forearm";
  o.moved = "moved from rest";
  o.change = "departure";
  o.markers = "elbow angle";
  o.unit = 1 / deg;
  o.unit_name = "deg";
  return o;
}

namespace {

/// The onset fit of the motion: for a release time tr, the least squares fit of
///     z(t) = c0 + c1 (t - tr) + c2 (t - tr)^2 + s [u > 0] ((a/2) u^2 + (j/6) u^3),  u = t - tr
/// (a curved baseline for the slow drift of skin markers, then a start from rest whose
/// acceleration a may change at the rate j) to the samples of the window; linear in
/// (c0, c1, c2, a, j), so the residual is a function of tr alone (variable projection).
struct OnsetFit {
  double sse = std::numeric_limits<double>::infinity();
  double a = 0, j = 0;
};

OnsetFit onset_fit(const std::vector<double>& t, const std::vector<double>& z, double tr) {
  using Vec = Eigen::Matrix<double, 5, 1>;
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  Vec b = Vec::Zero();
  double zz = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double d = t[i] - tr, u = d > 0 ? d : 0.0;
    Vec x;
    x << 1.0, d, d * d, 0.5 * u * u, u * u * u / 6;
    A.noalias() += x * x.transpose();
    b.noalias() += x * z[i];
    zz += z[i] * z[i];
  }
  OnsetFit f;
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(A);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-300)) return f;
  const Vec c = ldlt.solve(b);
  f.sse = std::max(0.0, zz - c.dot(b));
  f.a = c[3];
  f.j = c[4];
  return f;
}

}  // namespace

Release detect_release_from_motion(const std::vector<double>& t, const std::vector<double>& theta,
                                   const ReleaseOptions& o) {
  Release r;
  r.method = ReleaseMethod::motion;
  r.source = "forearm motion";
  const std::size_t n = std::min(t.size(), theta.size());
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(theta[k])) valid.push_back(k);
  if (valid.size() < 20) {
    r.reason = valid.empty() ? "no elbow angle in the trial (every frame a gap)"
                             : fmt::format("only {} frames with an elbow angle", valid.size());
    return r;
  }
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);

  // 1. The fall: the largest excursion from the first 0.25 s, and its direction. Skin markers
  //    drift by a degree or two over seconds; the fall is tens of degrees.
  std::vector<double> first;
  for (std::size_t k : valid)
    if (t[k] - t[valid[0]] <= 0.25 || first.size() < 5) first.push_back(theta[k]);
  const double rest0 = median_of(first);
  double big = 0, sign = 1;
  for (std::size_t k : valid)
    if (std::fabs(theta[k] - rest0) > big) big = std::fabs(theta[k] - rest0), sign = theta[k] > rest0 ? 1 : -1;
  if (big < o.coarse_drop_m * 2) {
    r.reason = fmt::format("{} never {} more than {:.0f} {} (largest {} {:.1f} {})", o.what, o.moved,
                           2 * o.coarse_drop_m * o.unit, o.unit_name, o.change, big * o.unit, o.unit_name);
    return r;
  }
  // 2. Halfway through the first swing, then back along the fall while it is faster than the
  //    rest's noise: the start of the fast motion.
  std::size_t half = 0;
  while (half < valid.size() && !(sign * (theta[valid[half]] - rest0) > 0.5 * big)) ++half;
  constexpr std::size_t h = 5;  // velocity over +-5 frames
  const auto velocity = [&](std::size_t i) {  // i indexes valid; NaN at the ends
    if (i < h || i + h >= valid.size()) return nan_v;
    return sign * (theta[valid[i + h]] - theta[valid[i - h]]) / (t[valid[i + h]] - t[valid[i - h]]);
  };
  std::vector<double> vrest;
  for (std::size_t i = h; i + h < valid.size() && t[valid[i]] - t[valid[0]] <= 0.5; ++i) vrest.push_back(velocity(i));
  double vsd = 0;
  if (!vrest.empty()) {
    const double vm = median_of(vrest);
    for (double& v : vrest) v = std::fabs(v - vm);
    vsd = 1.4826 * median_of(vrest);
  }
  const double vthr = std::max(5 * vsd, 0.05);  // rad/s
  const double theta_sd = vsd * static_cast<double>(h) * dt * std::sqrt(2.0);  // the angle noise behind it
  std::size_t on = half;
  while (on > h && velocity(on - 1) > vthr) --on;
  if (on <= h) {
    r.reason = fmt::format("the {} moves from the start of the recording: no rest before the release", o.what);
    return r;
  }
  // 3. A first release time: the velocity at the start of the fast motion, and its slope
  //    over the next 10 frames, traced back to zero.
  const std::size_t ahead = std::min(valid.size() - h - 1, on + 10);
  const double v0 = velocity(on), v1 = velocity(ahead);
  const double accel = (v1 - v0) / (t[valid[ahead]] - t[valid[on]]);
  double tr0 = t[valid[on]] - (accel > 0 ? v0 / accel : 0.0);
  tr0 = std::clamp(tr0, t[valid[on]] - 0.5, t[valid[on]]);

  // 4. The onset fit (onset_fit) over a window from 0.2 s before the first estimate to where the
  //    departure reaches max(20 deg, 20 noise SDs), within 0.05-0.5 s. Chosen on two sources of
  //    recordings (tests/test_release_methods.cpp, armfit's generator; tests/independent, the
  //    SciPy one with stronger drift up to 1 Hz): a longer rest before the release lets the
  //    drift's curvature pass for the start; a shorter fall leaves the start in the noise; a
  //    linear baseline or no cubic term does worse on one source or the other
  //    (docs/recording-formats.md). tr scanned over +-0.1 s at 1/5 frame, then refined by
  //    golden section.
  const double a_est = std::max(accel, 0.1);
  const double W = std::clamp(std::sqrt(2 * std::max(o.onset_window_m, 20 * theta_sd) / a_est), 0.05, 0.5);
  std::vector<double> ft, fz;
  for (std::size_t k : valid)
    if (t[k] >= tr0 - 0.2 && t[k] <= tr0 + W) ft.push_back(t[k]), fz.push_back(sign * (theta[k] - rest0));
  if (ft.size() < 20) {
    r.reason = fmt::format("{} missing around the release (fewer than 20 frames in the onset window)", o.markers);
    return r;
  }
  double best_t = tr0, best = std::numeric_limits<double>::infinity();
  const double lo0 = std::max(tr0 - 0.1, ft.front() + 5 * dt), hi0 = std::min(tr0 + 0.1, ft.back() - 5 * dt);
  for (double c = lo0; c <= hi0; c += dt / 5) {
    const OnsetFit f = onset_fit(ft, fz, c);
    if (f.a > 0 && f.sse < best) best = f.sse, best_t = c;
  }
  if (!std::isfinite(best)) {
    r.reason = fmt::format("the {}'s movement does not fit a start from rest", o.what);
    return r;
  }
  double lo = best_t - dt / 5, hi = best_t + dt / 5;
  const double gr = 0.5 * (std::sqrt(5.0) - 1);
  double c1 = hi - gr * (hi - lo), c2 = lo + gr * (hi - lo);
  double f1 = onset_fit(ft, fz, c1).sse, f2 = onset_fit(ft, fz, c2).sse;
  for (int it = 0; it < 30; ++it) {
    if (f1 < f2) {
      hi = c2, c2 = c1, f2 = f1, c1 = hi - gr * (hi - lo), f1 = onset_fit(ft, fz, c1).sse;
    } else {
      lo = c1, c1 = c2, f1 = f2, c2 = lo + gr * (hi - lo), f2 = onset_fit(ft, fz, c2).sse;
    }
  }
  const double cand = 0.5 * (lo + hi);
  const OnsetFit fc = onset_fit(ft, fz, cand);
  const double tr = fc.a > 0 && fc.sse <= best ? cand : best_t;
  const OnsetFit f = onset_fit(ft, fz, tr);

  r.found = true;
  r.source = sign > 0 ? "forearm motion (flexing)" : "forearm motion (extending)";
  r.t = tr;
  r.accel = f.a;
  r.rest_z = rest0;
  r.noise_sd = theta_sd;
  r.fit_rms = std::sqrt(f.sse / static_cast<double>(ft.size()));
  std::size_t kr = 0;
  while (kr + 1 < n && t[kr + 1] <= tr) ++kr;
  r.frame = kr;
  r.onset_frame = valid[on];
  const double tcl = o.clarity_frames * dt;
  r.clarity = 0.5 * f.a * tcl * tcl / std::max(r.fit_rms, o.noise_floor_m);
  return r;
}

Release detect_release_in_analog(const std::vector<double>& t, const std::vector<double>& v,
                                 std::optional<double> threshold, const std::string& channel, int sustain) {
  Release r;
  r.method = ReleaseMethod::analog;
  r.source = fmt::format("analog channel {}", channel);
  const std::size_t n = std::min(t.size(), v.size());
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(v[k])) valid.push_back(k);
  if (valid.size() < static_cast<std::size_t>(2 * sustain + 2)) {
    r.reason = fmt::format("analog channel {} has {} valid samples, too few for a release", channel, valid.size());
    return r;
  }
  // The largest step: the largest difference of the medians of `w` samples before and after.
  const std::size_t w = static_cast<std::size_t>(std::max(sustain, 3));
  if (!threshold) {
    double best = 0;
    std::size_t at = 0;
    // Running means over w samples (medians at every sample would cost n w log w).
    std::vector<double> c(valid.size() + 1, 0.0);
    for (std::size_t i = 0; i < valid.size(); ++i) c[i + 1] = c[i] + v[valid[i]];
    for (std::size_t i = w; i + w <= valid.size(); ++i) {
      const double d = (c[i + w] - c[i]) / static_cast<double>(w) - (c[i] - c[i - w]) / static_cast<double>(w);
      if (std::fabs(d) > std::fabs(best)) {
        best = d;
        at = i;
      }
    }
    if (best == 0) {
      r.reason = fmt::format("analog channel {} is constant: no release in it", channel);
      return r;
    }
    std::vector<double> pre, post;
    for (std::size_t i = 0; i < at; ++i) pre.push_back(v[valid[i]]);
    for (std::size_t i = at; i < valid.size() && i < at + 4 * w; ++i) post.push_back(v[valid[i]]);
    threshold = 0.5 * (median_of(pre) + median_of(post));
  }
  const double thr = *threshold;
  std::vector<double> first;
  for (std::size_t i = 0; i < valid.size() && first.size() < w; ++i) first.push_back(v[valid[i]]);
  const double start = median_of(first);
  if (start == thr) {
    r.reason = fmt::format("analog channel {} starts at the level {:g}: no crossing to look for", channel, thr);
    return r;
  }
  const bool rising = start < thr;
  const auto beyond = [&](double x) { return rising ? x > thr : x < thr; };
  const std::size_t L = static_cast<std::size_t>(sustain);
  for (std::size_t i = 1; i + L <= valid.size(); ++i) {
    bool ok = !beyond(v[valid[i - 1]]);
    for (std::size_t j = 0; j < L && ok; ++j) ok = beyond(v[valid[i + j]]);
    if (!ok) continue;
    const std::size_t a = valid[i - 1], b = valid[i];
    const double f = (thr - v[a]) / (v[b] - v[a]);
    r.found = true;
    r.t = t[a] + f * (t[b] - t[a]);
    r.frame = a;
    r.onset_frame = b;
    std::vector<double> pre;
    for (std::size_t k = 0; k < i; ++k) pre.push_back(v[valid[k]]);
    const double z0 = median_of(pre);
    for (double& x : pre) x = std::fabs(x - z0);
    const double sd = 1.4826 * median_of(pre);
    r.rest_z = z0;
    r.noise_sd = sd;
    std::vector<double> post;
    for (std::size_t k = i; k < valid.size() && k < i + 4 * w; ++k) post.push_back(v[valid[k]]);
    const double step = std::fabs(median_of(post) - z0);
    r.clarity = sd > 0 ? step / sd : std::numeric_limits<double>::infinity();
    r.source = fmt::format("analog channel {} {} {:g}", channel, rising ? "rising through" : "falling through", thr);
    return r;
  }
  r.reason = fmt::format("analog channel {} never crossed {:g} for {} samples", channel, thr, sustain);
  return r;
}

}  // namespace armfit
