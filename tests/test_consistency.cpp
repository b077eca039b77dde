// Absorbed effects (src/diagnose/consistency): the agreement test of parameters fitted to
// groups of configurations, and the physiological-range check.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "diagnose/consistency.hpp"
#include "diagnose/statistics.hpp"

using namespace armfit;

namespace {

GroupEstimate group(const std::string& label, std::vector<double> v, std::vector<double> se) {
  GroupEstimate g;
  g.label = label;
  g.value = std::move(v);
  g.se = std::move(se);
  return g;
}

}  // namespace

TEST_CASE("agreement test: z and the Bonferroni-adjusted p of a known difference", "[consistency]") {
  PartitionTest p;
  p.partition = "load";
  p.groups = {group("0 kg", {1.0, 10.0}, {0.1, 100.0}), group("2 kg", {2.0, 12.0}, {0.1, 100.0})};
  ConsistencyCheck c;
  test_agreement(c, {p}, {"a", "b"}, {1.0, 1.0}, 0.05);
  // b is not determined in either group (SE far above its value): only a is compared.
  REQUIRE(c.comparisons == 1);
  REQUIRE(c.disagreements.size() == 1);
  const ParameterDisagreement& d = c.disagreements[0];
  CHECK(d.parameter == "a");
  CHECK(d.z == Approx(-1.0 / std::hypot(0.1, 0.1)));
  CHECK(d.p_value == Approx(2 * normal_sf(1.0 / std::hypot(0.1, 0.1))));
  CHECK_FALSE(c.consistent());
  // The same difference with SEs resting on the scatter of a few trials each: Student's t
  // with the Welch-Satterthwaite degrees of freedom (equal SEs: dof_a + dof_b).
  p.groups[0].dof = 2;
  p.groups[1].dof = 2;
  ConsistencyCheck few;
  test_agreement(few, {p}, {"a", "b"}, {1.0, 1.0}, 0.05);
  REQUIRE(few.disagreements.size() == 1);
  CHECK(few.disagreements[0].dof == Approx(4));
  CHECK(few.disagreements[0].p_value == Approx(t_sf_two_sided(1.0 / std::hypot(0.1, 0.1), 4)));
  CHECK(few.disagreements[0].p_value > 10 * d.p_value);
}

TEST_CASE("agreement test: the correction counts every comparison of every partition", "[consistency]") {
  // z = 2.5 alone: p = 0.0124 < 0.05; over 6 comparisons 0.0745, not significant.
  PartitionTest load;
  load.partition = "load";
  load.groups = {group("0 kg", {0.0}, {0.1}), group("1 kg", {0.25 * std::sqrt(2.0)}, {0.1}),
                 group("2 kg", {0.0}, {0.1})};
  PartitionTest exp;
  exp.partition = "experiment";
  exp.groups = {group("experiment 2", {0.0, 0.0, 0.0}, {0.1, 0.1, 0.1}),
                group("experiment 3", {0.0, 0.0, 0.0}, {0.1, 0.1, 0.1})};
  // The experiment groups have three parameters; the load groups one: compare on one name.
  exp.groups[0].value.resize(1);
  exp.groups[0].se.resize(1);
  exp.groups[1].value.resize(1);
  exp.groups[1].se.resize(1);
  ConsistencyCheck one;
  test_agreement(one, {load}, {"a"}, {1.0}, 0.05);
  REQUIRE(one.comparisons == 3);
  CHECK(one.disagreements.size() == 2);  // 0 kg vs 1 kg and 1 kg vs 2 kg, p = 3 x 0.0124
  ConsistencyCheck both;
  test_agreement(both, {load, exp}, {"a"}, {1.0}, 0.01);
  CHECK(both.comparisons == 4);
  CHECK(both.disagreements.empty());
  CHECK(both.min_p == Approx(4 * 2 * normal_sf(2.5)));
}

TEST_CASE("agreement test: false alarms on groups that agree stay below alpha", "[consistency]") {
  // Three load groups and two experiment groups estimating the same seven parameters with
  // unequal errors; 2000 draws.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  const std::vector<std::string> names = {"p1", "p2", "p3", "p4", "p5", "p6", "p7"};
  const std::vector<double> truth = {0.1, 380, 3.6, 40, 4, 50, 2.8};
  const std::vector<double> se = {0.01, 5, 1, 6, 1.5, 2, 0.2};
  const std::vector<double> scale = {0.1, 100, 1, 100, 1, 10, 1};
  int alarms = 0;
  const int draws = 2000;
  for (int k = 0; k < draws; ++k) {
    auto draw = [&](const std::string& label, double factor) {
      GroupEstimate g;
      g.label = label;
      for (std::size_t i = 0; i < truth.size(); ++i) {
        g.se.push_back(se[i] * factor);
        g.value.push_back(truth[i] + se[i] * factor * n01(rng));
      }
      return g;
    };
    PartitionTest load, exp;
    load.groups = {draw("0 kg", 1), draw("1 kg", 1.5), draw("2 kg", 2.5)};
    exp.groups = {draw("experiment 2", 1.2), draw("experiment 3", 0.8)};
    ConsistencyCheck c;
    test_agreement(c, {load, exp}, names, scale, 0.025);
    if (!c.disagreements.empty()) ++alarms;
  }
  // Family-wise level 0.025 (Bonferroni over 28 comparisons, nearly independent: about
  // 2.5 %); three binomial SDs of slack. Uncorrected, the same draws alarm about half the time.
  CHECK(alarms <= 0.025 * draws + 3 * std::sqrt(0.025 * 0.975 * draws));
  // The test is not vacuous: a shift of 6 SE in one parameter of one group is found.
  PartitionTest load;
  load.groups = {group("0 kg", truth, se), group("2 kg", truth, se)};
  load.groups[1].value[1] += 6 * std::hypot(se[1], se[1]);
  ConsistencyCheck c;
  test_agreement(c, {load}, names, scale, 0.025);
  REQUIRE(c.disagreements.size() == 1);
  CHECK(c.disagreements[0].parameter == "p2");
}

TEST_CASE("physiological ranges: an interval wholly outside is implausible, one that reaches in is not",
          "[consistency]") {
  double lo = 0, hi = 0;
  REQUIRE(physiological_range("k_m1", lo, hi));
  CHECK(lo == 0);
  CHECK(hi == 500);
  CHECK_FALSE(physiological_range("tau_c", lo, hi));
  const auto out = implausible_parameters({"k_m1", "k_m2", "b_m1", "tau_c"}, {"N/m", "N/m", "N s/m", "N m"},
                                          {850, 520, 40, 5}, {800, 480, 0, 4}, {900, 560, 80, 6});
  REQUIRE(out.size() == 1);  // k_m2's interval reaches into the range; b_m1 is not determined
  CHECK(out[0].parameter == "k_m1");
  CHECK(out[0].range_high == 500);
  CHECK(out[0].unit == "N/m");
}
