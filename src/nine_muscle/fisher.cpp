#include "fisher.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace armfit::nine_muscle {

namespace {

Eigen::MatrixXd to_eigen(const std::vector<double>& F, std::size_t n) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = F[i * n + j];
  return M;
}

Eigen::MatrixXd columns_of(const SensitivityMatrix& S) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(S.rows), static_cast<Eigen::Index>(S.cols));
  for (std::size_t r = 0; r < S.rows; ++r)
    for (std::size_t c = 0; c < S.cols; ++c) M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = S.at(r, c);
  return M;
}

// Sign convention: the largest-magnitude entry positive (ties: the first).
void fix_sign(std::vector<double>& v) {
  std::size_t big = 0;
  for (std::size_t j = 1; j < v.size(); ++j)
    if (std::abs(v[j]) > std::abs(v[big])) big = j;
  if (!v.empty() && v[big] < 0)
    for (double& x : v) x = -x;
}

double angle_of(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double na = a.norm(), nb = b.norm();
  if (na == 0 || nb == 0) return 90.0;
  const double c = std::min(1.0, std::abs(a.dot(b)) / (na * nb));
  // acos loses accuracy near 0; use atan2 of the sine (the rejection's norm) and cosine.
  const Eigen::VectorXd rej = b / nb - (a / na) * ((a / na).dot(b / nb));
  return std::atan2(rej.norm(), c) * 180.0 / M_PI;
}

}  // namespace

SensitivityMatrix stack_rows(const SensitivityMatrix& a, const SensitivityMatrix& b) {
  if (a.rows == 0) return b;
  if (b.rows == 0) return a;
  if (a.cols != b.cols) throw std::invalid_argument("stack_rows: column counts differ");
  SensitivityMatrix out(a.rows + b.rows, a.cols);
  std::copy(a.v.begin(), a.v.end(), out.v.begin());
  std::copy(b.v.begin(), b.v.end(), out.v.begin() + static_cast<std::ptrdiff_t>(a.v.size()));
  return out;
}

std::string label_vector(const std::vector<double>& v, const std::vector<std::string>& names, double label_min) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return std::abs(v[a]) > std::abs(v[b]); });
  std::string out;
  for (std::size_t n = 0; n < idx.size(); ++n) {
    const std::size_t j = idx[n];
    if (n > 0 && std::abs(v[j]) < label_min) break;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%+.2f %s", out.empty() ? "" : " ", v[j], j < names.size() ? names[j].c_str() : "?");
    out += buf;
  }
  return out;
}

FisherAnalysis fisher_from_information(std::vector<double> F, const std::vector<std::string>& names,
                                       double se_threshold, double prior_sd, double label_min) {
  const std::size_t n = names.size();
  if (F.size() != n * n) throw std::invalid_argument("fisher_from_information: F is not n x n for the names given");
  // Symmetrise (rounding in a sum of products).
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) F[i * n + j] = F[j * n + i] = 0.5 * (F[i * n + j] + F[j * n + i]);
  FisherAnalysis out;
  out.names = names;
  out.fim = F;
  out.se_threshold = se_threshold;
  out.prior_sd = prior_sd;
  const Eigen::MatrixXd M = to_eigen(F, n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
  if (es.info() != Eigen::Success) throw std::runtime_error("fisher_from_information: eigen-decomposition failed");
  // Eigen sorts ascending; we report descending.
  for (Eigen::Index k = static_cast<Eigen::Index>(n) - 1; k >= 0; --k) {
    FisherDirection d;
    d.eigenvalue = std::max(0.0, es.eigenvalues()(k));
    d.singular_value = std::sqrt(d.eigenvalue);
    d.se = d.eigenvalue > 0 ? 1.0 / d.singular_value : std::numeric_limits<double>::infinity();
    d.vector.resize(n);
    for (std::size_t j = 0; j < n; ++j) d.vector[j] = es.eigenvectors()(static_cast<Eigen::Index>(j), k);
    fix_sign(d.vector);
    d.label = label_vector(d.vector, names, label_min);
    if (d.se < se_threshold) ++out.rank;
    out.directions.push_back(std::move(d));
  }
  Eigen::MatrixXd R = M;
  R.diagonal().array() += 1.0 / (prior_sd * prior_sd);
  const Eigen::MatrixXd C = R.ldlt().solve(Eigen::MatrixXd::Identity(M.rows(), M.cols()));
  out.marginal_se.resize(n);
  out.conditional_se.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    out.marginal_se[j] = std::sqrt(std::max(0.0, C(jj, jj)));
    out.conditional_se[j] = M(jj, jj) > 0 ? 1.0 / std::sqrt(M(jj, jj)) : std::numeric_limits<double>::infinity();
  }
  return out;
}

FisherAnalysis fisher_analysis(const SensitivityMatrix& S, double sigma, const std::vector<std::string>& names,
                               double se_threshold, double prior_sd, double label_min) {
  if (S.cols != names.size()) throw std::invalid_argument("fisher_analysis: S has another number of columns than names");
  if (!(sigma > 0)) throw std::invalid_argument("fisher_analysis: sigma must be > 0");
  const Eigen::MatrixXd A = columns_of(S) / sigma;
  const Eigen::MatrixXd F = A.transpose() * A;
  const std::size_t n = names.size();
  std::vector<double> f(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) f[i * n + j] = F(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  return fisher_from_information(std::move(f), names, se_threshold, prior_sd, label_min);
}

FisherAnalysis combine(const FisherAnalysis& a, const FisherAnalysis& b, double label_min) {
  if (a.fim.size() != b.fim.size()) throw std::invalid_argument("combine: different parameter counts");
  std::vector<double> F(a.fim.size());
  for (std::size_t k = 0; k < F.size(); ++k) F[k] = a.fim[k] + b.fim[k];
  return fisher_from_information(std::move(F), a.names, a.se_threshold, a.prior_sd, label_min);
}

DirectionError direction_se(const FisherAnalysis& f, std::vector<double> d) {
  const std::size_t n = f.size();
  if (d.size() != n) throw std::invalid_argument("direction_se: direction of another size");
  double norm = 0;
  for (double x : d) norm += x * x;
  norm = std::sqrt(norm);
  if (norm == 0) throw std::invalid_argument("direction_se: zero direction");
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) v(static_cast<Eigen::Index>(j)) = d[j] / norm;
  const Eigen::MatrixXd M = to_eigen(f.fim, n);
  DirectionError e;
  const double q = v.dot(M * v);
  e.conditional = q > 0 ? 1.0 / std::sqrt(q) : std::numeric_limits<double>::infinity();
  Eigen::MatrixXd R = M;
  R.diagonal().array() += 1.0 / (f.prior_sd * f.prior_sd);
  e.marginal = std::sqrt(std::max(0.0, v.dot(R.ldlt().solve(v))));
  return e;
}

double column_angle_deg(const SensitivityMatrix& S, std::size_t i, std::size_t j) {
  if (i >= S.cols || j >= S.cols) throw std::invalid_argument("column_angle_deg: column out of range");
  const Eigen::MatrixXd M = columns_of(S);
  return angle_of(M.col(static_cast<Eigen::Index>(i)), M.col(static_cast<Eigen::Index>(j)));
}

double combination_angle_deg(const SensitivityMatrix& S, const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != S.cols || b.size() != S.cols) throw std::invalid_argument("combination_angle_deg: size mismatch");
  const Eigen::MatrixXd M = columns_of(S);
  const Eigen::VectorXd va = M * Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.size()));
  const Eigen::VectorXd vb = M * Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
  return angle_of(va, vb);
}

std::vector<FisherDirection> new_directions(const FisherAnalysis& base, const FisherAnalysis& with, double label_min) {
  const std::size_t n = base.size();
  if (with.size() != n) throw std::invalid_argument("new_directions: different parameter counts");
  const auto basis = [n](const FisherAnalysis& f) {
    Eigen::MatrixXd B(static_cast<Eigen::Index>(n), f.rank);
    for (int k = 0; k < f.rank; ++k)
      for (std::size_t j = 0; j < n; ++j) B(static_cast<Eigen::Index>(j), k) = f.directions[static_cast<std::size_t>(k)].vector[j];
    return B;
  };
  const Eigen::MatrixXd Ub = basis(base), Uw = basis(with);
  std::vector<FisherDirection> out;
  if (Uw.cols() == 0) return out;
  // Component of with's subspace outside base's: P = (I - Ub Ub^T) Uw; its left singular
  // vectors with singular value > 1/sqrt(2) are directions mostly new.
  const Eigen::MatrixXd P = Uw - Ub * (Ub.transpose() * Uw);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(P, Eigen::ComputeThinU);
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
    const double s = svd.singularValues()(k);
    if (s <= 1.0 / std::sqrt(2.0)) continue;
    FisherDirection d;
    d.vector.resize(n);
    for (std::size_t j = 0; j < n; ++j) d.vector[j] = svd.matrixU()(static_cast<Eigen::Index>(j), k);
    fix_sign(d.vector);
    // Its information in `with` and the resulting standard error.
    const Eigen::MatrixXd M = to_eigen(with.fim, n);
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(d.vector.data(), static_cast<Eigen::Index>(n));
    d.eigenvalue = std::max(0.0, v.dot(M * v));
    d.singular_value = std::sqrt(d.eigenvalue);
    d.se = d.eigenvalue > 0 ? 1.0 / d.singular_value : std::numeric_limits<double>::infinity();
    d.label = label_vector(d.vector, with.names, label_min);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace armfit::nine_muscle
