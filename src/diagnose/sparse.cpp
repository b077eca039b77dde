#include "diagnose/sparse.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "diagnose/statistics.hpp"

namespace armfit {

namespace {

struct LibraryTerm {
  std::string name;
  double (*f)(double t, double theta, double omega, double alpha, const JointLimits<double>& lim);
};

const std::vector<LibraryTerm>& library() {
  static const std::vector<LibraryTerm> terms = {
      {"1", [](double, double, double, double, const JointLimits<double>&) { return 1.0; }},
      {"theta", [](double, double th, double, double, const JointLimits<double>&) { return th; }},
      {"theta^2", [](double, double th, double, double, const JointLimits<double>&) { return th * th; }},
      {"theta^3", [](double, double th, double, double, const JointLimits<double>&) { return th * th * th; }},
      {"theta'", [](double, double, double om, double, const JointLimits<double>&) { return om; }},
      {"theta'|theta'|", [](double, double, double om, double, const JointLimits<double>&) { return om * std::fabs(om); }},
      {"theta'^3", [](double, double, double om, double, const JointLimits<double>&) { return om * om * om; }},
      {"sign(theta')", [](double, double, double om, double, const JointLimits<double>&) { return std::tanh(om / 0.05); }},
      {"theta''", [](double, double, double, double a, const JointLimits<double>&) { return a; }},
      {"exp((theta - theta_lim1)/0.1) - 1 beyond the extension limit",
       [](double, double th, double, double, const JointLimits<double>& l) {
         return th > l.theta_lim1 ? std::expm1((th - l.theta_lim1) / 0.1) : 0.0;
       }},
      {"exp((theta_lim2 - theta)/0.1) - 1 beyond the flexion limit",
       [](double, double th, double, double, const JointLimits<double>& l) {
         return th < l.theta_lim2 ? std::expm1((l.theta_lim2 - th) / 0.1) : 0.0;
       }},
      {"exp(-t/0.2)", [](double t, double, double, double, const JointLimits<double>&) { return std::exp(-t / 0.2); }},
      {"t", [](double t, double, double, double, const JointLimits<double>&) { return t; }},
      {"theta' exp(-t/0.2)", [](double t, double, double om, double, const JointLimits<double>&) { return om * std::exp(-t / 0.2); }},
  };
  return terms;
}

}  // namespace

std::vector<SparseTerm> sparse_description(const ScreeningProblem& problem,
                                           const std::vector<ScreeningRows>& rows,
                                           const std::vector<std::size_t>& configs,
                                           const JointLimits<double>& limits, double n_eff,
                                           double& explained_fraction, int max_terms, double alpha) {
  explained_fraction = 0;
  std::vector<SparseTerm> out;
  // Select the rows of the chosen configurations.
  std::vector<Eigen::Index> idx;
  for (std::size_t r = 0; r < problem.row_config.size(); ++r)
    if (std::find(configs.begin(), configs.end(), problem.row_config[r]) != configs.end())
      idx.push_back(static_cast<Eigen::Index>(r));
  const auto n = static_cast<Eigen::Index>(idx.size());
  if (n < 10) return out;
  WeightedDesign d;
  d.y.resize(n);
  d.w_sqrt.resize(n);
  Eigen::MatrixXd base(n, problem.base.cols());
  const auto& lib = library();
  Eigen::MatrixXd L(n, static_cast<Eigen::Index>(lib.size()));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index r = idx[static_cast<std::size_t>(i)];
    d.y[i] = problem.design.y[r];
    d.w_sqrt[i] = problem.design.w_sqrt[r];
    base.row(i) = problem.base.row(r);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto r = static_cast<std::size_t>(idx[static_cast<std::size_t>(i)]);
    const MomentDeviation& m = *rows[problem.row_config[r]].moment;
    const std::size_t k = problem.row_sample[r];
    for (std::size_t j = 0; j < lib.size(); ++j)
      L(i, static_cast<Eigen::Index>(j)) = lib[j].f(m.t[k] - m.t.front(), m.theta[k], m.omega[k], m.alpha[k], limits);
  }
  d.total = d.y.cwiseProduct(d.w_sqrt).squaredNorm();
  std::vector<std::size_t> chosen;
  Eigen::MatrixXd X = base;
  double rss = d.rss(X);
  const double rss0 = rss;
  const double rows_per_eff = static_cast<double>(n) / std::max(n_eff, 1.0);
  for (int step = 0; step < max_terms; ++step) {
    double best_rss = rss;
    std::size_t best = lib.size();
    for (std::size_t j = 0; j < lib.size(); ++j) {
      if (std::find(chosen.begin(), chosen.end(), j) != chosen.end()) continue;
      Eigen::MatrixXd Xj(n, X.cols() + 1);
      Xj << X, L.col(static_cast<Eigen::Index>(j));
      const double r = d.rss(Xj);
      if (r < best_rss - 1e-12 * rss0) {
        best_rss = r;
        best = j;
      }
    }
    if (best == lib.size()) break;
    // F-test of the added term on effective samples (the sums of squares of correlated rows
    // overstate the information by rows / n_eff).
    const double nu = std::max(n_eff - static_cast<double>(X.cols() + 1), 1.0);
    const double F = ((rss - best_rss) / rows_per_eff) / (best_rss / rows_per_eff / nu);
    if (f_sf(F, 1, nu) > alpha) break;
    chosen.push_back(best);
    Eigen::MatrixXd Xn(n, X.cols() + 1);
    Xn << X, L.col(static_cast<Eigen::Index>(best));
    X = Xn;
    out.push_back({lib[best].name, 0.0, (rss - best_rss) / std::max(d.total, 1e-300)});
    rss = best_rss;
  }
  if (!chosen.empty()) {
    Eigen::VectorXd beta;
    d.rss(X, &beta);
    for (std::size_t i = 0; i < chosen.size(); ++i)
      out[i].coefficient = beta[base.cols() + static_cast<Eigen::Index>(i)];
    explained_fraction = (rss0 - rss) / std::max(d.total, 1e-300);
  }
  return out;
}

}  // namespace armfit
