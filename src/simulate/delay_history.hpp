// The accepted states of a trajectory, for the candidate terms that read the delayed state
// (the stretch reflex reads the muscles' lengthening velocities one delay earlier).
//
// The nodes are the ends of accepted integrator steps (t, theta, theta', theta''), in time
// order. A switching root appears twice, with the acceleration of the mode before and
// after it, so that each interval between two nodes lies within one smooth segment; the
// state between nodes is the cubic Hermite interpolant of (theta, theta') and
// (theta', theta''). Before the first node (the origin) the state is the first node's: the
// initial function of the delay equation is constant (at rest, for a release from rest).
//
// The free-fall simulator fills one per simulation; the stepper keeps one across its steps
// (Simulator::simulate_from with StartState::history) and drops the nodes no longer reached.
// Internal to the engine (src/simulate).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "armfit/muscle.hpp"

namespace armfit::detail {

class DelayHistory {
 public:
  /// One accepted state: time [s], theta [rad], theta' [rad/s], theta'' [rad/s^2].
  struct Node {
    double t, theta, omega, acc;
  };

  /// Forgets every node (the capacity is kept: no allocation once grown).
  void clear() {
    nodes_.clear();
    hint_ = 0;
  }
  void reserve(std::size_t n) { nodes_.reserve(n); }
  std::size_t capacity() const { return nodes_.capacity(); }

  bool empty() const { return nodes_.empty(); }
  std::size_t size() const { return nodes_.size(); }
  const Node& back() const { return nodes_.back(); }

  void push(double t, double theta, double omega, double acc) { nodes_.push_back({t, theta, omega, acc}); }
  void pop_back() { nodes_.pop_back(); }
  /// Keeps the first n nodes (undoes what a failed integration appended).
  void truncate(std::size_t n) {
    if (n < nodes_.size()) nodes_.resize(n);
    hint_ = 0;
  }

  /// Drops the nodes no look-up at a delayed time >= t can reach (every node before the
  /// last one at or before t). The origin moves with them: a look-up before the new first
  /// node gets that node's state, so call it only with t no later than any future delayed
  /// time.
  void forget_before(double t) {
    std::size_t j = 0;
    while (j + 1 < nodes_.size() && nodes_[j + 1].t <= t) ++j;
    if (j == 0) return;
    nodes_.erase(nodes_.begin(), nodes_.begin() + static_cast<std::ptrdiff_t>(j));
    hint_ = 0;
  }

  /// theta, theta' at td: the cubic Hermite interpolant between the nodes around it; the
  /// first node's state before it, the last node's after it.
  void state_at(double td, double& theta, double& omega) {
    const std::vector<Node>& H = nodes_;
    const std::size_t n = H.size();
    if (td >= H[n - 1].t) {
      theta = H[n - 1].theta;
      omega = H[n - 1].omega;
      return;
    }
    if (td <= H[0].t) {
      theta = H[0].theta;
      omega = H[0].omega;
      return;
    }
    // Interval j with H[j].t <= td < H[j + 1].t (the last of equal times: after a root).
    std::size_t j = std::min(hint_, n - 2);
    while (j > 0 && H[j].t > td) --j;
    while (j + 2 < n && H[j + 1].t <= td) ++j;
    hint_ = j;
    const Node& a = H[j];
    const Node& b = H[j + 1];
    const double dt = b.t - a.t;
    if (!(dt > 0)) {
      theta = b.theta;
      omega = b.omega;
      return;
    }
    const double s = (td - a.t) / dt, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    theta = h00 * a.theta + h10 * dt * a.omega + h01 * b.theta + h11 * dt * b.omega;
    omega = h00 * a.omega + h10 * dt * a.acc + h01 * b.omega + h11 * dt * b.acc;
  }

  /// The muscles' lengthening velocities x_i' = (dl_i/dtheta) theta' at td [m/s] (eq. 3's
  /// bulk-length rates; biceps, triceps); {0, 0} with no node.
  std::array<double, 2> lengthening_velocities(const ArmGeometry<double>& arm, double td) {
    if (nodes_.empty()) return {0.0, 0.0};
    double th = 0, om = 0;
    state_at(td, th, om);
    return {biceps_path(arm, th).dl * om, triceps_path(arm, th).dl * om};
  }

 private:
  std::vector<Node> nodes_;
  std::size_t hint_ = 0;  // interval of the last look-up (the delayed time mostly advances)
};

}  // namespace armfit::detail
