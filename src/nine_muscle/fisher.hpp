// Fisher information of a parameter vector from a sensitivity matrix, and what it says about
// which parameter combinations data can determine (local, linearised identifiability).
//
// For samples y_k(q) with independent Gaussian noise of SD sigma, the Fisher information of
// q is F = S^T S / sigma^2 with S_kj = dy_k/dq_j. Its eigenvectors v are the parameter
// directions; a step of size s along v changes the fit's chi^2 by s^2 lambda, so the
// standard error of the combination v . q is 1 / sqrt(lambda) (Cramer-Rao, with all other
// combinations estimated too, since eigen-directions are uncorrelated). A combination is
// called determined when that standard error is below a threshold (in log space, 0.1: a
// 10 % change of the combination is resolved at one SD).
//
// Nothing here knows the nine-muscle model: the matrix is abstract (tests use known
// matrices); identifiability.hpp fills it from simulations.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace armfit::nine_muscle {

/// A dense row-major matrix of sensitivities: rows = samples, cols = parameters.
struct SensitivityMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> v;  ///< rows * cols entries, row-major

  SensitivityMatrix() = default;
  SensitivityMatrix(std::size_t r, std::size_t c) : rows(r), cols(c), v(r * c, 0.0) {}
  double& at(std::size_t r, std::size_t c) { return v[r * cols + c]; }
  double at(std::size_t r, std::size_t c) const { return v[r * cols + c]; }
};

/// Rows of b appended below a's (same number of columns; throws std::invalid_argument
/// otherwise): the sensitivities of two data sets measured together.
SensitivityMatrix stack_rows(const SensitivityMatrix& a, const SensitivityMatrix& b);

/// One eigen-direction of the Fisher information.
struct FisherDirection {
  double eigenvalue = 0;       ///< lambda [1/(unit of q)^2], >= 0 (clipped at 0)
  double singular_value = 0;   ///< sqrt(lambda): the singular value of S / sigma
  double se = 0;               ///< 1/sqrt(lambda) (infinity at lambda = 0) [unit of q]
  std::vector<double> vector;  ///< unit eigenvector; sign: its largest-magnitude entry > 0
  std::string label;           ///< the largest entries by name, e.g. "+0.71 kBIClong +0.70 kBICshort"
};

/// The Fisher information F = S^T S / sigma^2 and its eigen-decomposition.
struct FisherAnalysis {
  std::vector<std::string> names;          ///< parameter names, size n
  std::vector<double> fim;                 ///< F, n x n row-major
  std::vector<FisherDirection> directions; ///< by decreasing eigenvalue
  double se_threshold = 0.1;               ///< a direction is determined when se < this
  double prior_sd = 10;                    ///< SD of the weak prior of marginal_se
  int rank = 0;                            ///< number of determined directions
  /// Per parameter: its marginal standard error sqrt([(F + I/prior_sd^2)^-1]_jj), i.e.
  /// with every other parameter estimated too and a weak prior that caps it at prior_sd.
  std::vector<double> marginal_se;
  /// Per parameter: its conditional standard error 1/sqrt(F_jj), all others known.
  std::vector<double> conditional_se;

  std::size_t size() const { return names.size(); }
  double F(std::size_t i, std::size_t j) const { return fim[i * names.size() + j]; }
};

/// Eigen-analysis of F = S^T S / sigma^2 (sigma > 0; S's columns named by `names`).
/// `label_min`: entries of an eigenvector at least this large in magnitude name it (at least
/// the largest one always does). Throws std::invalid_argument on a size mismatch.
FisherAnalysis fisher_analysis(const SensitivityMatrix& S, double sigma, const std::vector<std::string>& names,
                               double se_threshold = 0.1, double prior_sd = 10, double label_min = 0.3);

/// The same from a given information matrix F (n x n row-major, symmetric).
FisherAnalysis fisher_from_information(std::vector<double> F, const std::vector<std::string>& names,
                                       double se_threshold = 0.1, double prior_sd = 10, double label_min = 0.3);

/// Sum of two analyses' information matrices (two independent data sets), re-analysed with
/// a's threshold, prior and names.
FisherAnalysis combine(const FisherAnalysis& a, const FisherAnalysis& b, double label_min = 0.3);

/// Standard errors of the combination d . q (d normalised to unit length inside):
/// conditional = 1/sqrt(d^T F d) (every direction orthogonal to d known), marginal =
/// sqrt(d^T (F + I/prior_sd^2)^-1 d) (everything estimated, weak prior).
struct DirectionError {
  double conditional = 0;
  double marginal = 0;
};
DirectionError direction_se(const FisherAnalysis& f, std::vector<double> d);

/// Angle between columns i and j of S [deg], in [0, 90] (the sign of a column does not
/// matter: 0 means collinear, i.e. the data cannot tell the two parameters apart).
double column_angle_deg(const SensitivityMatrix& S, std::size_t i, std::size_t j);

/// Angle [deg, 0-90] between two vectors of combined columns: the column combination
/// sum_j a_j S_:j against sum_j b_j S_:j.
double combination_angle_deg(const SensitivityMatrix& S, const std::vector<double>& a, const std::vector<double>& b);

/// The directions that `with` determines beyond `base`: an orthonormal basis of the part of
/// with's determined subspace orthogonal to base's determined subspace (principal vectors
/// whose component outside base's subspace exceeds 1/sqrt(2)), labelled like the
/// eigenvectors. Both analyses must have the same parameters.
std::vector<FisherDirection> new_directions(const FisherAnalysis& base, const FisherAnalysis& with,
                                            double label_min = 0.3);

/// "+0.71 a -0.70 b" from a vector and names: entries with |v_j| >= label_min (at least the
/// largest), by decreasing magnitude.
std::string label_vector(const std::vector<double>& v, const std::vector<std::string>& names, double label_min = 0.3);

}  // namespace armfit::nine_muscle
