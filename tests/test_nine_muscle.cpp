// The nine-muscle model's engine part (src/nine_muscle): the data file's loader, the default
// chains, the AD Jacobian, and the CVODE simulator against a conservation law and a second
// method (fixed-step RK4 with event location, written here).
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "nine_muscle/muscle_data.hpp"
#include "nine_muscle/muscle_set.hpp"
#include "nine_muscle/block_arrow_solver.hpp"
#include "nine_muscle/simulator.hpp"

namespace nm = armfit::nine_muscle;

namespace {

constexpr double deg = M_PI / 180.0;

const nm::MuscleData& data() {
  static const nm::MuscleData d = nm::read_muscle_data(nm::default_muscle_data_path());
  return d;
}

std::vector<double> grid(double duration, double rate_hz) {
  std::vector<double> t;
  const int n = static_cast<int>(std::lround(duration * rate_hz));
  for (int i = 0; i <= n; ++i) t.push_back(i / rate_hz);
  return t;
}

}  // namespace

TEST_CASE("nine-muscle data: paths give the file's own lengths and moment arms", "[nine_muscle]") {
  const nm::MuscleData& d = data();
  REQUIRE(d.muscles.size() == 9);
  CHECK(std::fabs(nm::dot(d.axis, d.axis) - 1) < 1e-14);
  CHECK(d.arm26.mass_kg == Approx(1.534315));
  for (std::size_t i = 0; i < d.muscles.size(); ++i) {
    const nm::MuscleSpec& mu = d.muscles[i];
    INFO(mu.name);
    CHECK(mu.path.front().on_forearm == false);
    CHECK(mu.path.back().on_forearm == true);
    const nm::ComputedTable& c = d.computed[i];
    REQUIRE(c.flexion_deg.size() == 4);
    for (std::size_t j = 0; j < c.flexion_deg.size(); ++j) {
      const double q = c.flexion_deg[j] * deg;
      const nm::PathState<double> ps = nm::path_state(mu.path, d.axis, q);
      INFO("flexion " << c.flexion_deg[j]);
      CHECK(std::fabs(ps.l - c.mtu_length_m[j]) < 1e-5);
      CHECK(std::fabs(-ps.dl - c.moment_arm_m[j]) < 1e-4);
      // The analytic derivatives against central differences of the length.
      const double h = 1e-5;
      const double lp = nm::path_state(mu.path, d.axis, q + h).l, lm = nm::path_state(mu.path, d.axis, q - h).l;
      CHECK(std::fabs(ps.dl - (lp - lm) / (2 * h)) < 1e-9);
      const double H = 1e-4;
      const double Lp = nm::path_state(mu.path, d.axis, q + H).l, Lm = nm::path_state(mu.path, d.axis, q - H).l;
      CHECK(std::fabs(ps.d2l - (Lp - 2 * ps.l + Lm) / (H * H)) < 1e-6);
    }
  }
}

TEST_CASE("nine-muscle simulator: a passive free fall runs and falls", "[nine_muscle]") {
  const nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), nm::NinePassiveParams{}, 0.0, 0.0);
  const nm::Start st = nm::relaxed_start(m, 90 * deg);
  // Gravity extends the hanging forearm: the flexors are lengthened (taut), the triceps slack.
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    INFO(m.muscles[i].name);
    CHECK(st.taut[i] == (m.muscles[i].name.rfind("TRI", 0) == 0 ? 0 : 1));
  }
  const std::vector<double> t = grid(0.2, 200);
  const nm::SimulationResult r = nm::simulate(m, st, t);
  REQUIRE(r.y.size() == t.size());
  // Early on the fall is that of the bare forearm: alpha'' = tau_g / J at the start.
  const double acc0 = nm::gravity_moment(m, 90 * deg) / m.J_y;
  CHECK(acc0 < 0);
  CHECK(r.y[1][0] - 90 * deg == Approx(0.5 * acc0 * t[1] * t[1]).epsilon(0.02));
  CHECK(r.y.back()[0] < 60 * deg);
  CHECK(r.steps > 0);
  CHECK(r.jac_evals > 0);
}

namespace {

// The data file's text with one line replaced (or removed, when `with` is empty), written
// to a temporary file; returns the file and the 1-based line number of the change.
std::pair<std::string, int> damaged_copy(const std::string& find, const std::string& with, const std::string& tag) {
  std::ifstream in(nm::default_muscle_data_path());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t pos = text.find(find);
  REQUIRE(pos != std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  std::string out = text;
  if (with.empty()) {
    const std::size_t bol = text.rfind('\n', pos) + 1;
    const std::size_t eol = text.find('\n', pos);
    out.erase(bol, eol - bol + 1);
  } else {
    out.replace(pos, find.size(), with);
  }
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("armfit_nine_" + tag + ".yaml");
  std::ofstream(file) << out;
  return {file.string(), line};
}

// Removes a damaged copy when its section ends, passed or failed.
struct RemoveOnExit {
  std::string file;
  ~RemoveOnExit() {
    std::error_code ec;
    std::filesystem::remove(file, ec);
  }
};

}  // namespace

TEST_CASE("nine-muscle data: a damaged file names field and line", "[nine_muscle]") {
  SECTION("missing field") {
    const auto [file, line] = damaged_copy("  max_isometric_force_N: 624.3\n", "", "missing");
    const RemoveOnExit cleanup{file};
    try {
      nm::read_muscle_data(file);
      FAIL("no error");
    } catch (const armfit::InputError& e) {
      CHECK(e.field() == "muscles.TRIlat.max_isometric_force_N");
      CHECK(e.reason() == "missing");
      CHECK(e.file() == file);
      CHECK(e.line() == 106);  // the muscle's map, "- name: TRIlat"
      (void)line;
    }
  }
  SECTION("wrong type") {
    const auto [file, line] = damaged_copy("optimal_fiber_length_m: 0.1138", "optimal_fiber_length_m: [1, 2]", "type");
    const RemoveOnExit cleanup{file};
    try {
      nm::read_muscle_data(file);
      FAIL("no error");
    } catch (const armfit::InputError& e) {
      CHECK(e.field() == "muscles.TRIlat.optimal_fiber_length_m");
      CHECK(e.line() == line);
      CHECK_THAT(e.reason(), Catch::Contains("expected a number"));
    }
  }
  SECTION("text for a number") {
    const auto [file, line] = damaged_copy("point_m: [-0.0219, 0.01046, -0.00078]", "point_m: [-0.0219, abc, -0.00078]", "text");
    const RemoveOnExit cleanup{file};
    try {
      nm::read_muscle_data(file);
      FAIL("no error");
    } catch (const armfit::InputError& e) {
      CHECK(e.field() == "muscles.TRIlat.insertion.point_m[1]");
      CHECK(e.line() == line);
    }
  }
  SECTION("axis not a unit vector") {
    const auto [file, line] = damaged_copy("unit_vector: [0.0494, 0.0366, 0.998108]", "unit_vector: [0.0494, 0.0366, 0.99]", "axis");
    const RemoveOnExit cleanup{file};
    try {
      nm::read_muscle_data(file);
      FAIL("no error");
    } catch (const armfit::InputError& e) {
      CHECK(e.field() == "frames.flexion_axis.unit_vector");
      CHECK(e.line() == line);
    }
  }
}

TEST_CASE("nine-muscle default chain: the derivation's numbers", "[nine_muscle]") {
  const nm::MuscleSpec& mu = data().muscles[0];  // TRIlat: F 624.3 N, l_opt 0.1138 m, l_ts 0.098 m
  const nm::ChainParams c = nm::default_chain(mu, 0.01, 2e-4);
  const double M = 1060 * 624.3 * 0.1138 / 0.3e6;
  CHECK(c.m[0] + c.m[1] + c.m[2] + c.m[3] + c.m[4] == Approx(M));
  const double k_m = 0.01 * 624.3 / 0.1138, k_t = 35 * 624.3 / 0.098;
  // Three belly parts in series give k_m; the tendon's two halves in series give k_t.
  CHECK(1 / (1 / c.K[1] + 1 / c.K[2] + 1 / c.K[3]) == Approx(k_m));
  CHECK(1 / (1 / c.K[1] + 1 / c.K[2] + 1 / c.K[3]) == Approx(k_m));
  CHECK(1 / (1 / c.K[0] + 1 / c.K[4]) == Approx(k_t));
  CHECK(1 / (1 / c.L[1] + 1 / c.L[2] + 1 / c.L[3]) == Approx(2e-4 * 624.3 / 0.1138));
  CHECK(c.L[0] / (2 * std::sqrt(c.K[0] * c.m[1])) == Approx(1.0));
  CHECK_THROWS_AS(nm::default_chain(mu, 0.0, 2e-4), std::invalid_argument);
}

TEST_CASE("nine-muscle chain: at rest and eq. 7's polynomial", "[nine_muscle]") {
  const nm::ChainParams c = nm::default_chain(data().muscles[6], 0.05, 3e-4);  // BRA
  const double u0 = 0.004;
  const std::array<double, nm::chain_states> s = nm::chain_at_rest(c, u0);
  const double T = nm::series_stiffness(c) * u0;
  // Every element carries the same tension, and nothing accelerates.
  CHECK(c.K[0] * (u0 - s[0]) == Approx(T));
  CHECK(c.K[1] * (s[0] - s[1]) == Approx(T));
  CHECK(c.K[2] * (s[1] - s[2]) == Approx(T));
  CHECK(c.K[3] * (s[2] - s[3]) == Approx(T));
  CHECK(c.K[4] * s[3] == Approx(T));
  std::array<double, nm::chain_states> ds{};
  const nm::InternalForces<double> none{0, 0, 0, 0, 0};
  nm::chain_derivative(c, s.data(), nm::tendon_force(c, s.data(), u0, 0.0), none, ds.data());
  for (double v : ds) CHECK(std::fabs(v) < 1e-9 * T / c.m[1]);

  // The transfer function G(s) = P_p / u0 of the force on the bone, P_p = m0 u0'' + f0, from
  // the chain's own linear system (chain_derivative on unit states), in the frequency domain:
  // (s^2 I - D s - C) U = b(s) u0 with the m1 row driven by K0 u0 + L0 s u0.
  Eigen::Matrix4d C, D;  // accelerations per displacement and per velocity, u0 = 0
  for (int j = 0; j < 8; ++j) {
    std::array<double, nm::chain_states> e{}, de{};
    e[static_cast<std::size_t>(j)] = 1;
    nm::chain_derivative(c, e.data(), nm::tendon_force(c, e.data(), 0.0, 0.0), none, de.data());
    for (int r = 0; r < 4; ++r) (j < 4 ? C(r, j) : D(r, j - 4)) = de[static_cast<std::size_t>(4 + r)];
  }
  const auto G = [&](std::complex<double> sv) {
    Eigen::Matrix4cd A = sv * sv * Eigen::Matrix4cd::Identity() - sv * D.cast<std::complex<double>>() -
                         C.cast<std::complex<double>>();
    Eigen::Vector4cd b = Eigen::Vector4cd::Zero();
    b(0) = (c.K[0] + c.L[0] * sv) / c.m[1];
    const Eigen::Vector4cd U = A.partialPivLu().solve(b);
    return c.m[0] * sv * sv + (c.K[0] + c.L[0] * sv) * (1.0 - U(0));
  };
  // Static: the series stiffness.
  CHECK(std::abs(G(0.0) - nm::series_stiffness(c)) < 1e-9 * nm::series_stiffness(c));
  // High frequency: G(s) in x0 = -u0 tends to eq. 7's A2 s^2 + A1 s + A0 (negated), the rest
  // falling like 1/s.
  const nm::Eq7Polynomial p = nm::chain_eq7_polynomial(c);
  const auto rest = [&](double w) {
    const std::complex<double> sv(0, w);
    return std::abs(G(sv) + (p.A2 * sv * sv + p.A1 * sv + p.A0));
  };
  const double r1 = rest(1e6), r2 = rest(1e7);
  CHECK(r2 < 1e-3 * std::fabs(p.A0));
  CHECK(r1 / r2 == Approx(10).epsilon(0.05));
}

namespace {

// A start at rest-length chains but moving: alpha0 [rad] with alpha' = omega0 [rad/s]; a
// muscle is taut when the motion lengthens it (its force then grows from zero).
nm::Start kicked_start(const nm::NineMuscleModel& m, double alpha0, double omega0) {
  nm::Start st = nm::relaxed_start(m, alpha0);
  st.y[1] = omega0;
  for (std::size_t i = 0; i < m.muscles.size(); ++i)
    st.taut[i] = nm::path_state(m.muscles[i].path, m.k, alpha0).dl * omega0 > 0 ? 1 : 0;
  return st;
}

// Fixed-step classical RK4 of model.hpp's rhs with event location: after each step the
// slack functions are compared with their values at the step start; where one crossed in
// the direction of its mode (taut: falling, slack: rising), the step fraction of the
// earliest crossing is bisected to 1e-13 s, the partial step to the far end taken and that
// muscle's mode flipped. Outputs land on the grid. Shares only the model with the simulator.
struct Rk4Result {
  std::vector<double> alpha;
  long switches = 0;
};
Rk4Result rk4_reference(const nm::NineMuscleModel& m, const nm::Start& st, const std::vector<double>& t_out,
                        double h) {
  const std::size_t n = st.y.size(), nmus = m.muscles.size();
  std::vector<double> y = st.y, k1(n), k2(n), k3(n), k4(n), tmp(n), yn(n);
  std::vector<char> taut = st.taut;
  const nm::Inputs<double> in;
  const auto step = [&](const std::vector<double>& y0, double dt, std::vector<double>& out) {
    nm::rhs(m, st.l0.data(), taut.data(), y0.data(), in, k1.data());
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y0[i] + 0.5 * dt * k1[i];
    nm::rhs(m, st.l0.data(), taut.data(), tmp.data(), in, k2.data());
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y0[i] + 0.5 * dt * k2[i];
    nm::rhs(m, st.l0.data(), taut.data(), tmp.data(), in, k3.data());
    for (std::size_t i = 0; i < n; ++i) tmp[i] = y0[i] + dt * k3[i];
    nm::rhs(m, st.l0.data(), taut.data(), tmp.data(), in, k4.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = y0[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  };
  const auto crossed = [&](const std::vector<double>& y1, std::size_t i) {
    const double g = nm::slack_function(m, st.l0.data(), y1.data(), i);
    return taut[i] ? g < 0 : g > 0;
  };
  Rk4Result r;
  r.alpha.push_back(y[0]);
  double t = t_out[0];
  for (std::size_t k = 1; k < t_out.size(); ++k) {
    while (t < t_out[k] - 1e-14) {
      const double dt = std::min(h, t_out[k] - t);
      step(y, dt, yn);
      int first = -1;
      double lo = 0, hi = dt;
      for (std::size_t i = 0; i < nmus; ++i) {
        if (!crossed(yn, i)) continue;
        double a = 0, b = dt;  // bisect: not crossed at a, crossed at b
        while (b - a > 1e-13) {
          const double c = 0.5 * (a + b);
          step(y, c, tmp);
          std::vector<double> yc = tmp;
          (crossed(yc, i) ? b : a) = c;
        }
        if (first < 0 || b < hi) {
          first = static_cast<int>(i);
          lo = a;
          hi = b;
        }
      }
      (void)lo;
      if (first >= 0) {
        step(y, hi, yn);
        y = yn;
        t += hi;
        taut[static_cast<std::size_t>(first)] = static_cast<char>(!taut[static_cast<std::size_t>(first)]);
        ++r.switches;
      } else {
        y = yn;
        t += dt;
      }
    }
    t = t_out[k];
    r.alpha.push_back(y[0]);
  }
  return r;
}

}  // namespace

TEST_CASE("nine-muscle Jacobian: AD against central differences of rhs", "[nine_muscle]") {
  nm::NinePassiveParams p;
  p.b_lig = 0.8;  // the ligaments' damper too
  const nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), p, M_PI / 4, 0.2);
  const nm::Start st = kicked_start(m, 70 * deg, 3.0);
  // A state with loaded, moving chains and both modes: part of a simulated motion.
  nm::SimulationOptions opt;
  opt.rtol = 1e-6;
  opt.atol = 1e-8;
  const nm::SimulationResult sim = nm::simulate(m, st, {0.0, 0.05}, opt);
  const std::vector<double> y = sim.y.back();
  std::vector<char> taut(m.muscles.size());
  for (std::size_t i = 0; i < taut.size(); ++i) taut[i] = static_cast<char>(i % 2);  // both modes
  std::vector<nm::InternalForces<double>> P(m.muscles.size());
  for (std::size_t i = 0; i < P.size(); ++i) P[i] = {1.0 + 0.1 * static_cast<double>(i), 2.0, 0.5, 1.5, 0.7};
  nm::Inputs<double> in;
  in.M_ext = 0.3;
  in.P = P.data();
  const std::size_t n = y.size();
  std::vector<double> J(n * n), fp(n), fm(n);
  nm::rhs_jacobian(m, st.l0.data(), taut.data(), y.data(), in, J.data());
  double worst = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double h = j == 0 ? 1e-6 : 1e-6 * std::max(std::fabs(y[j]), j == 1 ? 1.0 : 1e-3);
    std::vector<double> yp = y, ym = y;
    yp[j] += h;
    ym[j] -= h;
    nm::rhs(m, st.l0.data(), taut.data(), yp.data(), in, fp.data());
    nm::rhs(m, st.l0.data(), taut.data(), ym.data(), in, fm.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double fd = (fp[i] - fm[i]) / (2 * h);
      const double ad = J[j * n + i];
      // Relative 1e-6, against the entry or (for entries that vanish) 1e-9 of the row's largest.
      double row = 0;
      for (std::size_t c = 0; c < n; ++c) row = std::max(row, std::fabs(J[c * n + i]));
      const double err = std::fabs(ad - fd) / std::max(std::fabs(ad), 1e-3 * row);
      worst = std::max(worst, err);
      if (err > 1e-6) {
        INFO("row " << i << " col " << j << " AD " << ad << " FD " << fd);
        CHECK(err <= 1e-6);
      }
    }
  }
  CHECK(worst <= 1e-6);
  std::cout << "nine-muscle Jacobian: worst relative difference AD - central differences " << worst << "\n";
}

TEST_CASE("nine-muscle energy: conserved without dampers through slack/taut switches", "[nine_muscle]") {
  nm::NinePassiveParams p;
  p.kappa.assign(9, 0.2);
  p.eta.assign(9, 0.0);
  p.b_arm = 0;
  nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), p, 0.0, 0.0);
  for (nm::MuscleSpec& mu : m.muscles) mu.chain.L = {0, 0, 0, 0, 0};
  // Hanging upper arm (phi = 0), released at 90 deg flexing at 4 rad/s: the triceps stretch
  // and stop the flexion, the arm falls back through 90 deg, the flexors take over; each
  // passage switches muscles.
  const nm::Start st = kicked_start(m, 90 * deg, 4.0);
  nm::SimulationOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-12;
  opt.force_tol = 0;  // every state by rtol
  opt.max_steps = 2000000;
  opt.max_order = 5;  // at this tolerance the steps resolve the undamped chain modes (about 4e5 steps)
  const std::vector<double> t = grid(2.0, 200);
  const nm::SimulationResult r = nm::simulate(m, st, t, opt);
  const double E0 = nm::energy(m, st.l0.data(), st.taut.data(), st.y.data());
  const double scale = 0.5 * m.J_y * 16 + std::sqrt(nm::dot(m.mass_moment, m.mass_moment)) * 9.81;
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    worst = std::max(worst, std::fabs(nm::energy(m, st.l0.data(), r.taut[k].data(), r.y[k].data()) - E0));
  std::cout << "nine-muscle energy: " << r.switches << " switches, " << r.steps << " steps, max |E - E0| / scale "
            << worst / scale << " (scale " << scale << " J)\n";
  CHECK(r.switches >= 4);
  CHECK(worst <= 1e-6 * scale);
}

TEST_CASE("nine-muscle simulator: CVODE against fixed-step RK4 with event location", "[nine_muscle]") {
  nm::NinePassiveParams p;
  p.kappa.assign(9, 0.2);
  const nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), p, 0.0, 0.0);
  const nm::Start st = kicked_start(m, 90 * deg, 4.0);
  const std::vector<double> t = grid(1.0, 200);
  nm::SimulationOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.force_tol = 0;  // every state by rtol
  opt.max_steps = 2000000;
  const nm::SimulationResult r = nm::simulate(m, st, t, opt);
  const Rk4Result ref = rk4_reference(m, st, t, 1e-5);
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::fabs(r.y[k][0] - ref.alpha[k]));
  std::cout << "nine-muscle CVODE vs RK4: " << r.switches << " switches (RK4 " << ref.switches
            << "), max |alpha difference| " << worst << " rad\n";
  CHECK(r.switches >= 2);
  CHECK(r.switches == ref.switches);
  CHECK(worst < 1e-6);
}

TEST_CASE("nine-muscle model of a subject: inertia, gravity and borders from the subject", "[nine_muscle]") {
  armfit::Subject s;
  s.arm = armfit::ArmGeometry<double>{};
  s.arm.m_arm = 1.6;
  s.arm.d_arm = 0.17;
  s.arm.d_load = 0.35;
  s.arm.l_arm = 0.45;
  s.limits = {150 * deg, 50 * deg};
  s.J_listed[1.0] = 0.21;
  const nm::NineMuscleModel m =
      nm::make_nine_muscle_model(data(), s, armfit::Experiment::extension_vertical, 1.0, nm::NinePassiveParams{});
  CHECK(m.J_y == 0.21);
  // Journal theta is the included angle: the borders at alpha = pi - theta.
  CHECK(m.ligament.alpha_min == Approx(30 * deg));
  CHECK(m.ligament.alpha_max == Approx(130 * deg));
  // Hanging upper arm, forearm horizontal (alpha = 90 deg): gravity extends it with nearly the
  // full moment (m_arm d_arm + m_load d_load) g (the data's centre of mass lies 2 deg off
  // perpendicular to k only through the axis tilt).
  const double full = (1.6 * 0.17 + 1.0 * 0.35) * s.gravity;
  const double tau = nm::gravity_moment(m, 90 * deg);
  CHECK(tau < 0);
  CHECK(-tau == Approx(full).epsilon(0.01));
  // Horizontal upper arm (experiment 2): the forearm hangs at alpha = 90 deg, no moment there.
  const nm::NineMuscleModel m2 =
      nm::make_nine_muscle_model(data(), s, armfit::Experiment::flexion_horizontal, 1.0, nm::NinePassiveParams{});
  CHECK(std::fabs(nm::gravity_moment(m2, 90 * deg)) < 0.01 * full);
  CHECK(nm::gravity_moment(m2, 60 * deg) > 0);  // below the hanging position it flexes
}

TEST_CASE("nine-muscle block-arrow solver: the Newton matrix solved as a dense LU solves it", "[nine_muscle]") {
  // M = I - gamma J at a moving state with both modes and internal forces: every entry of the arrow set.
  const nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), nm::NinePassiveParams{}, M_PI / 4, 0.2);
  const nm::Start st = kicked_start(m, 70 * deg, 3.0);
  const nm::SimulationResult sim = nm::simulate(m, st, {0.0, 0.05});
  const std::vector<double>& y = sim.y.back();
  std::vector<char> taut(m.muscles.size());
  for (std::size_t i = 0; i < taut.size(); ++i) taut[i] = static_cast<char>(i % 2);
  nm::Inputs<double> in;
  const auto n = static_cast<Eigen::Index>(y.size());
  Eigen::MatrixXd J(n, n);  // column-major, as SUNDIALS' dense matrix
  nm::rhs_jacobian(m, st.l0.data(), taut.data(), y.data(), in, J.data());
  for (double gamma : {1e-5, 1e-3, 0.1}) {
    const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n) - gamma * J;
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) b(i) = std::sin(1.0 + 0.7 * static_cast<double>(i));
    const Eigen::VectorXd dense = M.partialPivLu().solve(b);
    Eigen::VectorXd x(n);
    REQUIRE(nm::block_arrow_solve(static_cast<int>(m.muscles.size()), M.data(), b.data(), x.data()));
    CHECK((x - dense).norm() <= 1e-12 * dense.norm());
    CHECK((M * x - b).norm() <= 1e-12 * b.norm());
  }
  // A singular matrix is refused, not solved.
  const Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(n), x(n);
  CHECK_FALSE(nm::block_arrow_solve(static_cast<int>(m.muscles.size()), Z.data(), b.data(), x.data()));
}

TEST_CASE("nine-muscle simulator: the block-arrow and the dense solver give the same fall", "[nine_muscle]") {
  const nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), nm::NinePassiveParams{}, 0.0, 0.0);
  const nm::Start st = nm::relaxed_start(m, 90 * deg);
  const std::vector<double> t = grid(2.0, 200);
  nm::SimulationOptions arrow;
  nm::SimulationOptions dense;
  dense.linear_solver = nm::LinearSolver::dense;
  const nm::SimulationResult a = nm::simulate(m, st, t, arrow);
  const nm::SimulationResult d = nm::simulate(m, st, t, dense);
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::fabs(a.y[k][0] - d.y[k][0]));
  // Both solve the same Newton systems to rounding: the steps may differ where rounding tips an
  // error test, the trajectories only within the tolerance.
  CHECK(worst <= 1e-5);
  CHECK(std::abs(a.steps - d.steps) <= a.steps / 10);
}

TEST_CASE("nine-muscle ligament damper: the energy lost is the damper's work", "[nine_muscle]") {
  // Every other element conservative: dE/dt = M_d alpha' exactly, so E(t) - E(0) must equal the
  // integral of the damper's power along the trajectory (a second computation, by quadrature).
  nm::NinePassiveParams p;
  p.b_lig = 0.5;
  p.b_arm = 0;
  p.K_lig = 2.0;
  nm::NineMuscleModel m = nm::make_nine_muscle_model(data(), p, 0.0, 0.0);
  for (nm::MuscleSpec& mu : m.muscles) mu.chain.L = {0, 0, 0, 0, 0};
  const nm::Start st = kicked_start(m, 20 * deg, -3.0);  // extending into the lower border
  const std::vector<double> t = grid(0.5, 20000);
  nm::SimulationOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.force_tol = 0;
  opt.max_steps = 2000000;
  const nm::SimulationResult r = nm::simulate(m, st, t, opt);
  const double E0 = nm::energy(m, st.l0.data(), st.taut.data(), st.y.data());
  double work = 0, prev = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double power = nm::ligament_damping_moment(m.ligament, r.y[k][0], r.y[k][1]) * r.y[k][1];
    if (k > 0) work += 0.5 * (power + prev) * (t[k] - t[k - 1]);
    prev = power;
  }
  const double lost = nm::energy(m, st.l0.data(), r.taut.back().data(), r.y.back().data()) - E0;
  std::cout << "nine-muscle ligament damper: energy change " << lost << " J, damper work " << work << " J\n";
  REQUIRE(work < -1e-3);  // the damper did act
  CHECK(lost == Approx(work).epsilon(1e-4));
}
