// The inverse evaluation of the nine-muscle model (Wojnicz & Wittbrodt, Part II, sec. 4.2) and
// Delta M (eq. 11). See inverse.hpp and docs/nine-muscle-inverse.md.
#include "inverse.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace armfit::nine_muscle {
namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using Mat8 = Eigen::Matrix<double, chain_states, chain_states>;
using Vec8 = Eigen::Matrix<double, chain_states, 1>;

// --- Savitzky-Golay weights -------------------------------------------------------------------

// Weights w (size n = 2h+1) such that sum_k w_k y_{first+k} is the deriv-th derivative (per
// sample^deriv) at sample offset tau_e from the window's centre of the least-squares polynomial
// of degree `order` through the window.
Vec sg_weights(int half_width, int order, int deriv, double tau_e) {
  const int n = 2 * half_width + 1;
  Mat V(n, order + 1);
  for (int k = 0; k < n; ++k) {
    const double tau = k - half_width;
    double p = 1;
    for (int q = 0; q <= order; ++q) {
      V(k, q) = p;
      p *= tau;
    }
  }
  Vec e = Vec::Zero(order + 1);
  for (int q = deriv; q <= order; ++q) {
    double f = 1;
    for (int r = 0; r < deriv; ++r) f *= q - r;
    e(q) = f * std::pow(tau_e, q - deriv);
  }
  // w^T = e^T (V^T V)^-1 V^T
  const Mat VtV = V.transpose() * V;
  const Vec x = VtV.ldlt().solve(e);
  return V * x;
}

void check_sg(double dt, int half_width, int order) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("savitzky_golay: dt must be > 0");
  if (half_width < 1) throw std::invalid_argument("savitzky_golay: half_width must be >= 1");
  if (order < 2 || order > 2 * half_width)
    throw std::invalid_argument("savitzky_golay: order must be in [2, 2 half_width]");
}

// --- chain matrices (elongation coordinates, chain.hpp) ---------------------------------------

// A of s' = A s (+ inputs) for the chain; with the tendon K0||L0 when taut, without when slack.
Mat8 chain_matrix(const ChainParams& c, bool taut) {
  Mat8 A = Mat8::Zero();
  for (int j = 0; j < 4; ++j) A(j, 4 + j) = 1;
  // Build column by column from chain_derivative with unit states, P = 0, f0 = -K0 u1 - L0 u1'.
  for (int col = 0; col < chain_states; ++col) {
    double s[chain_states] = {0, 0, 0, 0, 0, 0, 0, 0};
    s[col] = 1;
    const double f0 = taut ? tendon_force(c, s, 0.0, 0.0) : 0.0;
    const InternalForces<double> none{0, 0, 0, 0, 0};
    double ds[chain_states];
    chain_derivative(c, s, f0, none, ds);
    for (int row = 4; row < chain_states; ++row) A(row, col) = ds[row];
  }
  return A;
}

// g of the derivative-free state z = s - g u0 (g = (L0/m1) e_{u1'}) and b_z = A g + (K0/m1) e_{u1'}.
Vec8 chain_g(const ChainParams& c) {
  Vec8 g = Vec8::Zero();
  g(4) = c.L[0] / c.m[1];
  return g;
}
Vec8 chain_bz(const ChainParams& c, const Mat8& A_taut) {
  Vec8 b0 = Vec8::Zero();
  b0(4) = c.K[0] / c.m[1];
  return A_taut * chain_g(c) + b0;
}

// exp of the augmented matrix [[A h, b h, 0], [0, 0, h], [0, 0, 0]] (piecewise-linear input):
// z(h) = Phi z0 + G0 a + G1 b for the input a + b tau.
struct LinearInputStep {
  Mat8 Phi;
  Vec8 G0, G1;
};
LinearInputStep linear_input_step(const Mat8& A, const Vec8& b, double h) {
  Mat M = Mat::Zero(10, 10);
  M.topLeftCorner(8, 8) = A * h;
  M.block(0, 8, 8, 1) = b * h;
  M(8, 9) = h;
  const Mat E = M.exp();
  LinearInputStep st;
  st.Phi = E.topLeftCorner(8, 8);
  st.G0 = E.block(0, 8, 8, 1);
  st.G1 = E.block(0, 9, 8, 1);
  return st;
}

// Unclipped tendon force for state s, elongation u0 and elongation rate u0d.
double unclipped_f0(const ChainParams& c, const Vec8& s, double u0, double u0d) {
  return c.K[0] * (u0 - s(0)) + c.L[0] * (u0d - s(4));
}

// One chain advanced over [0, h] in one mode for u0 = a + slope tau; returns s(h).
struct ChainStepper {
  const ChainParams& c;
  Mat8 A_taut, A_slack;
  Vec8 g, bz;
  LinearInputStep taut_h, slack_h;
  double h;
  ChainStepper(const ChainParams& cp, double dt) : c(cp), h(dt) {
    A_taut = chain_matrix(c, true);
    A_slack = chain_matrix(c, false);
    g = chain_g(c);
    bz = chain_bz(c, A_taut);
    taut_h = linear_input_step(A_taut, bz, h);
    slack_h = linear_input_step(A_slack, Vec8::Zero(), h);
  }
  static Vec8 apply(const LinearInputStep& st, const Vec8& z, double a, double slope) {
    return st.Phi * z + st.G0 * a + st.G1 * slope;
  }
  // Advance s over a sub-interval of length tau (tau == h uses the stored exponentials).
  Vec8 advance(const Vec8& s, bool taut, double a, double slope, double tau) const {
    const bool full = tau == h;
    if (taut) {
      const LinearInputStep st = full ? taut_h : linear_input_step(A_taut, bz, tau);
      const Vec8 z = s - g * a;
      return apply(st, z, a, slope) + g * (a + slope * tau);
    }
    const LinearInputStep st = full ? slack_h : linear_input_step(A_slack, Vec8::Zero(), tau);
    return st.Phi * s;
  }
};

// Generalised-force input of the chain for the five internal forces (chain_derivative).
Eigen::Matrix<double, chain_states, 5> internal_force_input(const ChainParams& c) {
  Eigen::Matrix<double, chain_states, 5> G = Eigen::Matrix<double, chain_states, 5>::Zero();
  G(4, 0) = -1.0 / c.m[1];
  G(5, 1) = 1.0 / c.m[2];
  G(5, 2) = -1.0 / c.m[2];
  G(6, 2) = 1.0 / c.m[3];
  G(6, 3) = -1.0 / c.m[3];
  G(7, 4) = 1.0 / c.m[4];
  return G;
}

std::complex<double> phi1(std::complex<double> z) {  // (e^z - 1)/z
  if (std::abs(z) < 1e-3) return 1.0 + z / 2.0 + z * z / 6.0 + z * z * z / 24.0;
  return (std::exp(z) - 1.0) / z;
}
std::complex<double> phi2(std::complex<double> z) {  // (e^z - 1 - z)/z^2
  if (std::abs(z) < 1e-2) return 0.5 + z / 6.0 + z * z / 24.0 + z * z * z / 120.0 + z * z * z * z / 720.0;
  return (std::exp(z) - 1.0 - z) / (z * z);
}

void check_motion(const InsertionMotion& mo, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("nine_muscle inverse: dt must be > 0");
  const std::size_t n = mo.u0.size();
  if (n < 2 || mo.u0d.size() != n || mo.u0dd.size() != n)
    throw std::invalid_argument("nine_muscle inverse: insertion motion needs u0, u0', u0'' of equal size >= 2");
}

}  // namespace

// --- Savitzky-Golay ---------------------------------------------------------------------------

Derivatives savitzky_golay(const std::vector<double>& y, double dt, int half_width, int order) {
  check_sg(dt, half_width, order);
  const int n = 2 * half_width + 1;
  const int N = static_cast<int>(y.size());
  if (N < n) throw std::invalid_argument("savitzky_golay: fewer samples than the window 2 half_width + 1");
  Derivatives out;
  out.value.assign(y.size(), 0.0);
  out.d1.assign(y.size(), 0.0);
  out.d2.assign(y.size(), 0.0);
  const double scale[3] = {1.0, 1.0 / dt, 1.0 / (dt * dt)};
  std::vector<double>* dst[3] = {&out.value, &out.d1, &out.d2};
  for (int d = 0; d < 3; ++d) {
    const Vec wc = sg_weights(half_width, order, d, 0.0);
    for (int k = half_width; k < N - half_width; ++k) {
      double acc = 0;
      for (int q = 0; q < n; ++q) acc += wc(q) * y[static_cast<std::size_t>(k - half_width + q)];
      (*dst[d])[static_cast<std::size_t>(k)] = acc * scale[d];
    }
    for (int e = 0; e < half_width; ++e) {
      const double tau = e - half_width;  // offset from the centre of the first window
      const Vec w = sg_weights(half_width, order, d, tau);
      double head = 0, tail = 0;
      for (int q = 0; q < n; ++q) {
        head += w(q) * y[static_cast<std::size_t>(q)];
        // mirrored: the last window, evaluated at +|tau|; w(-tau) reversed equals the weights at
        // +|tau| up to (-1)^d.
        tail += w(q) * y[static_cast<std::size_t>(N - 1 - q)];
      }
      const double sign = d == 1 ? -1.0 : 1.0;
      (*dst[d])[static_cast<std::size_t>(e)] = head * scale[d];
      (*dst[d])[static_cast<std::size_t>(N - 1 - e)] = sign * tail * scale[d];
    }
  }
  return out;
}

double savitzky_golay_noise_gain(double dt, int half_width, int order, int deriv) {
  check_sg(dt, half_width, order);
  if (deriv < 0 || deriv > 2) throw std::invalid_argument("savitzky_golay_noise_gain: deriv must be 0, 1 or 2");
  const Vec w = sg_weights(half_width, order, deriv, 0.0);
  return w.norm() / std::pow(dt, deriv);
}

// --- eq. 7 modes ------------------------------------------------------------------------------

double Eq7Modes::static_gain() const {
  std::complex<double> sum = 0;
  for (int j = 0; j < chain_states; ++j) sum += B[static_cast<std::size_t>(j)] / s[static_cast<std::size_t>(j)];
  return poly.A0 - sum.real();
}

Eq7Modes chain_eq7_modes(const ChainParams& c) {
  const Mat8 A = chain_matrix(c, true);
  const Vec8 bz = chain_bz(c, A);
  Eigen::Matrix<double, 1, chain_states> Cz = Eigen::Matrix<double, 1, chain_states>::Zero();
  Cz(0) = -c.K[0];
  Cz(4) = -c.L[0];
  Eigen::EigenSolver<Mat8> es(A);
  if (es.info() != Eigen::Success) throw std::runtime_error("chain_eq7_modes: eigen-decomposition failed");
  const Eigen::Matrix<std::complex<double>, 8, 8> V = es.eigenvectors();
  const Eigen::Matrix<std::complex<double>, 8, 8> Vinv = V.inverse();
  // Input of eq. 7 is x0 = -u0: b_x = -b_z.
  const Eigen::Matrix<std::complex<double>, 8, 1> left = (Cz.cast<std::complex<double>>() * V).transpose();
  const Eigen::Matrix<std::complex<double>, 8, 1> right = Vinv * (-bz).cast<std::complex<double>>();
  Eq7Modes md;
  md.poly = chain_eq7_polynomial(c);
  for (int j = 0; j < chain_states; ++j) {
    md.s[static_cast<std::size_t>(j)] = es.eigenvalues()(j);
    md.B[static_cast<std::size_t>(j)] = left(j) * right(j);
  }
  return md;
}

// --- passive chain ----------------------------------------------------------------------------

ChainResponse passive_chain_state_space(const ChainParams& c, const InsertionMotion& mo, double dt, bool slack) {
  check_motion(mo, dt);
  const std::size_t n = mo.u0.size();
  const ChainStepper st(c, dt);
  ChainResponse out;
  out.s.resize(n);
  out.f0.resize(n);
  out.tension.resize(n);
  out.taut.resize(n);
  const std::array<double, chain_states> s0 = chain_at_rest(c, mo.u0[0]);
  Vec8 s;
  for (int j = 0; j < chain_states; ++j) s(j) = s0[static_cast<std::size_t>(j)];
  auto record = [&](std::size_t k, bool taut) {
    for (int j = 0; j < chain_states; ++j) out.s[k][static_cast<std::size_t>(j)] = s(j);
    const double f = unclipped_f0(c, s, mo.u0[k], mo.u0d[k]);
    const bool t = !slack || f > 0 || (f == 0 && taut);
    out.f0[k] = slack ? std::max(f, 0.0) : f;
    out.taut[k] = t ? 1 : 0;
    out.tension[k] = out.f0[k] + c.m[0] * mo.u0dd[k];
  };
  record(0, true);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double a = mo.u0[k];
    const double slope = (mo.u0[k + 1] - a) / dt;
    if (!slack) {
      s = st.advance(s, true, a, slope, dt);
      record(k + 1, true);
      continue;
    }
    const double f_start = unclipped_f0(c, s, a, slope);
    bool taut;
    Vec8 trial;
    if (f_start > 0) {
      taut = true;
    } else if (f_start < 0) {
      taut = false;
    } else {
      trial = st.advance(s, true, a, slope, dt);
      taut = unclipped_f0(c, trial, mo.u0[k + 1], slope) > 0;
    }
    trial = st.advance(s, taut, a, slope, dt);
    const double f_end = unclipped_f0(c, trial, mo.u0[k + 1], slope);
    const bool crossed = f_start != 0 && ((taut && f_end < 0) || (!taut && f_end > 0));
    if (crossed) {
      const double theta = f_start / (f_start - f_end);
      const double tau = theta * dt;
      const Vec8 mid = st.advance(s, taut, a, slope, tau);
      s = st.advance(mid, !taut, a + slope * tau, slope, dt - tau);
    } else {
      s = trial;
    }
    record(k + 1, !taut ? crossed : !crossed);
  }
  return out;
}

std::vector<double> passive_tension_eq7(const ChainParams& c, const InsertionMotion& mo, double dt) {
  check_motion(mo, dt);
  if (mo.u0[0] != 0) throw std::invalid_argument("passive_tension_eq7: eq. 7 needs x0(0) = 0 (the relaxed start)");
  const Eq7Modes md = chain_eq7_modes(c);
  const std::size_t n = mo.u0.size();
  std::array<std::complex<double>, chain_states> I{}, E{}, P1{}, P2{};
  for (std::size_t j = 0; j < chain_states; ++j) {
    const std::complex<double> z = md.s[j] * dt;
    E[j] = std::exp(z);
    P1[j] = dt * phi1(z);       // int_0^h e^{s (h - tau)} dtau
    P2[j] = dt * dt * phi2(z);  // int_0^h e^{s (h - tau)} tau dtau
  }
  std::vector<double> P(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      const double a = -mo.u0[k - 1];
      const double b = (-mo.u0[k] - a) / dt;
      for (std::size_t j = 0; j < chain_states; ++j) I[j] = E[j] * I[j] + a * P1[j] + b * P2[j];
    }
    std::complex<double> conv = 0;
    for (std::size_t j = 0; j < chain_states; ++j) conv += md.B[j] * I[j];
    P[k] = md.poly.A2 * (-mo.u0dd[k]) + md.poly.A1 * (-mo.u0d[k]) + md.poly.A0 * (-mo.u0[k]) + conv.real();
  }
  return P;
}

// --- internal forces --------------------------------------------------------------------------

InternalForces<double> internal_forces(const ChainParams& c, const double* s, const double* a, double f0,
                                       InternalForceRule rule) {
  const double e1 = c.K[1] * (s[0] - s[1]) + c.L[1] * (s[4] - s[5]);
  const double e2 = c.K[2] * (s[1] - s[2]) + c.L[2] * (s[5] - s[6]);
  const double e3 = c.K[3] * (s[2] - s[3]) + c.L[3] * (s[6] - s[7]);
  const double e4 = c.K[4] * s[3] + c.L[4] * s[7];
  const double P11 = f0 - e1 - c.m[1] * a[0];
  const double Q2 = e1 - e2 - c.m[2] * a[1];  // P2 - P12
  const double Q3 = e2 - e3 - c.m[3] * a[2];  // P31 - P2
  const double P32 = c.m[4] * a[3] - e3 + e4;
  double cfree = 0;
  switch (rule) {
    case InternalForceRule::EqualAsPossible:
      cfree = (3.0 * (P11 + P32) - 2.0 * (2.0 * Q2 + Q3)) / 6.0;
      break;
    case InternalForceRule::MinimumNorm:
      cfree = -(2.0 * Q2 + Q3) / 3.0;
      break;
  }
  return {P11, cfree, cfree + Q2, cfree + Q2 + Q3, P32};
}

// --- inverse evaluation -----------------------------------------------------------------------

InverseResult inverse_evaluation(const NineMuscleModel& m, const std::vector<double>& l0, const InverseInput& in,
                                 const InverseOptions& opt) {
  const std::size_t nm = m.muscles.size();
  const std::size_t N = in.alpha.size();
  const double dt = in.dt;
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("inverse_evaluation: dt must be > 0");
  if (l0.size() != nm) throw std::invalid_argument("inverse_evaluation: l0 needs one length per muscle");
  if (!in.M_ext.empty() && in.M_ext.size() != N)
    throw std::invalid_argument("inverse_evaluation: M_ext needs one value per sample (or none)");
  if (!in.u.empty() && in.u.size() != nm)
    throw std::invalid_argument("inverse_evaluation: u needs one entry per muscle (or none)");
  for (const auto& ui : in.u)
    if (!ui.empty() && ui.size() != N)
      throw std::invalid_argument("inverse_evaluation: a recorded muscle needs u at every sample");
  const bool exact = !in.omega.empty() || !in.accel.empty();
  if (exact && (in.omega.size() != N || in.accel.size() != N))
    throw std::invalid_argument("inverse_evaluation: omega and accel need one value per sample (or none)");

  InverseResult r;
  r.t.resize(N);
  for (std::size_t k = 0; k < N; ++k) r.t[k] = static_cast<double>(k) * dt;
  r.alpha = in.alpha;
  if (exact) {
    r.omega = in.omega;
    r.accel = in.accel;
  } else {
    Derivatives d = savitzky_golay(in.alpha, dt, opt.half_width, opt.order);
    r.omega = std::move(d.d1);
    r.accel = std::move(d.d2);
  }
  r.P_ext.assign(nm, {});
  r.P_p.assign(nm, {});
  r.P_p_eq7.assign(nm, {});
  r.P_a.assign(nm, {});
  r.F.assign(nm, {});
  r.P_a_eq8.assign(nm, {});
  r.P_internal.assign(nm, {});
  r.taut.assign(nm, {});
  std::vector<std::vector<double>> f0(nm), dl(nm), d2l(nm);

  for (std::size_t i = 0; i < nm; ++i) {
    const MuscleSpec& mu = m.muscles[i];
    const ChainParams& c = mu.chain;
    InsertionMotion mo;
    mo.u0.resize(N);
    mo.u0d.resize(N);
    mo.u0dd.resize(N);
    dl[i].resize(N);
    d2l[i].resize(N);
    for (std::size_t k = 0; k < N; ++k) {
      const PathState<double> ps = path_state(mu.path, m.k, r.alpha[k]);
      mo.u0[k] = ps.l - l0[i];                                              // -x0, eq. 2
      mo.u0d[k] = ps.dl * r.omega[k];                                       // -x0'
      mo.u0dd[k] = ps.dl * r.accel[k] + ps.d2l * r.omega[k] * r.omega[k];   // -x0''
      dl[i][k] = ps.dl;
      d2l[i][k] = ps.d2l;
    }
    // Passive component P_p: state-space route (with the slack clip) and eq. 7 literally.
    const ChainResponse passive = passive_chain_state_space(c, mo, dt, opt.slack);
    r.P_p[i] = passive.tension;
    r.taut[i] = passive.taut;
    if (std::abs(mo.u0[0]) < 1e-12) {
      InsertionMotion mo0 = mo;
      mo0.u0[0] = 0;
      r.P_p_eq7[i] = passive_tension_eq7(c, mo0, dt);
    }
    const bool recorded = !in.u.empty() && !in.u[i].empty();
    if (!recorded) {
      r.P_ext[i] = passive.tension;
      f0[i] = passive.f0;
      r.P_a[i].assign(N, 0.0);
      r.F[i] = r.P_ext[i];
      continue;
    }
    // Recorded chain points: eq. 9 and eq. 10's mass equations.
    std::array<Derivatives, 4> du;
    for (std::size_t j = 0; j < 4; ++j) {
      std::vector<double> col(N);
      for (std::size_t k = 0; k < N; ++k) col[k] = in.u[i][k][j];
      du[j] = savitzky_golay(col, dt, opt.half_width, opt.order);
      du[j].value = col;  // positions as recorded; only their derivatives are filtered
    }
    r.P_ext[i].resize(N);
    f0[i].resize(N);
    r.P_internal[i].resize(N);
    for (std::size_t k = 0; k < N; ++k) {
      double s[chain_states], acc[4];
      for (std::size_t j = 0; j < 4; ++j) {
        s[j] = du[j].value[k];
        s[4 + j] = du[j].d1[k];
        acc[j] = du[j].d2[k];
      }
      double f = tendon_force(c, s, mo.u0[k], mo.u0d[k]);
      if (opt.slack) f = std::max(f, 0.0);
      f0[i][k] = f;
      r.P_ext[i][k] = f + c.m[0] * mo.u0dd[k];  // eq. 9 (tension on the bone)
      r.P_internal[i][k] = internal_forces(c, s, acc, f, opt.rule);
    }
    r.P_a[i].resize(N);
    r.F[i].resize(N);
    for (std::size_t k = 0; k < N; ++k) {
      r.P_a[i][k] = r.P_ext[i][k] - r.P_p[i][k];
      r.F[i][k] = r.P_p[i][k] + r.P_a[i][k];
    }
    // Eq. 8: the tension the recovered internal forces produce in the clamped taut chain,
    // each force piecewise linear between the samples (exact discretisation, 18 states).
    {
      const Mat8 A = chain_matrix(c, true);
      const Eigen::Matrix<double, chain_states, 5> G = internal_force_input(c);
      Mat M = Mat::Zero(18, 18);
      M.topLeftCorner(8, 8) = A * dt;
      M.block(0, 8, 8, 5) = G * dt;
      M.block(8, 13, 5, 5) = Mat::Identity(5, 5) * dt;
      const Mat E = M.exp();
      const Mat8 Phi = E.topLeftCorner(8, 8);
      const Eigen::Matrix<double, 8, 5> G0 = E.block(0, 8, 8, 5);
      const Eigen::Matrix<double, 8, 5> G1 = E.block(0, 13, 8, 5);
      Vec8 s = Vec8::Zero();
      r.P_a_eq8[i].resize(N);
      for (std::size_t k = 0; k < N; ++k) {
        if (k > 0) {
          Eigen::Matrix<double, 5, 1> a, b;
          for (int q = 0; q < 5; ++q) {
            a(q) = r.P_internal[i][k - 1][static_cast<std::size_t>(q)];
            b(q) = (r.P_internal[i][k][static_cast<std::size_t>(q)] - a(q)) / dt;
          }
          s = Phi * s + G0 * a + G1 * b;
        }
        r.P_a_eq8[i][k] = -c.K[0] * s(0) - c.L[0] * s(4);
      }
    }
  }

  // Eq. 11 with eq. 3's torques (model.hpp's definitions).
  r.delta_M.resize(N);
  r.torques.resize(N);
  for (std::size_t k = 0; k < N; ++k) {
    Torques<double> tq;
    tq.J_eff = m.J_y;
    const double w = r.omega[k];
    for (std::size_t i = 0; i < nm; ++i) {
      const double m0 = m.muscles[i].chain.m[0];
      tq.muscles += -dl[i][k] * f0[i][k];
      tq.insertion -= m0 * dl[i][k] * d2l[i][k] * w * w;
      tq.J_eff += m0 * dl[i][k] * dl[i][k];
    }
    tq.gravity = gravity_moment(m, r.alpha[k]);
    tq.ligament = ligament_moment(m.ligament, r.alpha[k]);
    tq.damping = -m.b_arm * w;
    tq.external = in.M_ext.empty() ? 0.0 : in.M_ext[k];
    r.torques[k] = tq;
    r.delta_M[k] = tq.J_eff * r.accel[k] - tq.total();
  }
  return r;
}

InverseResult passive_moment_deviation(const NineMuscleModel& m, const std::vector<double>& l0,
                                       const std::vector<double>& alpha, double dt, const std::vector<double>& M_ext,
                                       const InverseOptions& opt) {
  InverseInput in;
  in.dt = dt;
  in.alpha = alpha;
  in.M_ext = M_ext;
  return inverse_evaluation(m, l0, in, opt);
}

}  // namespace armfit::nine_muscle
