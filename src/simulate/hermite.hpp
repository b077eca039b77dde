// Dense output of the two-state trajectory between integrator steps: the quintic Hermite
// polynomial through the last three step ends (t_j, y_j, y'_j) of one smooth segment.
//
// It matches value and slope at each of the three step ends; on the last step its error is
// max|y^(6)| / 6! * prod (t - t_j)^2 plus the propagated errors of the node data. The
// simulator samples its output grid with it instead of CVODE's CVodeGetDky, which in the
// Debian build of SUNDIALS costs more per sample than a step's worth of this. Measured on
// the nine P1 configurations at rtol 1e-6 the samples differ from CVodeGetDky's by at most
// 1.6e-7 rad, a hundredth of the integration error. (Four step ends, degree 7, were
// further off: the older nodes' own errors are amplified.)
#pragma once

#include <array>

namespace armfit::detail {

class HermiteHistory {
 public:
  /// Forgets every node and starts with (t, y, y') (a restart of the integration).
  void reset(double t, const double* y, const double* yp) {
    n_ = 0;
    push(t, y, yp);
  }

  /// Appends the end of a step; the oldest of three goes.
  void push(double t, const double* y, const double* yp) {
    if (n_ == 3) {
      node_[0] = node_[1];
      node_[1] = node_[2];
      --n_;
    }
    node_[n_++] = {t, {y[0], y[1]}, {yp[0], yp[1]}};
    built_ = false;
  }

  /// Whether the polynomial may be used on the last step: three nodes, and the step before
  /// the last at least `rho` times as long as it. Older nodes much closer together than the
  /// last step (the short steps after a restart) would make it an extrapolation from a
  /// cluster, which amplifies the errors of the node data.
  bool usable(double rho) const {
    return n_ == 3 && node_[1].t - node_[0].t >= rho * (node_[2].t - node_[1].t);
  }

  /// The interpolated state at t (for the stated accuracy, t within the last step).
  void eval(double t, double* out) {
    if (!built_) build();
    const double da = t - node_[0].t, db = t - node_[1].t, dc = t - node_[2].t;
    for (int i = 0; i < 2; ++i) {
      const double* c = c_[i];
      out[i] = ((((c[5] * dc + c[4]) * db + c[3]) * db + c[2]) * da + c[1]) * da + c[0];
    }
  }

 private:
  struct Node {
    double t;
    double y[2];
    double yp[2];
  };

  // Newton divided differences on the doubled nodes a, a, b, b, c, c.
  void build() {
    const Node &A = node_[0], &B = node_[1], &C = node_[2];
    const double r_ab = 1.0 / (B.t - A.t), r_bc = 1.0 / (C.t - B.t), r_ac = 1.0 / (C.t - A.t);
    for (int i = 0; i < 2; ++i) {
      const double ab = (B.y[i] - A.y[i]) * r_ab, bc = (C.y[i] - B.y[i]) * r_bc;
      const double aab = (ab - A.yp[i]) * r_ab, abb = (B.yp[i] - ab) * r_ab;
      const double bbc = (bc - B.yp[i]) * r_bc, bcc = (C.yp[i] - bc) * r_bc;
      const double aabb = (abb - aab) * r_ab, abbc = (bbc - abb) * r_ac, bbcc = (bcc - bbc) * r_bc;
      const double aabbc = (abbc - aabb) * r_ac, abbcc = (bbcc - abbc) * r_ac;
      double* c = c_[i];
      c[0] = A.y[i];
      c[1] = A.yp[i];
      c[2] = aab;
      c[3] = aabb;
      c[4] = aabbc;
      c[5] = (abbcc - aabbc) * r_ac;
    }
    built_ = true;
  }

  std::array<Node, 3> node_{};
  int n_ = 0;
  bool built_ = false;
  double c_[2][6] = {};
};

}  // namespace armfit::detail
