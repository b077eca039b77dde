#include "diagnose/linearised.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace armfit {

LinearisedFit::LinearisedFit(std::vector<FitTarget> targets, SampleJacobian s, std::vector<double> x,
                             std::vector<double> lo, std::vector<double> hi)
    : targets_(std::move(targets)), s_(std::move(s)), x_(std::move(x)), lo_(std::move(lo)), hi_(std::move(hi)) {
  for (const FitTarget& t : targets_) {
    start_.push_back(rows_);
    rows_ += t.mean.size();
  }
}

std::vector<double> LinearisedFit::refit(const std::vector<std::size_t>& subset) const {
  const auto n = static_cast<Eigen::Index>(x_.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  if (!ok()) return x_;
  for (std::size_t c : subset) {
    const FitTarget& t = targets_[c];
    for (std::size_t k = 0; k < t.mean.size(); ++k) {
      const std::size_t row = start_[c] + k;
      const double r = t.mean[k] - s_.base[row];
      if (!std::isfinite(r)) continue;
      Eigen::VectorXd j(n);
      for (Eigen::Index i = 0; i < n; ++i) j[i] = s_.at(row, static_cast<std::size_t>(i));
      A.noalias() += j * j.transpose();
      g += j * r;
    }
  }
  // Bounded least squares by an active set: a parameter whose step leaves its bounds is held
  // at the bound and the others re-solved (A_FF d_F = g_F - A_FB d_B), until none leaves.
  Eigen::VectorXd step = Eigen::VectorXd::Zero(n);
  std::vector<bool> held(x_.size(), false);
  for (Eigen::Index pass = 0; pass <= n; ++pass) {
    std::vector<Eigen::Index> f;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!held[static_cast<std::size_t>(i)]) f.push_back(i);
    const auto m = static_cast<Eigen::Index>(f.size());
    Eigen::MatrixXd Aff(m, m);
    Eigen::VectorXd rhs(m);
    for (Eigen::Index a = 0; a < m; ++a) {
      rhs[a] = g[f[static_cast<std::size_t>(a)]];
      for (Eigen::Index i = 0; i < n; ++i)
        if (held[static_cast<std::size_t>(i)]) rhs[a] -= A(f[static_cast<std::size_t>(a)], i) * step[i];
      for (Eigen::Index b = 0; b < m; ++b) Aff(a, b) = A(f[static_cast<std::size_t>(a)], f[static_cast<std::size_t>(b)]);
    }
    Eigen::VectorXd d = Eigen::VectorXd::Zero(m);
    if (m > 0) {
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Aff);
      const Eigen::VectorXd ev = eig.eigenvalues();
      const double cutoff = ev.maxCoeff() * linearised_cutoff;
      for (Eigen::Index k = 0; k < ev.size(); ++k)
        if (ev[k] > cutoff) d += eig.eigenvectors().col(k) * (eig.eigenvectors().col(k).dot(rhs) / ev[k]);
    }
    bool left = false;
    for (Eigen::Index a = 0; a < m; ++a) {
      const auto i = static_cast<std::size_t>(f[static_cast<std::size_t>(a)]);
      step[f[static_cast<std::size_t>(a)]] = d[a];
      const double v = x_[i] + d[a];
      if (v < lo_[i] || v > hi_[i]) {
        held[i] = true;
        step[f[static_cast<std::size_t>(a)]] = std::clamp(v, lo_[i], hi_[i]) - x_[i];
        left = true;
      }
    }
    if (!left) break;
  }
  std::vector<double> out = x_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    out[u] = std::clamp(x_[u] + step[i], lo_[u], hi_[u]);
  }
  return out;
}

double LinearisedFit::predicted_mae(std::size_t c, const std::vector<double>& x_new) const {
  const FitTarget& t = targets_[c];
  double sum = 0;
  for (std::size_t k = 0; k < t.mean.size(); ++k) {
    const std::size_t row = start_[c] + k;
    double f = s_.base[row];
    for (std::size_t i = 0; i < x_.size(); ++i) f += s_.at(row, i) * (x_new[i] - x_[i]);
    sum += std::abs(t.mean[k] - f);
  }
  return t.mean.empty() ? 0.0 : sum / static_cast<double>(t.mean.size());
}

std::vector<double> LinearisedFit::leave_one_out() const {
  std::vector<double> out;
  for (std::size_t c = 0; c < targets_.size(); ++c) {
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < targets_.size(); ++i)
      if (i != c) others.push_back(i);
    out.push_back(predicted_mae(c, refit(others)));
  }
  return out;
}

VectorUncertainty LinearisedFit::subset_uncertainty(const std::vector<std::size_t>& subset,
                                                    const std::vector<double>& x_new) const {
  std::vector<FitTarget> targets;
  SampleJacobian s;
  s.ok = s_.ok;
  s.cols = x_.size();
  for (std::size_t c : subset) {
    targets.push_back(targets_[c]);
    for (std::size_t k = 0; k < targets_[c].mean.size(); ++k) {
      const std::size_t row = start_[c] + k;
      double f = s_.base[row];
      for (std::size_t i = 0; i < x_.size(); ++i) f += s_.at(row, i) * (x_new[i] - x_[i]);
      s.base.push_back(f);
    }
  }
  s.rows = s.base.size();
  s.J.assign(s.rows * s.cols, 0.0);
  for (std::size_t i = 0; i < s.cols; ++i) {
    std::size_t r = 0;
    for (std::size_t c : subset)
      for (std::size_t k = 0; k < targets_[c].mean.size(); ++k) s.J[i * s.rows + r++] = s_.at(start_[c] + k, i);
  }
  return uncertainty_from_jacobian(targets, s);
}

}  // namespace armfit
