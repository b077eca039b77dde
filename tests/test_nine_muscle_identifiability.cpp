// Identifiability of the nine-muscle model's passive parameters (src/nine_muscle/fisher.hpp,
// identifiability.hpp) and the reduction to the two-muscle model (reduction.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "nine_muscle/fisher.hpp"

using namespace armfit::nine_muscle;

namespace {

// Three columns over 50 samples: c0 = sin, c1 = 2 c0 (exactly collinear), c2 = cos-like.
SensitivityMatrix collinear_matrix() {
  SensitivityMatrix S(50, 3);
  for (std::size_t k = 0; k < 50; ++k) {
    const double t = 0.04 * static_cast<double>(k);
    S.at(k, 0) = std::sin(3 * t);
    S.at(k, 1) = 2 * std::sin(3 * t);
    S.at(k, 2) = std::cos(5 * t) + 0.3 * t;
  }
  return S;
}

}  // namespace

TEST_CASE("Fisher analysis: orthogonal columns give the analytic eigenvalues and errors",
          "[nine_muscle][identifiability]") {
  // Columns a e_0 + ... orthogonal by construction: rows 0-1 carry column 0, rows 2-4 column 1.
  SensitivityMatrix S(5, 2);
  S.at(0, 0) = 3;
  S.at(1, 0) = 4;  // |c0| = 5
  S.at(2, 1) = 0.01;
  S.at(3, 1) = 0.02;
  S.at(4, 1) = 0.02;  // |c1| = 0.03
  const double sigma = 0.5;
  const FisherAnalysis f = fisher_analysis(S, sigma, {"a", "b"}, 0.1, 10);
  REQUIRE(f.directions.size() == 2);
  CHECK(f.directions[0].eigenvalue == Approx(25 / 0.25));
  CHECK(f.directions[1].eigenvalue == Approx(0.0009 / 0.25));
  CHECK(f.directions[0].se == Approx(0.1));      // sigma / |c0|
  CHECK(f.directions[1].se == Approx(0.5 / 0.03));
  CHECK(std::abs(f.directions[0].vector[0]) == Approx(1.0));
  CHECK(f.directions[0].label == "+1.00 a");
  // se 0.1 is not < 0.1: neither direction counts as determined; at 0.2 the first does.
  CHECK(f.rank == 0);
  CHECK(fisher_analysis(S, sigma, {"a", "b"}, 0.2, 10).rank == 1);
  // Marginal errors with the weak prior: sqrt(1 / (lambda + 1/100)).
  CHECK(f.marginal_se[0] == Approx(1 / std::sqrt(100 + 0.01)));
  CHECK(f.marginal_se[1] == Approx(1 / std::sqrt(0.0036 + 0.01)));
  CHECK(f.conditional_se[1] == Approx(0.5 / 0.03));
  CHECK(column_angle_deg(S, 0, 1) == Approx(90.0));
}

TEST_CASE("Fisher analysis: two collinear columns leave one direction undetermined, recovered exactly",
          "[nine_muscle][identifiability]") {
  const SensitivityMatrix S = collinear_matrix();
  const FisherAnalysis f = fisher_analysis(S, 0.01, {"p0", "p1", "p2"});
  REQUIRE(f.directions.size() == 3);
  // The smallest eigenvalue is zero to rounding relative to the largest.
  CHECK(f.directions[2].eigenvalue <= 1e-12 * f.directions[0].eigenvalue);
  CHECK(f.rank == 2);
  // S (2, -1, 0) = 0: the null direction is (2, -1, 0)/sqrt(5), sign: largest entry positive.
  const std::vector<double>& v = f.directions[2].vector;
  CHECK(v[0] == Approx(2 / std::sqrt(5.0)).margin(1e-9));
  CHECK(v[1] == Approx(-1 / std::sqrt(5.0)).margin(1e-9));
  CHECK(v[2] == Approx(0).margin(1e-9));
  CHECK(column_angle_deg(S, 0, 1) < 1e-6);
  CHECK(column_angle_deg(S, 0, 2) > 1);
  // The difference direction: infinite conditional error, marginal error = the prior's.
  const DirectionError e = direction_se(f, {2, -1, 0});
  CHECK(e.conditional > 1e6);
  CHECK(e.marginal == Approx(f.prior_sd).epsilon(1e-6));
  // The sum direction p0 + 2 p1 (along the common column) is determined.
  CHECK(direction_se(f, {1, 2, 0}).conditional < 0.1);
  // Adding data on p1 alone determines the missing direction.
  SensitivityMatrix extra(1, 3);
  extra.at(0, 1) = 1;
  const FisherAnalysis both = fisher_analysis(stack_rows(S, extra), 0.01, f.names);
  CHECK(both.rank == 3);
  const FisherAnalysis summed = combine(f, fisher_analysis(extra, 0.01, f.names));
  CHECK(summed.rank == 3);
  CHECK(summed.directions[2].eigenvalue == Approx(both.directions[2].eigenvalue).epsilon(1e-9));
  const std::vector<FisherDirection> nd = new_directions(f, both);
  REQUIRE(nd.size() == 1);
  CHECK(std::abs(nd[0].vector[0]) == Approx(2 / std::sqrt(5.0)).margin(1e-9));
  CHECK(std::abs(nd[0].vector[1]) == Approx(1 / std::sqrt(5.0)).margin(1e-9));
}
