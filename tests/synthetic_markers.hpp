// Test helper: synthetic motion-capture trials of forearm free fall with known truth.
//
// The forearm rests at theta0 until the release time t_r, then follows a CVODE simulation of
// the model (optionally with constant active forces: a muscle not relaxed). The eight arm
// markers come from armfit::arm_markers_at (forward kinematics, the inverse of eqs. 13-18);
// the trigger-block markers TrigA, TrigB sit under the hand and, from t_r on, are pulled
// down with constant acceleration a: z = z_rest - (a/2)(t - t_r)^2, and vanish (NaN) once they
// have dropped `trig_vanish_m` (out of the capture volume). Optional white noise of SD sigma
// on every coordinate of every marker, and gaps (NaN runs) in chosen markers.
//
// Random numbers: std::mt19937_64 with our own uniform and Box-Muller normal, because the
// standard distributions are not specified bit-for-bit and differ between libraries.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "recordings/marker_data.hpp"
#include "simulate/simulator.hpp"
#include "synth/marker_kinematics.hpp"

namespace armfit_test {

/// Portable random numbers: the same stream on every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal, Box-Muller (both values of each pair used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 g_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// A gap: marker (canonical name) missing in frames first..last (0-based frame indices).
struct GapSpec {
  std::string marker;
  std::size_t first = 0, last = 0;
};

struct TrialSpec {
  armfit::Experiment experiment = armfit::Experiment::flexion_horizontal;
  double theta0 = 0;          ///< rest angle [rad]
  double release_s = 2.0;     ///< true release time, s from the first frame
  double duration_s = 10.0;   ///< recording length [s]
  double rate_hz = 200.0;
  double pull_accel = 20.0;   ///< downward acceleration of the trigger block [m/s^2]
  double trig_vanish_m = 0.4; ///< trigger markers missing once this far below rest [m]
  double noise_m = 0.0;       ///< white-noise SD on every marker coordinate [m]
  armfit::ActiveForces<double> active{};  ///< constant contractile forces [N] (tense trial)
  std::vector<GapSpec> gaps;
  armfit::MarkerGeometry geometry{};
  std::string file = "synthetic.csv";
  long first_frame = 1;       ///< Vicon numbers frames from 1
};

struct SyntheticTrial {
  armfit::MarkerData data;
  std::vector<double> t;      ///< frame times (frame - first_frame) / rate [s]
  std::vector<double> theta;  ///< true elbow angle at each frame [rad]
  armfit::SimResult sim;      ///< the simulation's outcome
};

/// The true angle at the frame times, and the simulation result (theta0 before release).
inline SyntheticTrial simulate_frames(const armfit::ArmModel<double>& model, const TrialSpec& s,
                                      armfit::Simulator& sim) {
  SyntheticTrial out;
  const std::size_t n = static_cast<std::size_t>(std::llround(s.duration_s * s.rate_hz));
  out.t.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.t[k] = static_cast<double>(k) / s.rate_hz;
  std::vector<double> grid{0.0};
  std::size_t first_after = n;
  for (std::size_t k = 0; k < n; ++k)
    if (out.t[k] > s.release_s) {
      if (first_after == n) first_after = k;
      grid.push_back(out.t[k] - s.release_s);
    }
  out.theta.assign(n, s.theta0);
  if (grid.size() > 1) {
    armfit::Trajectory tr;
    const bool tense = s.active.F_CE1 != 0.0 || s.active.F_CE2 != 0.0;
    const armfit::ActiveForces<double> f = s.active;
    const armfit::ActiveForceFunction af = [f](double) { return f; };
    out.sim = sim.simulate(model, s.theta0, grid, tr, tense ? &af : nullptr);
    if (!out.sim.ok()) throw std::runtime_error("simulation failed: " + out.sim.message);
    for (std::size_t k = first_after; k < n; ++k) out.theta[k] = tr.theta[k - first_after + 1];
  }
  return out;
}

/// Markers of one trial (all ten of canonical_marker_names(); the arm from the angle at each
/// frame, the trigger block as in the file comment), with noise and gaps.
inline void fill_markers(SyntheticTrial& out, const TrialSpec& s, Rng& rng) {
  const std::size_t n = out.t.size();
  armfit::MarkerData& d = out.data;
  d.file = s.file;
  d.rate_hz = s.rate_hz;
  const auto& names = armfit::canonical_marker_names();
  d.names.assign(names.begin(), names.end());
  d.frame.resize(n);
  d.line.assign(n, 0);
  d.xyz.assign(names.size(), std::vector<armfit::Point3>(n));
  const auto rest = armfit::arm_markers_at(s.experiment, s.geometry, s.theta0);
  const armfit::Point3 hand = rest[7];
  const armfit::Point3 trig_a{hand[0] + 0.03, hand[1] + 0.02, hand[2] - 0.03};
  const armfit::Point3 trig_b{hand[0] - 0.03, hand[1] - 0.02, hand[2] - 0.035};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < n; ++k) {
    d.frame[k] = s.first_frame + static_cast<long>(k);
    const auto m = armfit::arm_markers_at(s.experiment, s.geometry, out.theta[k]);
    for (std::size_t i = 0; i < 8; ++i) d.xyz[i][k] = m[i];
    const double u = out.t[k] > s.release_s ? out.t[k] - s.release_s : 0.0;
    const double drop = 0.5 * s.pull_accel * u * u;
    armfit::Point3 a = trig_a, b = trig_b;
    a[2] -= drop;
    b[2] -= drop;
    if (drop > s.trig_vanish_m) a = b = {nan, nan, nan};
    d.xyz[8][k] = a;
    d.xyz[9][k] = b;
    if (s.noise_m > 0)
      for (std::size_t i = 0; i < names.size(); ++i)
        for (int c = 0; c < 3; ++c) d.xyz[i][k][c] += s.noise_m * rng.normal();
  }
  for (const GapSpec& g : s.gaps) {
    const auto col = d.find(g.marker);
    if (!col) throw std::invalid_argument("no marker " + g.marker);
    for (std::size_t k = g.first; k <= g.last && k < n; ++k) d.xyz[*col][k] = {nan, nan, nan};
  }
}

/// Simulated trial with markers.
inline SyntheticTrial make_trial(const armfit::ArmModel<double>& model, const TrialSpec& s,
                                 Rng& rng, armfit::Simulator& sim) {
  SyntheticTrial out = simulate_frames(model, s, sim);
  fill_markers(out, s, rng);
  return out;
}

}  // namespace armfit_test
