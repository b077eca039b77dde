// The nine-muscle inverse evaluation (src/nine_muscle/inverse.hpp; Wojnicz & Wittbrodt,
// Part II, sec. 4.2, eqs. 6-11) against forward trajectories of the model's own rhs()
// (model.hpp), integrated here by a fixed-step RK4 (h = 1e-5 s) that records alpha, its
// derivatives and every chain state; eq. 7's poles and residues against the transfer function
// solved directly from eqs. 9-10.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "armfit/nine_muscle/model.hpp"
#include "nine_muscle/inverse.hpp"

using namespace armfit::nine_muscle;

namespace {

// Three muscles with points hand-copied from data/elbow-nine-muscles.yaml (BIClong from its
// last humerus via point P8, BRA, TRIlong from its via point P3), the data's flexion axis and
// an arm hanging (gravity -y in the humerus frame). Chains: no published values; a set in the
// range of docs/rheological-chain.md's checks (m 5-10 g, K 2-3 kN/m, L 1-2 N s/m).
NineMuscleModel test_model() {
  NineMuscleModel m;
  m.k = {0.0494, 0.0366, 0.998108};
  m.J_y = 0.07;
  m.mass_moment = {0, -0.28, 0};
  m.gravity = {0, -9.81, 0};
  m.b_arm = 0.02;
  ChainParams c;
  c.m = {0.005, 0.01, 0.01, 0.01, 0.005};
  c.K = {3000, 2000, 2000, 2000, 3000};
  c.L = {2, 1, 1, 1, 2};
  MuscleSpec bic;
  bic.name = "BIClong";
  bic.path = {{{0.0167, 0.115, 0.006}, false}, {{0.00751, -0.04839, 0.02179}, true}};
  bic.chain = c;
  MuscleSpec bra;
  bra.name = "BRA";
  bra.path = {{{0.0007, 0.1165, 0.0087}, false}, {{-0.0032, -0.0239, 0.0009}, true}};
  bra.chain = c;
  bra.chain.K = {2500, 1500, 1800, 1600, 2500};
  bra.chain.L = {1.5, 0.8, 1.2, 0.9, 1.5};
  MuscleSpec tri;
  tri.name = "TRIlong";
  tri.path = {{{-0.03794, 0.06403, 0.00013}, false},
              {{-0.02353, 0.02283, 0.00022}, false},
              {{-0.0219, 0.01046, -0.00078}, true}};
  tri.chain = c;
  tri.chain.m = {0.006, 0.012, 0.011, 0.009, 0.006};
  m.muscles = {bic, bra, tri};
  return m;
}

struct Trajectory {
  double dt = 0;
  std::vector<double> alpha, omega, accel, M_ext;
  std::vector<std::vector<std::array<double, 4>>> u;     // per muscle per sample
  std::vector<std::vector<double>> tension;              // f0 + m0 u0'' per muscle per sample
  std::vector<double> gravity;                           // tau_g per sample
  std::vector<double> extra;                             // unmodelled torque per sample
};

// RK4 of rhs() with the slack rule applied at every stage (f0 = max(0, unclipped): the mode
// of each muscle is the sign of its slack_function), internal forces P(t) and an unmodelled
// torque extra(t, alpha, omega) added to alpha''. Samples every `every` steps.
Trajectory forward(const NineMuscleModel& m, const Start& st, double T, double h, int every,
                   const std::function<void(double, std::vector<InternalForces<double>>&)>& P_of_t,
                   const std::function<double(double, double, double)>& extra) {
  const std::size_t nm = m.muscles.size();
  const std::size_t n = static_cast<std::size_t>(m.state_size());
  std::vector<double> y = st.y;
  std::vector<InternalForces<double>> P(nm, InternalForces<double>{0, 0, 0, 0, 0});
  std::vector<char> taut(nm, 0);
  auto f = [&](double t, const std::vector<double>& yy, std::vector<double>& dy) {
    for (std::size_t i = 0; i < nm; ++i) taut[i] = slack_function(m, st.l0.data(), yy.data(), i) > 0 ? 1 : 0;
    if (P_of_t) P_of_t(t, P);
    Inputs<double> in;
    in.P = P.data();
    Torques<double> tq = rhs(m, st.l0.data(), taut.data(), yy.data(), in, dy.data());
    dy[1] += extra ? extra(t, yy[0], yy[1]) / tq.J_eff : 0.0;
    return tq;
  };
  Trajectory tr;
  tr.dt = h * every;
  tr.u.assign(nm, {});
  tr.tension.assign(nm, {});
  std::vector<double> k1(n), k2(n), k3(n), k4(n), tmp(n), dy(n);
  const long steps = std::lround(T / h);
  for (long s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) * h;
    if (s % every == 0) {
      const Torques<double> tq = f(t, y, dy);
      tr.alpha.push_back(y[0]);
      tr.omega.push_back(y[1]);
      tr.accel.push_back(dy[1]);
      tr.gravity.push_back(tq.gravity);
      tr.extra.push_back(extra ? extra(t, y[0], y[1]) : 0.0);
      for (std::size_t i = 0; i < nm; ++i) {
        const double* c = y.data() + 2 + chain_states * i;
        tr.u[i].push_back({c[0], c[1], c[2], c[3]});
        const PathState<double> ps = path_state(m.muscles[i].path, m.k, y[0]);
        const double u0 = ps.l - st.l0[i];
        double f0 = tendon_force(m.muscles[i].chain, c, u0, ps.dl * y[1]);
        f0 = std::max(f0, 0.0);
        tr.tension[i].push_back(f0 + m.muscles[i].chain.m[0] * (ps.dl * dy[1] + ps.d2l * y[1] * y[1]));
      }
    }
    if (s == steps) break;
    f(t, y, k1);
    for (std::size_t j = 0; j < n; ++j) tmp[j] = y[j] + 0.5 * h * k1[j];
    f(t + 0.5 * h, tmp, k2);
    for (std::size_t j = 0; j < n; ++j) tmp[j] = y[j] + 0.5 * h * k2[j];
    f(t + 0.5 * h, tmp, k3);
    for (std::size_t j = 0; j < n; ++j) tmp[j] = y[j] + h * k3[j];
    f(t + h, tmp, k4);
    for (std::size_t j = 0; j < n; ++j) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return tr;
}

double max_abs(const std::vector<double>& v, std::size_t from = 0, std::size_t to = 0) {
  if (to == 0) to = v.size();
  double r = 0;
  for (std::size_t k = from; k < to; ++k) r = std::max(r, std::abs(v[k]));
  return r;
}

constexpr double kH = 1e-5;     // RK4 step [s]
constexpr int kEvery = 20;      // samples every 2e-4 s (5 kHz)
constexpr double kT = 0.5;      // record length [s]
const double kAlpha0 = M_PI / 2;

}  // namespace

TEST_CASE("nine-muscle inverse: Savitzky-Golay is exact for cubics and lag-free", "[nine_muscle][inverse]") {
  const double dt = 1e-3;
  std::vector<double> y(60);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    y[k] = 0.3 - 2 * t + 5 * t * t - 40 * t * t * t;
  }
  const Derivatives d = savitzky_golay(y, dt, 5, 3);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    CHECK(d.value[k] == Approx(y[k]).margin(1e-12));
    CHECK(d.d1[k] == Approx(-2 + 10 * t - 120 * t * t).margin(1e-8));
    CHECK(d.d2[k] == Approx(10 - 240 * t).margin(1e-5));
  }
  // Zero phase: a sine's derivative inside the record has no lag; its amplitude is attenuated
  // by the filter's (real) frequency response, here measured against the exact cosine.
  std::vector<double> s(400);
  const double w = 2 * M_PI * 5;
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = std::sin(w * static_cast<double>(k) * dt);
  const Derivatives ds = savitzky_golay(s, dt, 5, 3);
  double num = 0, den = 0;
  for (std::size_t k = 5; k + 5 < s.size(); ++k) {
    const double c = w * std::cos(w * static_cast<double>(k) * dt);
    num += ds.d1[k] * c;
    den += c * c;
    // lag would show as an in-phase sine component
  }
  double lag = 0;
  for (std::size_t k = 5; k + 5 < s.size(); ++k) {
    const double c = w * std::cos(w * static_cast<double>(k) * dt);
    lag = std::max(lag, std::abs(ds.d1[k] - num / den * c));
  }
  CHECK(num / den == Approx(1).margin(1e-3));
  CHECK(lag < 1e-9 * w);
  // Noise gains of the centred filter (h = 5, cubic): sqrt(sum c^2) against white noise.
  const double g0 = savitzky_golay_noise_gain(dt, 5, 3, 0);
  const double g1 = savitzky_golay_noise_gain(dt, 5, 3, 1);
  const double g2 = savitzky_golay_noise_gain(dt, 5, 3, 2);
  std::printf("SG h=5 cubic noise gains: %.4f, %.4g /s * dt, %.4g /s^2 * dt^2\n", g0, g1 * dt, g2 * dt * dt);
  // Quadratic smoothing over 11 points: sum c_k^2 = c_0 = (3 (3 h^2 + 3 h - 1)) / ((2h-1)(2h+1)(2h+3)) at h=5.
  CHECK(g0 * g0 == Approx(3.0 * (3 * 25 + 15 - 1) / (9.0 * 11 * 13)).epsilon(1e-10));
  // First derivative, cubic = the odd part of a quartic fit; the linear-fit value (12/(n(n^2-1)))
  // is a lower bound (the cubic fit amplifies noise more).
  CHECK(g1 * dt > std::sqrt(12.0 / (11.0 * 120.0)));
}

TEST_CASE("nine-muscle inverse: eq. 7 poles/residues against eqs. 9-10 solved directly", "[nine_muscle][inverse]") {
  const NineMuscleModel m = test_model();
  for (const MuscleSpec& mu : m.muscles) {
    const ChainParams& c = mu.chain;
    const Eq7Modes md = chain_eq7_modes(c);
    // Transfer function x0 -> P_ext from eqs. 9-10 (paper's x, tension positive):
    // Z(s) X = e1 (L0 s + K0) X0, P_ext = -(m0 s^2 + L0 s + K0) X0 + (L0 s + K0) X1.
    auto H_direct = [&](std::complex<double> s) {
      using C = std::complex<double>;
      C Z[4][4] = {};
      for (int j = 0; j < 4; ++j) {
        Z[j][j] = c.m[j + 1] * s * s + (c.L[j] + c.L[j + 1]) * s + (c.K[j] + c.K[j + 1]);
        if (j < 3) Z[j][j + 1] = Z[j + 1][j] = -(c.L[j + 1] * s + c.K[j + 1]);
      }
      C rhsv[4] = {c.L[0] * s + c.K[0], 0, 0, 0};
      // Thomas algorithm (tridiagonal)
      C cp[4], dp[4];
      cp[0] = Z[0][1] / Z[0][0];
      dp[0] = rhsv[0] / Z[0][0];
      for (int j = 1; j < 4; ++j) {
        const C den = Z[j][j] - Z[j][j - 1] * cp[j - 1];
        cp[j] = j < 3 ? Z[j][j + 1] / den : C(0);
        dp[j] = (rhsv[j] - Z[j][j - 1] * dp[j - 1]) / den;
      }
      C X[4];
      X[3] = dp[3];
      for (int j = 2; j >= 0; --j) X[j] = dp[j] - cp[j] * X[j + 1];
      return -(c.m[0] * s * s + c.L[0] * s + c.K[0]) + (c.L[0] * s + c.K[0]) * X[0];
    };
    auto H_eq7 = [&](std::complex<double> s) {
      std::complex<double> h = md.poly.A2 * s * s + md.poly.A1 * s + md.poly.A0;
      for (int j = 0; j < chain_states; ++j) h += md.B[static_cast<std::size_t>(j)] / (s - md.s[static_cast<std::size_t>(j)]);
      return h;
    };
    double worst = 0;
    for (std::complex<double> s : {std::complex<double>(0, 1), {-3, 40}, {10, 300}, {0, 2000}, {-50, -700}, {5, 0}}) {
      worst = std::max(worst, std::abs(H_eq7(s) - H_direct(s)) / std::abs(H_direct(s)));
    }
    CHECK(worst < 1e-10);
    // chain_eq7_polynomial against the direct H alone: with A2, A1, A0 right the rest
    // R(s) = H(s) - (A2 s^2 + A1 s + A0) is strictly proper, s R(s) -> sum_j B_j (an error d in
    // A0 would add d |s| = 1e6 d here); the correction is O(|s_j| / |s|) = O(1e-3).
    const Eq7Polynomial p = chain_eq7_polynomial(c);
    const std::complex<double> big(0, 1e6);
    std::complex<double> sumB = 0;
    for (const auto& b : md.B) sumB += b;
    const std::complex<double> sR = big * (H_direct(big) - p.A2 * big * big - p.A1 * big - p.A0);
    CHECK(std::abs(sR - sumB) < 1e-2 * std::abs(sumB));
    CHECK(md.poly.A2 == p.A2);
    CHECK(md.poly.A1 == p.A1);
    CHECK(md.poly.A0 == p.A0);
    // H(0) = -(sum 1/K)^-1 (five springs in series), and every pole stable.
    CHECK(md.static_gain() == Approx(-series_stiffness(c)).epsilon(1e-10));
    int complex_pairs = 0;
    for (const auto& sj : md.s) {
      CHECK(sj.real() < 0);
      if (sj.imag() > 0) ++complex_pairs;
    }
    std::printf("%s: %d complex pole pairs, H(0) = %.6g N/m, A0 = %.6g N/m, worst |H_eq7 - H| / |H| = %.2e\n",
                mu.name.c_str(), complex_pairs, md.static_gain(), md.poly.A0, worst);
  }
}

TEST_CASE("nine-muscle inverse: passive free fall, Delta M ~ 0 and eq. 7 = state space", "[nine_muscle][inverse]") {
  const NineMuscleModel m = test_model();
  const Start st = relaxed_start(m, kAlpha0);
  const Trajectory tr = forward(m, st, kT, kH, kEvery, nullptr, nullptr);
  const double g_max = max_abs(tr.gravity);
  const std::size_t N = tr.alpha.size();
  INFO("alpha from " << tr.alpha.front() << " to " << tr.alpha.back() << " rad");

  // Exact derivatives: the only errors are the piecewise-linear input between samples.
  {
    InverseInput in;
    in.dt = tr.dt;
    in.alpha = tr.alpha;
    in.omega = tr.omega;
    in.accel = tr.accel;
    const InverseResult r = inverse_evaluation(m, st.l0, in);
    double worst_T = 0, T_max = 0;
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      for (std::size_t k = 0; k < N; ++k) worst_T = std::max(worst_T, std::abs(r.P_ext[i][k] - tr.tension[i][k]));
      T_max = std::max(T_max, max_abs(tr.tension[i]));
    }
    const double dM = max_abs(r.delta_M);
    std::printf("passive, exact derivatives: max|Delta M| = %.3e N m (max|tau_g| %.3f), tension error %.3e N of %.3f N\n",
                dM, g_max, worst_T, T_max);
    CHECK(dM < 1e-4 * g_max);
    CHECK(worst_T < 1e-4 * T_max);
    // The record crosses the slack rule: count each muscle's taut/slack switches.
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      InsertionMotion mo;
      for (std::size_t k = 0; k < N; ++k) {
        const PathState<double> ps = path_state(m.muscles[i].path, m.k, tr.alpha[k]);
        mo.u0.push_back(ps.l - st.l0[i]);
        mo.u0d.push_back(ps.dl * tr.omega[k]);
        mo.u0dd.push_back(ps.dl * tr.accel[k] + ps.d2l * tr.omega[k] * tr.omega[k]);
      }
      const ChainResponse cr = passive_chain_state_space(m.muscles[i].chain, mo, tr.dt, true);
      int switches = 0, slack_samples = 0;
      for (std::size_t k = 1; k < N; ++k) switches += cr.taut[k] != cr.taut[k - 1];
      for (std::size_t k = 0; k < N; ++k) slack_samples += !cr.taut[k];
      std::printf("%s: %d taut/slack switches, %d of %zu samples slack\n", m.muscles[i].name.c_str(), switches,
                  slack_samples, N);
      if (i == 2) CHECK(slack_samples > 0);  // the triceps shortens in the fall
    }
  }

  // Savitzky-Golay derivatives (h = 5 samples = 1 ms, cubic): Delta M is bounded by the
  // differentiator's error J_eff |alpha''_SG - alpha''| plus the chains' response to the
  // derivative errors (their tensions use alpha' through u0' = l' alpha').
  {
    const InverseResult r = passive_moment_deviation(m, st.l0, tr.alpha, tr.dt);
    double acc_err = 0, bound = 0;
    for (std::size_t k = 0; k < N; ++k) {
      acc_err = std::max(acc_err, std::abs(r.accel[k] - tr.accel[k]));
      bound = std::max(bound, r.torques[k].J_eff * std::abs(r.accel[k] - tr.accel[k]));
    }
    const double dM = max_abs(r.delta_M);
    const double dM_in = max_abs(r.delta_M, 5, N - 5);
    std::printf("passive, SG h=5: max|Delta M| = %.3e N m (interior %.3e), J_eff*max|accel err| = %.3e, accel err %.3e rad/s^2\n",
                dM, dM_in, bound, acc_err);
    CHECK(dM < 1e-2 * g_max);
    CHECK(dM < 1.5 * bound + 1e-4 * g_max);
  }

  // Eq. 7 literally against the state-space route (both linear, no clip), per muscle.
  {
    InverseOptions lin;
    lin.slack = false;
    InverseInput in;
    in.dt = tr.dt;
    in.alpha = tr.alpha;
    in.omega = tr.omega;
    in.accel = tr.accel;
    const InverseResult r = inverse_evaluation(m, st.l0, in, lin);
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      REQUIRE(r.P_p_eq7[i].size() == N);
      double diff = 0;
      for (std::size_t k = 0; k < N; ++k) diff = std::max(diff, std::abs(r.P_p_eq7[i][k] - r.P_p[i][k]));
      const double scale = max_abs(r.P_p[i]);
      std::printf("%s: eq. 7 vs state space max diff %.3e N of %.3f N (%.2e relative)\n", m.muscles[i].name.c_str(),
                  diff, scale, diff / scale);
      CHECK(diff < 1e-9 * scale);
    }
  }
}

TEST_CASE("nine-muscle inverse: stimulated biceps, internal forces and P_a recovered", "[nine_muscle][inverse]") {
  const NineMuscleModel m = test_model();
  const Start st = relaxed_start(m, kAlpha0);
  const double p_max = 15;  // [N]
  auto p_of_t = [&](double t) { return t < 0.2 ? p_max * 0.5 * (1 - std::cos(M_PI * t / 0.2)) : p_max; };
  auto P_of_t = [&](double t, std::vector<InternalForces<double>>& P) {
    const double p = p_of_t(t);
    P[0] = {p, p, p, p, p};  // BIClong, uniform activation
  };
  const Trajectory tr = forward(m, st, kT, kH, kEvery, P_of_t, nullptr);
  const std::size_t N = tr.alpha.size();
  INFO("alpha from " << tr.alpha.front() << " to " << tr.alpha.back() << " rad");

  InverseInput in;
  in.dt = tr.dt;
  in.alpha = tr.alpha;
  in.u = tr.u;
  InverseOptions opt;
  opt.half_width = 3;
  const InverseResult r = inverse_evaluation(m, st.l0, in, opt);
  const std::size_t e = 3;  // edge samples (asymmetric windows) reported separately
  double errP = 0, errP_edge = 0, errF = 0, errPa = 0, closure = 0, F_max = 0, Pa_max = 0;
  for (std::size_t k = 0; k < N; ++k) {
    const double p = p_of_t(static_cast<double>(k) * tr.dt);
    const bool edge = k < e || k + e >= N;
    for (std::size_t q = 0; q < 5; ++q) {
      double& worst = edge ? errP_edge : errP;
      worst = std::max(worst, std::abs(r.P_internal[0][k][q] - p));
    }
    if (k >= e && k + e < N) {
      for (std::size_t i = 1; i < m.muscles.size(); ++i)
        for (std::size_t q = 0; q < 5; ++q) errP = std::max(errP, std::abs(r.P_internal[i][k][q]));
      for (std::size_t i = 0; i < m.muscles.size(); ++i) errF = std::max(errF, std::abs(r.F[i][k] - tr.tension[i][k]));
      errPa = std::max(errPa, std::abs(r.P_a[0][k] - r.P_a_eq8[0][k]));
    }
    F_max = std::max(F_max, std::abs(tr.tension[0][k]));
    Pa_max = std::max(Pa_max, std::abs(r.P_a[0][k]));
    closure = std::max(closure, std::abs(r.P_ext[0][k] - r.P_p[0][k] - r.P_a[0][k]));
  }
  const double dM = max_abs(r.delta_M, e, N - e);
  std::printf("stimulated BIC (p_max %.0f N), SG h=3: internal forces err %.3e N (edges %.3e), F err %.3e N of %.2f N, "
              "P_a %.2f N, |P_a - eq.8| %.3e N, max|Delta M| %.3e N m (max|tau_g| %.3f)\n",
              p_max, errP, errP_edge, errF, F_max, Pa_max, errPa, dM, max_abs(tr.gravity));
  CHECK(errP < 1e-2 * p_max);
  CHECK(errF < 1e-3 * F_max);
  CHECK(errPa < 2e-2 * Pa_max);
  CHECK(closure < 1e-12 * F_max);
  CHECK(dM < 2e-3 * max_abs(tr.gravity));
  // The active tension is positive while the biceps pulls (physical sign; the paper's is < 0).
  CHECK(r.P_a[0][N / 2] > 0.3 * p_max);
}

TEST_CASE("nine-muscle inverse: Delta M recovers an unmodelled torque", "[nine_muscle][inverse]") {
  const NineMuscleModel m = test_model();
  const Start st = relaxed_start(m, kAlpha0);
  SECTION("constant torque") {
    const double Mc = 0.4;  // [N m], flexing
    const Trajectory tr = forward(m, st, kT, kH, kEvery, nullptr, [&](double, double, double) { return Mc; });
    const InverseResult r = passive_moment_deviation(m, st.l0, tr.alpha, tr.dt);
    const std::size_t N = tr.alpha.size();
    double worst = 0, mean = 0;
    for (std::size_t k = 5; k + 5 < N; ++k) {
      worst = std::max(worst, std::abs(r.delta_M[k] - Mc));
      mean += r.delta_M[k] / static_cast<double>(N - 10);
    }
    std::printf("constant %.2f N m: mean Delta M %.5f N m, max|Delta M - M| %.3e N m\n", Mc, mean, worst);
    CHECK(mean == Approx(Mc).epsilon(1e-3));
    CHECK(worst < 0.02 * Mc);
  }
  SECTION("Coulomb-like friction") {
    const double Mf = 0.3, w0 = 0.2;  // [N m], smoothing [rad/s]
    auto fric = [&](double, double, double omega) { return -Mf * std::tanh(omega / w0); };
    const Trajectory tr = forward(m, st, kT, kH, kEvery, nullptr, fric);
    const InverseResult r = passive_moment_deviation(m, st.l0, tr.alpha, tr.dt);
    const std::size_t N = tr.alpha.size();
    double worst = 0, rms = 0, sxy = 0, sxx = 0, syy = 0;
    for (std::size_t k = 5; k + 5 < N; ++k) {
      const double d = r.delta_M[k] - tr.extra[k];
      worst = std::max(worst, std::abs(d));
      rms += d * d;
      sxy += r.delta_M[k] * tr.extra[k];
      sxx += r.delta_M[k] * r.delta_M[k];
      syy += tr.extra[k] * tr.extra[k];
    }
    rms = std::sqrt(rms / static_cast<double>(N - 10));
    const double corr = sxy / std::sqrt(sxx * syy);
    std::printf("Coulomb %.2f N m: max|Delta M - M_f| %.3e N m, rms %.3e N m, correlation %.6f\n", Mf, worst, rms, corr);
    CHECK(corr > 0.999);
    CHECK(rms < 0.01 * Mf);
    CHECK(worst < 0.1 * Mf);  // at the reversals, where the friction turns within ~5 ms
    // Without the friction Delta M stays near zero: the deviation is the torque, not the method.
    const Trajectory tr0 = forward(m, st, kT, kH, kEvery, nullptr, nullptr);
    CHECK(max_abs(passive_moment_deviation(m, st.l0, tr0.alpha, tr0.dt).delta_M, 5, N - 5) < 0.05 * Mf);
  }
}

TEST_CASE("nine-muscle inverse: eq. 10's mass equations inverted, the free internal force", "[nine_muscle][inverse]") {
  const NineMuscleModel m = test_model();
  const ChainParams& c = m.muscles[2].chain;
  const double s[chain_states] = {0.004, 0.0031, 0.0017, 0.0009, 0.05, 0.03, -0.02, 0.01};
  const double f0 = 7.5;
  const InternalForces<double> P{3.0, 1.5, 2.4, 0.9, 1.8};
  double ds[chain_states];
  chain_derivative(c, s, f0, P, ds);
  // Generalised forces the chain sees: P11, P2 - P12, P31 - P2, P32.
  auto gen = [](const InternalForces<double>& q) {
    return std::array<double, 4>{q[0], q[2] - q[1], q[3] - q[2], q[4]};
  };
  for (InternalForceRule rule : {InternalForceRule::EqualAsPossible, InternalForceRule::MinimumNorm}) {
    const InternalForces<double> R = internal_forces(c, s, ds + 4, f0, rule);
    for (std::size_t q = 0; q < 4; ++q) CHECK(gen(R)[q] == Approx(gen(P)[q]).margin(1e-12));
    // R - P lies along the free direction (0, 1, 1, 1, 0).
    CHECK(R[0] == Approx(P[0]).margin(1e-12));
    CHECK(R[4] == Approx(P[4]).margin(1e-12));
    CHECK(R[1] - P[1] == Approx(R[2] - P[2]).margin(1e-12));
    CHECK(R[2] - P[2] == Approx(R[3] - P[3]).margin(1e-12));
    // Each rule's optimality: moving c by +-1e-3 does not lower its criterion.
    auto crit = [&](const InternalForces<double>& q) {
      double mean = 0, v = 0, n2 = 0;
      for (double x : q) mean += x / 5;
      for (double x : q) {
        v += (x - mean) * (x - mean);
        n2 += x * x;
      }
      return rule == InternalForceRule::EqualAsPossible ? v : n2;
    };
    for (double d : {-1e-3, 1e-3}) {
      InternalForces<double> Q = R;
      Q[1] += d;
      Q[2] += d;
      Q[3] += d;
      CHECK(crit(Q) > crit(R));
    }
  }
  // A uniformly activated muscle is recovered exactly by EqualAsPossible.
  const InternalForces<double> U{2.0, 2.0, 2.0, 2.0, 2.0};
  chain_derivative(c, s, f0, U, ds);
  const InternalForces<double> RU = internal_forces(c, s, ds + 4, f0, InternalForceRule::EqualAsPossible);
  for (std::size_t q = 0; q < 5; ++q) CHECK(RU[q] == Approx(2.0).margin(1e-12));
}

TEST_CASE("nine-muscle inverse: Delta M's noise is the differentiator's noise gain", "[nine_muscle][inverse]") {
  const NineMuscleModel m = test_model();
  const Start st = relaxed_start(m, kAlpha0);
  const Trajectory tr = forward(m, st, kT, kH, kEvery, nullptr, nullptr);
  const double sigma = 1e-6;  // [rad]
  std::mt19937 rng(20261218);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> noisy = tr.alpha;
  for (double& a : noisy) a += noise(rng);
  const InverseResult r0 = passive_moment_deviation(m, st.l0, tr.alpha, tr.dt);
  const InverseResult r1 = passive_moment_deviation(m, st.l0, noisy, tr.dt);
  const std::size_t N = tr.alpha.size();
  double ss = 0, expected = 0;
  std::size_t n = 0;
  for (std::size_t k = 5; k + 5 < N; ++k, ++n) {
    const double d = r1.delta_M[k] - r0.delta_M[k];
    ss += d * d;
    expected += std::pow(r0.torques[k].J_eff, 2);
  }
  const double g2 = savitzky_golay_noise_gain(tr.dt, 5, 3, 2);
  const double measured = std::sqrt(ss / static_cast<double>(n));
  const double predicted = g2 * sigma * std::sqrt(expected / static_cast<double>(n));
  std::printf("noise sigma %.1e rad at dt %.1e s: std(Delta M) %.4e N m, J_eff * g2 * sigma %.4e N m (g2 %.4g /s^2)\n",
              sigma, tr.dt, measured, predicted, g2);
  // Sample standard deviation of ~2500 correlated values: within 10 %.
  CHECK(measured == Approx(predicted).epsilon(0.1));
}

TEST_CASE("nine-muscle inverse: passive chains through the slack rule, with a known M_ext", "[nine_muscle][inverse]") {
  // Released at 30 deg and driven by a known external moment 2.5 sin(2 pi t / 0.25) N m
  // (flexion positive, passed to the inverse as M_ext): the forearm swings, the flexors and
  // the triceps lengthen and shorten in turn and switch taut/slack inside sample steps.
  const NineMuscleModel m = test_model();
  const Start st = relaxed_start(m, 30 * M_PI / 180);
  auto M_of_t = [](double t, double, double) { return 2.5 * std::sin(2 * M_PI * t / 0.25); };
  const Trajectory tr = forward(m, st, 1.0, kH, kEvery, nullptr, M_of_t);
  const std::size_t N = tr.alpha.size();
  InverseInput in;
  in.dt = tr.dt;
  in.alpha = tr.alpha;
  in.omega = tr.omega;
  in.accel = tr.accel;
  in.M_ext = tr.extra;
  const InverseResult r = inverse_evaluation(m, st.l0, in);
  double worst_T = 0, T_max = 0;
  int switches = 0;
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    for (std::size_t k = 0; k < N; ++k) worst_T = std::max(worst_T, std::abs(r.P_ext[i][k] - tr.tension[i][k]));
    T_max = std::max(T_max, max_abs(tr.tension[i]));
    for (std::size_t k = 1; k < N; ++k) switches += r.taut[i][k] != r.taut[i][k - 1];
  }
  const double amin = *std::min_element(tr.alpha.begin(), tr.alpha.end());
  const double amax = *std::max_element(tr.alpha.begin(), tr.alpha.end());
  const double dM = max_abs(r.delta_M);
  std::printf("swing: alpha %.1f..%.1f deg, taut/slack switches %d, max|Delta M| %.3e N m (max|M_ext| 2.5), "
              "tension err %.3e N of %.3f N\n",
              amin * 180 / M_PI, amax * 180 / M_PI, switches, dM, worst_T, T_max);
  CHECK(switches >= 4);
  CHECK(dM < 1e-3);
  CHECK(worst_T < 1e-3 * T_max);
  // Without M_ext the same alpha leaves the external moment as the deviation: Delta M = M_ext.
  in.M_ext.clear();
  const InverseResult r0 = inverse_evaluation(m, st.l0, in);
  double d = 0;
  for (std::size_t k = 0; k < N; ++k) d = std::max(d, std::abs(r0.delta_M[k] - tr.extra[k]));
  CHECK(d < 1e-3);
}
