// Identifiability of the nine-muscle model's passive parameters (src/nine_muscle/fisher.hpp,
// identifiability.hpp) and the reduction to the two-muscle model (reduction.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "io/subject_file.hpp"
#include "nine_muscle/fisher.hpp"
#include "nine_muscle/identifiability.hpp"
#include "nine_muscle/reduction.hpp"

using namespace armfit::nine_muscle;
using armfit::Experiment;
using armfit::PassiveParams;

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

const MuscleData& data() {
  static const MuscleData d = read_muscle_data(std::string(ARMFIT_SOURCE_DIR) + "/data/elbow-nine-muscles.yaml");
  return d;
}

const armfit::Subject& p1() {
  static const armfit::Subject s = armfit::load_subject(std::string(ARMFIT_SOURCE_DIR) + "/data/P1.yaml").subject;
  return s;
}

const MuscleSpec& muscle(const std::string& name) {
  for (const MuscleSpec& m : data().muscles)
    if (m.name == name) return m;
  throw std::runtime_error("no muscle " + name);
}

// A chain with distinct elements (none of the default's symmetries).
ChainParams test_chain() {
  ChainParams c;
  c.m = {0.01, 0.02, 0.03, 0.025, 0.015};
  c.K = {4000, 900, 1200, 700, 5000};
  c.L = {3, 0.8, 1.5, 0.5, 4};
  return c;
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

TEST_CASE("Lumped stiffness of a one-flexor model is K_s r^2: the static slope of its muscle torque",
          "[nine_muscle][identifiability]") {
  // One muscle with a straight path that crosses the hinge in front (a flexor), one chain.
  NineMuscleModel m;
  MuscleSpec mu;
  mu.name = "flexor";
  mu.path = {PathPoint{{0.02, 0.25, 0.0}, false}, PathPoint{{0.015, -0.04, 0.001}, true}};
  mu.chain = test_chain();
  m.muscles = {mu};
  m.k = {0.0494, 0.0366, 0.998108};
  const double Ks = series_stiffness(mu.chain);
  const std::vector<Group> groups{Group::flexor};
  for (double alpha : {0.6, 1.2, 2.0}) {
    // Independent: the chain at rest under the stretch (chain_at_rest) and the equation of
    // motion's muscle torque (rhs), differentiated by central differences about the
    // natural length l0 = l(alpha), where the moment arm's slope does not contribute.
    const double l0 = path_state(mu.path, m.k, alpha).l;
    const double h = 1e-5;
    double tq[2];
    for (int side = 0; side < 2; ++side) {
      const double a = alpha + (side ? h : -h);
      std::vector<double> y(static_cast<std::size_t>(m.state_size()), 0.0);
      y[0] = a;
      const double u0 = path_state(mu.path, m.k, a).l - l0;
      const auto s = chain_at_rest(mu.chain, u0);
      std::copy(s.begin(), s.end(), y.begin() + 2);
      const char taut = 1;
      std::vector<double> dy(y.size());
      tq[side] = rhs(m, &l0, &taut, y.data(), Inputs<double>{}, dy.data()).muscles;
    }
    const double slope = (tq[1] - tq[0]) / (2 * h);
    const double r = -path_state(mu.path, m.k, alpha).dl;
    REQUIRE(r > 0);
    CHECK(-slope == Approx(Ks * r * r).epsilon(1e-6));
    CHECK(lumped_stiffness(m, groups, Group::flexor, alpha) == Approx(Ks * r * r).epsilon(1e-12));
    CHECK(lumped_stiffness(m, groups, Group::extensor, alpha) == 0);
    CHECK(muscle_groups(m, LumpingRange{})[0] == Group::flexor);
  }
}

TEST_CASE("Series damping of a chain is its low-frequency damping: the ramp response's offset",
          "[nine_muscle][identifiability]") {
  // Drive the insertion at constant velocity v from rest; after the transients the tension
  // is K_s v t + B_s v (the O(s^2) terms of the transfer function leave no steady part).
  // Integrated with classical RK4 on chain_derivative, independent of series_damping's formula.
  const ChainParams c = test_chain();
  const double v = 0.01, dt = 2e-5, T = 3.0;
  std::array<double, chain_states> s{};
  const InternalForces<double> P{0, 0, 0, 0, 0};
  const auto f = [&](double t, const std::array<double, chain_states>& x) {
    std::array<double, chain_states> d{};
    const double f0 = tendon_force(c, x.data(), v * t, v);
    chain_derivative(c, x.data(), f0, P, d.data());
    return d;
  };
  double t = 0;
  while (t < T - 1e-12) {
    const auto k1 = f(t, s);
    std::array<double, chain_states> x{};
    for (int j = 0; j < chain_states; ++j) x[j] = s[j] + 0.5 * dt * k1[j];
    const auto k2 = f(t + 0.5 * dt, x);
    for (int j = 0; j < chain_states; ++j) x[j] = s[j] + 0.5 * dt * k2[j];
    const auto k3 = f(t + 0.5 * dt, x);
    for (int j = 0; j < chain_states; ++j) x[j] = s[j] + dt * k3[j];
    const auto k4 = f(t + dt, x);
    for (int j = 0; j < chain_states; ++j) s[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    t += dt;
  }
  const double tension = tendon_force(c, s.data(), v * t, v);
  const double offset = (tension - series_stiffness(c) * v * t) / v;
  CHECK(offset == Approx(series_damping(c)).epsilon(1e-6));
}

TEST_CASE("Reduction: two -> nine -> two is the identity; nine -> two -> nine recovers a common kappa",
          "[nine_muscle][identifiability]") {
  const MuscleData& d = data();
  const armfit::Subject& s = p1();
  const LumpingRange range = journal_range(s.limits);
  for (const PassiveParams<double>& two : {PassiveParams<double>{0.221, 207, 0.0395, 126, 1.99, 0.0361, 0.006},
                                           PassiveParams<double>{0.0724, 376, 11.9, 35.6, 1.01, 51.3, 2.79}}) {
    const NineFromTwo nine = nine_from_two(d, s, two, range);
    // Groups: the triceps heads extend, the other six flex over 30-130 deg.
    for (std::size_t i = 0; i < d.muscles.size(); ++i)
      CHECK((nine.groups[i] == Group::extensor) == (d.muscles[i].name.rfind("TRI", 0) == 0));
    const armfit::nine_muscle::NineMuscleModel m =
        make_nine_muscle_model(d, s, Experiment::extension_vertical, 0, nine.params);
    const TwoFromNine back = two_from_nine(m, nine.groups, s.arm, range, two);
    CHECK(back.params.k_m1 == Approx(two.k_m1).epsilon(1e-9));
    CHECK(back.params.k_m2 == Approx(two.k_m2).epsilon(1e-9));
    CHECK(back.params.b_m1 == Approx(two.b_m1).epsilon(1e-9));
    CHECK(back.params.b_m2 == Approx(two.b_m2).epsilon(1e-9));
    CHECK(back.params.b_arm == two.b_arm);
    CHECK(back.params.k_lim == Approx(two.k_lim).epsilon(1e-12));
  }
  // Nine with one kappa and eta per group -> two -> nine gives them back.
  NinePassiveParams p;
  const NineMuscleModel geo = make_nine_muscle_model(d, s, Experiment::extension_vertical, 0, p);
  const std::vector<Group> groups = muscle_groups(geo, range);
  for (std::size_t i = 0; i < d.muscles.size(); ++i) {
    p.kappa.push_back(groups[i] == Group::flexor ? 0.023 : 0.004);
    p.eta.push_back(groups[i] == Group::flexor ? 3e-4 : 1e-3);
  }
  const NineMuscleModel m = make_nine_muscle_model(d, s, Experiment::extension_vertical, 0, p);
  const TwoFromNine two = two_from_nine(m, groups, s.arm, range, PassiveParams<double>{0.1, 0, 0, 0, 0, 0, 0});
  const NineFromTwo again = nine_from_two(d, s, two.params, range, {}, p.w_lig * 1.0);
  CHECK(again.kappa[0] == Approx(0.023).epsilon(1e-9));
  CHECK(again.kappa[1] == Approx(0.004).epsilon(1e-9));
  CHECK(again.eta[0] == Approx(3e-4).epsilon(1e-8));
  CHECK(again.eta[1] == Approx(1e-3).epsilon(1e-8));
  CHECK(again.params.K_lig == Approx(p.K_lig).epsilon(1e-12));
}

TEST_CASE("Natural-length start: the journal muscles' natural lengths, chains at rest under the stretch",
          "[nine_muscle][identifiability]") {
  const armfit::Subject& s = p1();
  for (Group g : {Group::flexor, Group::extensor}) {
    const NaturalAngle na = natural_length_alpha(s.arm, g);
    REQUIRE(na.reached);
    const armfit::Muscle mu = g == Group::flexor ? armfit::Muscle::biceps : armfit::Muscle::triceps;
    const double theta = M_PI - na.alpha;
    CHECK(armfit::bulk_length(mu, s.arm, armfit::muscle_path(mu, s.arm, theta).l) ==
          Approx(armfit::natural_length(mu, s.arm)).margin(1e-12));
  }
  const MuscleData& d = data();
  const NineMuscleModel m = make_nine_muscle_model(d, s, Experiment::extension_vertical, 0, NinePassiveParams{});
  const std::vector<Group> groups = muscle_groups(m, journal_range(s.limits));
  const double alpha_nat[2] = {natural_length_alpha(s.arm, Group::flexor).alpha,
                               natural_length_alpha(s.arm, Group::extensor).alpha};
  const double alpha0 = M_PI / 2;  // experiment 1's start
  const Start st = natural_length_start(m, groups, alpha_nat, alpha0);
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const PathState<double> ps = path_state(m.muscles[i].path, m.k, alpha0);
    const double u0 = ps.l - st.l0[i];
    CHECK(st.l0[i] == Approx(path_state(m.muscles[i].path, m.k, alpha_nat[static_cast<int>(groups[i])]).l));
    // The tendon carries K_s u0 (stretched, taut) or nothing (slack).
    const double f0 = tendon_force(m.muscles[i].chain, st.y.data() + 2 + chain_states * i, u0, 0.0);
    if (u0 > 0) {
      CHECK(st.taut[i] == 1);
      CHECK(f0 == Approx(series_stiffness(m.muscles[i].chain) * u0).epsilon(1e-9));
    } else {
      CHECK(st.taut[i] == 0);
      CHECK(f0 == Approx(u0 * m.muscles[i].chain.K[0]).epsilon(1e-12));  // chain unloaded
    }
  }
  // At 90 deg the flexors (natural length at ~125 deg flexion) are stretched, the extensors
  // (~54 deg) too.
  for (std::size_t i = 0; i < m.muscles.size(); ++i) CHECK(st.taut[i] == 1);
}

TEST_CASE("Identifiability: two muscles of identical geometry and chain cannot be told apart",
          "[nine_muscle][identifiability][no_asan]") {
  // BIClong, an exact copy of it and TRIlong; experiment 1 at 1 kg (the flexors stretched).
  MuscleData d = data();
  const MuscleSpec bic = muscle("BIClong");
  MuscleSpec copy = bic;
  copy.name = "BICcopy";
  d.muscles = {bic, copy, muscle("TRIlong")};
  const armfit::Subject& s = p1();
  StudyProtocol p = journal_protocol(s);
  p.configurations = {p.configurations[1]};  // exp1 1kg
  StudyOptions o;
  o.threads = 2;
  std::vector<double> t;
  for (int k = 0; k <= 100; ++k) t.push_back(0.01 * k);
  // kappa 10x the default so that the flexors matter against gravity.
  NinePassiveParams nominal;
  nominal.kappa = {0.1, 0.1, 0.01};
  nominal.eta = {2e-3, 2e-3, 2e-4};
  const std::vector<double> q = to_log_vector(nominal, 3);
  int failures = 0;
  long sims = 0;
  const SensitivityMatrix S = protocol_sensitivities(d, s, p, q, 0.01, t, o, nullptr, &failures, &sims);
  REQUIRE(failures == 0);
  CHECK(sims == 1 + 2 * 9);
  const FisherAnalysis f = fisher_analysis(S, 0.01, parameter_names(d));
  const double lmax = f.directions[0].eigenvalue;
  REQUIRE(lmax > 0);
  // The columns of the two copies are the same, for kappa and for eta, up to the integrator's
  // noise in the central differences (the perturbed muscle's index changes the rounding of
  // the sums, hence CVODE's steps): measured 0.0015 and 0.0035 deg at rtol 1e-8.
  CHECK(column_angle_deg(S, 0, 1) < 0.02);
  CHECK(column_angle_deg(S, 3, 4) < 0.02);
  // Their difference directions carry no information; their sum does.
  std::vector<double> dk(9, 0.0), de(9, 0.0), sk(9, 0.0);
  dk[0] = 1, dk[1] = -1;
  de[3] = 1, de[4] = -1;
  sk[0] = 1, sk[1] = 1;
  const auto info = [&](const std::vector<double>& v) {
    double q2 = 0;
    for (std::size_t i = 0; i < 9; ++i)
      for (std::size_t j = 0; j < 9; ++j) q2 += v[i] * f.F(i, j) * v[j];
    return q2 / 2;  // |v|^2 = 2
  };
  CHECK(info(dk) < 1e-8 * lmax);
  CHECK(info(de) < 1e-8 * lmax);
  CHECK(info(sk) > 1e-3 * lmax);
  CHECK(direction_se(f, dk).marginal == Approx(f.prior_sd).epsilon(1e-3));
  // The smallest eigenvalues are that small too, and the FIM code finds those directions.
  CHECK(f.directions.back().eigenvalue < 1e-8 * lmax);
  // Results by index: one thread gives the same matrix, bit for bit.
  o.threads = 1;
  const SensitivityMatrix S1 = protocol_sensitivities(d, s, p, q, 0.01, t, o, nullptr, &failures, &sims);
  CHECK(S1.v == S.v);
}

// Not a test: the runs behind docs/nine-muscle-identifiability.md and nine-muscle-reduction.md
// (hidden; run it by its tag with ARMFIT_STUDY_OUT set, about 12 min on 2 threads of a shared
// machine). Writes into $ARMFIT_STUDY_OUT identifiability_defaults.{json,md}, identifiability_mapped.{json,md},
// reduction_P1.{json,md}; tools/nine_muscle_identifiability_figures.py draws the figures.
TEST_CASE("nine-muscle identifiability study and reduction on P1 (the docs' runs)", "[.nine_muscle_study]") {
  // Catch2 v2 lists hidden cases under a spec of exclusions only (ctest's "~[no_asan]"), so
  // the runs happen only when asked for by the variable.
  const char* env = std::getenv("ARMFIT_STUDY_OUT");
  if (!env) {
    SUCCEED("ARMFIT_STUDY_OUT not set: nothing run");
    return;
  }
  const std::string dir = env;
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
  };
  const ReductionComparison rc = compare_reduction(data(), std::string(ARMFIT_SOURCE_DIR) + "/data/P1.yaml");
  write("reduction_P1.json", rc.to_json());
  write("reduction_P1.md", rc.to_markdown());
  ReductionOptions table3;
  table3.fit_two_muscle = false;
  const ReductionComparison rt = compare_reduction(data(), std::string(ARMFIT_SOURCE_DIR) + "/data/P1.yaml", {}, table3);
  write("reduction_P1_table3.md", rt.to_markdown());
  StudyOptions o;
  o.threads = 2;
  const IdentifiabilityReport a = study_identifiability(data(), p1(), o);
  write("identifiability_defaults.json", a.to_json());
  write("identifiability_defaults.md", a.to_markdown());
  o.nominal = rc.nine.params;
  o.natural_length_start = true;
  const IdentifiabilityReport b = study_identifiability(data(), p1(), o);
  write("identifiability_mapped.json", b.to_json());
  write("identifiability_mapped.md", b.to_markdown());
  CHECK(a.journal.fisher.rank > 0);
}
