// Name: a quick screen of the catalogue (armfit/effects.hpp) against the moment deviation.
//
// A term with parameters e changes the missing torque g of inverse dynamics by
// (dg/de) de; the base model's own parameters p can shift too. So the screen is a weighted
// linear least-squares fit of dM(t) over all configurations,
//   dM ~ -(dg/dp) dp - (dg/de) de,
// the columns by central differences of the model itself (no signature is written twice),
// each sample weighted by 1 / noise(dM)^2. A candidate's score is the fraction of the
// weighted dM variance its columns explain beyond the base parameters' columns; an estimate
// outside its bounds (negative friction, say) is held at the bound.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "inverse_dynamics.hpp"

namespace armfit {

/// The rows of the weighted least-squares problems: every used sample of every configuration.
struct WeightedDesign {
  Eigen::VectorXd y;        ///< dM [N m]
  Eigen::VectorXd w_sqrt;   ///< sqrt of the weights, 1 / noise
  double total = 0;         ///< sum w y^2
  /// Weighted residual sum of squares of the least-squares fit of y on the columns X
  /// (unweighted values; rows as y); coefficients in `beta` when given.
  double rss(const Eigen::MatrixXd& X, Eigen::VectorXd* beta = nullptr) const;
};

/// Per-configuration inputs of the screen: the smoothed measured trajectory and dM.
struct ScreeningRows {
  const FitTarget* target = nullptr;
  const MomentDeviation* moment = nullptr;
};

/// One variant of a candidate (a point of its shapes' grid, shape_grid.hpp) as screened.
struct ShapeVariant {
  double score = 0;                   ///< as CandidateScore::score, with these shapes
  EffectParams<double> estimate{};    ///< the point's effects with these shapes and the term's estimate
};

struct CandidateScore {
  std::size_t effect = 0;             ///< catalogue index
  double score = 0;                   ///< fraction of the weighted dM variance explained beyond the base
  EffectParams<double> estimate{};    ///< the point's effects with this term's estimate added
  /// Its shape variants with a feasible estimate, best first (the best is score, estimate);
  /// one (the point's shapes) for a term without profiled shapes.
  std::vector<ShapeVariant> variants;
};

/// The design (rows) and the columns of the base parameters (the seven passive ones and the
/// parameters of the terms already in `point`).
struct ScreeningProblem {
  WeightedDesign design;
  Eigen::MatrixXd base;                                  ///< base columns
  std::vector<Eigen::MatrixXd> effect_columns;           ///< per catalogue term (its parameters' columns)
  /// Per catalogue term not in the point, the other points of its shapes' grid
  /// (shape_grid.hpp) and its columns there; empty for a term without profiled shapes.
  std::vector<std::vector<EffectParams<double>>> shape_points;
  std::vector<std::vector<Eigen::MatrixXd>> shape_columns;
  std::vector<std::size_t> row_config;                   ///< configuration of each row
  std::vector<std::size_t> row_sample;                   ///< its sample index in that configuration
};

/// Builds the problem; rows every `stride` samples, skipping the first and last 0.05 s of a
/// configuration (one-sided smoothing) and samples without a noise estimate; with
/// `profile_shapes` also the columns at the other points of the candidates' shape grids.
ScreeningProblem build_screening_problem(const Subject& subject, const std::vector<ScreeningRows>& rows,
                                         const ModelPoint& point, std::size_t stride = 2,
                                         bool profile_shapes = false);

/// Scores the catalogue terms not yet in `point` (those with a non-zero amplitude count as
/// in: effect_active), best first, each at the best point of its shapes' grid. Ties are
/// broken by catalogue order (and within a term by grid order).
std::vector<CandidateScore> screen_candidates(const ScreeningProblem& problem, const ModelPoint& point);

}  // namespace armfit
