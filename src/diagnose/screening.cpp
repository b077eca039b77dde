#include "diagnose/screening.hpp"

#include <algorithm>
#include <cmath>

#include "diagnose/shape_grid.hpp"
#include "fit/optimizer.hpp"

namespace armfit {

double WeightedDesign::rss(const Eigen::MatrixXd& X, Eigen::VectorXd* beta) const {
  const Eigen::VectorXd yw = y.cwiseProduct(w_sqrt);
  if (X.cols() == 0) {
    if (beta) beta->resize(0);
    return yw.squaredNorm();
  }
  Eigen::MatrixXd Xw = w_sqrt.asDiagonal() * X;
  // Column scaling for conditioning; the coefficients are scaled back.
  Eigen::VectorXd norms = Xw.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < norms.size(); ++j)
    if (!(norms[j] > 0)) norms[j] = 1;
  Xw = Xw * norms.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Xw);
  qr.setThreshold(1e-10);
  const Eigen::VectorXd b = qr.solve(yw);
  const double r = (yw - Xw * b).squaredNorm();
  if (beta) *beta = b.cwiseQuotient(norms);
  return r;
}

namespace {

// -dg/dx by central differences, x one of the 7 passive (index < 7) or 14 effect parameters.
std::vector<double> column(const Subject& subject, const FitTarget& t, const SmoothedTrajectory& s,
                           const ModelPoint& point, std::size_t x, double h) {
  auto g_at = [&](double dx) {
    ModelPoint q = point;
    if (x < PassiveParams<>::size) {
      auto a = q.passive.as_array();
      a[x] += dx;
      q.passive = PassiveParams<double>::from_array(a);
    } else {
      auto a = q.effects.as_array();
      a[x - PassiveParams<>::size] += dx;
      q.effects = EffectParams<double>::from_array(a);
    }
    const ArmModel<double> m = make_model(subject, q.passive, t.experiment, t.load_kg, q.effects);
    return missing_torque(m, t.theta0, t.t, s);
  };
  const auto gp = g_at(h), gm = g_at(-h);
  std::vector<double> c(gp.size());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = -(gp[k] - gm[k]) / (2 * h);
  return c;
}

}  // namespace

ScreeningProblem build_screening_problem(const Subject& subject, const std::vector<ScreeningRows>& rows,
                                         const ModelPoint& point, std::size_t stride, bool profile_shapes) {
  ScreeningProblem p;
  // Which samples are used.
  std::vector<std::vector<std::size_t>> used(rows.size());
  std::size_t n_rows = 0;
  for (std::size_t c = 0; c < rows.size(); ++c) {
    const MomentDeviation& m = *rows[c].moment;
    const std::size_t N = m.t.size();
    for (std::size_t k = 0; k < N; k += stride) {
      if (m.t[k] - m.t.front() < 0.05 || m.t.back() - m.t[k] < 0.05) continue;
      if (!std::isfinite(m.dM[k]) || !(m.dM_noise[k] > 0) || !std::isfinite(m.dM_noise[k])) continue;
      used[c].push_back(k);
    }
    n_rows += used[c].size();
  }
  const auto n = static_cast<Eigen::Index>(n_rows);
  p.design.y.resize(n);
  p.design.w_sqrt.resize(n);
  p.row_config.resize(n_rows);
  p.row_sample.resize(n_rows);
  // Base columns: passive parameters and the effect parameters already active.
  std::vector<std::size_t> base_x;
  std::vector<double> base_h;
  const auto scale = typical_scale();
  for (std::size_t i = 0; i < PassiveParams<>::size; ++i) {
    base_x.push_back(i);
    base_h.push_back(0.01 * scale[i]);
  }
  const auto& cat = effect_catalogue();
  for (std::size_t e = 0; e < effect_count; ++e)
    if (effect_active(point.effects, e))
      for (std::size_t q = 0; q < cat[e].n_params; ++q) {
        base_x.push_back(PassiveParams<>::size + cat[e].params[q].index);
        base_h.push_back(0.01 * cat[e].params[q].scale);
      }
  p.base.resize(n, static_cast<Eigen::Index>(base_x.size()));
  p.effect_columns.resize(effect_count);
  for (std::size_t e = 0; e < effect_count; ++e)
    p.effect_columns[e].resize(n, static_cast<Eigen::Index>(cat[e].n_params));
  // The other grid points of the candidates' shapes (a term in the model keeps its shapes).
  p.shape_points.resize(effect_count);
  p.shape_columns.resize(effect_count);
  for (std::size_t e = 0; e < effect_count; ++e) {
    if (!profile_shapes || effect_active(point.effects, e)) continue;
    for (const EffectParams<double>& g : shape_grid(point.effects, e))
      if (!same_shapes(g, point.effects, e)) p.shape_points[e].push_back(g);
    p.shape_columns[e].assign(p.shape_points[e].size(),
                              Eigen::MatrixXd(n, static_cast<Eigen::Index>(cat[e].n_params)));
  }

  Eigen::Index row = 0;
  for (std::size_t c = 0; c < rows.size(); ++c) {
    const FitTarget& t = *rows[c].target;
    const MomentDeviation& m = *rows[c].moment;
    SmoothedTrajectory s{m.theta, m.omega, m.alpha};
    std::vector<std::vector<double>> cols;
    for (std::size_t b = 0; b < base_x.size(); ++b) cols.push_back(column(subject, t, s, point, base_x[b], base_h[b]));
    std::vector<std::vector<std::vector<double>>> ecols(effect_count);
    for (std::size_t e = 0; e < effect_count; ++e)
      for (std::size_t q = 0; q < cat[e].n_params; ++q)
        ecols[e].push_back(column(subject, t, s, point, PassiveParams<>::size + cat[e].params[q].index,
                                  0.01 * cat[e].params[q].scale));
    std::vector<std::vector<std::vector<std::vector<double>>>> scols(effect_count);
    for (std::size_t e = 0; e < effect_count; ++e)
      for (const EffectParams<double>& g : p.shape_points[e]) {
        const ModelPoint at{point.passive, g};
        scols[e].emplace_back();
        for (std::size_t q = 0; q < cat[e].n_params; ++q)
          scols[e].back().push_back(column(subject, t, s, at, PassiveParams<>::size + cat[e].params[q].index,
                                           0.01 * cat[e].params[q].scale));
      }
    for (std::size_t k : used[c]) {
      p.design.y[row] = m.dM[k];
      p.design.w_sqrt[row] = 1 / m.dM_noise[k];
      for (std::size_t b = 0; b < base_x.size(); ++b) p.base(row, static_cast<Eigen::Index>(b)) = cols[b][k];
      for (std::size_t e = 0; e < effect_count; ++e)
        for (std::size_t q = 0; q < cat[e].n_params; ++q)
          p.effect_columns[e](row, static_cast<Eigen::Index>(q)) = ecols[e][q][k];
      for (std::size_t e = 0; e < effect_count; ++e)
        for (std::size_t g = 0; g < scols[e].size(); ++g)
          for (std::size_t q = 0; q < cat[e].n_params; ++q)
            p.shape_columns[e][g](row, static_cast<Eigen::Index>(q)) = scols[e][g][q][k];
      p.row_config[static_cast<std::size_t>(row)] = c;
      p.row_sample[static_cast<std::size_t>(row)] = k;
      ++row;
    }
  }
  p.design.total = p.design.y.cwiseProduct(p.design.w_sqrt).squaredNorm();
  return p;
}

std::vector<CandidateScore> screen_candidates(const ScreeningProblem& problem, const ModelPoint& point) {
  std::vector<CandidateScore> out;
  const auto& cat = effect_catalogue();
  if (problem.design.y.size() == 0) return out;
  const double rss_base = problem.design.rss(problem.base);
  const double total = problem.design.total > 0 ? problem.design.total : 1;
  const Eigen::Index nb = problem.base.cols();
  // A term that an active term contains adds nothing (terms/registry.hpp, Containments).
  std::vector<bool> contained(effect_count, false);
  for (std::size_t e = 0; e < effect_count; ++e)
    if (effect_active(point.effects, e) && cat[e].contains < effect_count) contained[cat[e].contains] = true;
  for (std::size_t e = 0; e < effect_count; ++e) {
    if (effect_active(point.effects, e) || contained[e]) continue;
    const EffectInfo& info = cat[e];
    CandidateScore best{e, 0.0, point.effects, {}};
    // The point's shapes first, then the other grid points (screening.hpp).
    std::vector<const Eigen::MatrixXd*> columns{&problem.effect_columns[e]};
    std::vector<EffectParams<double>> shapes{point.effects};
    if (e < problem.shape_points.size())
      for (std::size_t g = 0; g < problem.shape_points[e].size(); ++g) {
        columns.push_back(&problem.shape_columns[e][g]);
        shapes.push_back(problem.shape_points[e][g]);
      }
    for (std::size_t g = 0; g < columns.size(); ++g) {
    ShapeVariant variant{0.0, shapes[g]};
    bool any_feasible = false;
    const auto current = shapes[g].as_array();
    // Every non-empty subset of the term's parameters; an estimate out of bounds makes the
    // subset infeasible (its parameter then stays at the current value, a smaller subset).
    const unsigned subsets = 1u << info.n_params;
    for (unsigned mask = 1; mask < subsets; ++mask) {
      std::vector<std::size_t> qs;
      for (std::size_t q = 0; q < info.n_params; ++q)
        if (mask & (1u << q)) qs.push_back(q);
      Eigen::MatrixXd X(problem.base.rows(), nb + static_cast<Eigen::Index>(qs.size()));
      X.leftCols(nb) = problem.base;
      for (std::size_t i = 0; i < qs.size(); ++i)
        X.col(nb + static_cast<Eigen::Index>(i)) = columns[g]->col(static_cast<Eigen::Index>(qs[i]));
      Eigen::VectorXd beta;
      const double rss = problem.design.rss(X, &beta);
      bool feasible = true;
      auto est = current;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        const EffectParameterInfo& pi = info.params[qs[i]];
        const double v = current[pi.index] + beta[nb + static_cast<Eigen::Index>(i)];
        if (!(v >= pi.lower && v <= pi.upper) || v == 0) feasible = false;
        est[pi.index] = v;
      }
      if (!feasible) continue;
      // A term containing an active one takes over its value (every experiment's slot; the
      // refit then fits it without the contained term, parameter_layout.hpp with_effect).
      if (info.contains < effect_count && effect_active(point.effects, info.contains)) {
        for (std::size_t j = 0; j < experiment_slots; ++j) est[info.contains_into + j] += est[info.contains_from];
        est[info.contains_from] = 0;
      }
      const double score = (rss_base - rss) / total;
      if (!any_feasible || score > variant.score) {
        any_feasible = true;
        variant.score = score;
        variant.estimate = EffectParams<double>::from_array(est);
      }
    }
    if (any_feasible) best.variants.push_back(variant);
    }
    std::stable_sort(best.variants.begin(), best.variants.end(),
                     [](const ShapeVariant& a, const ShapeVariant& b) { return a.score > b.score; });
    // The best variant, if it explains anything (as before: a score of 0 keeps the point's effects).
    if (!best.variants.empty() && best.variants.front().score > 0) {
      best.score = best.variants.front().score;
      best.estimate = best.variants.front().estimate;
    }
    out.push_back(best);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const CandidateScore& a, const CandidateScore& b) { return a.score > b.score; });
  return out;
}

}  // namespace armfit
