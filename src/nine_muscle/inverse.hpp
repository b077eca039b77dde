// The inverse evaluation of the nine-muscle model (Wojnicz & Wittbrodt, Part II, sec. 4.2,
// eqs. 6-11) and the moment deviation Delta M(t) of eq. 11, for a sampled flexion angle
// alpha(t) and, optionally, the recorded displacements of the chain points of each muscle.
// docs/nine-muscle-inverse.md says how each step is computed and where the paper leaves a
// choice open.
//
// Coordinates: every displacement here is armfit's ELONGATION coordinate u = -x of the paper
// (chain.hpp): u0 = l(alpha) - l0, u_j of the chain point j (j = 1..4) positive away from the
// origin. Pass the paper's recorded x_j negated. Forces are physical and the same in both
// coordinates: tensions > 0 pull the bone towards the origin; internal forces > 0 pull the
// neighbouring masses together.
//
// Signs (docs/rheological-chain.md, sec. 5, item 2): the paper's eq. 9 gives P_ext = the
// tension on the bone (m0 term included); eq. 7 literally gives P_p = the tension of the
// PASSIVE chain for the same motion; eq. 10's first line P_a = P_p - P_ext is then <= 0 for a
// pulling muscle and eq. 6's F = P_a - P_p = -P_ext. This code keeps the physical signs:
//   P_p  = tension of the passive chain (eq. 7 literally),
//   P_a  = P_ext - P_p (the active tension, = minus the paper's P_a),
//   F    = P_p + P_a = P_ext (the tension on the bone, = minus the paper's eq.-6 F).
#pragma once

#include <array>
#include <complex>
#include <vector>

#include "armfit/nine_muscle/chain.hpp"
#include "armfit/nine_muscle/model.hpp"

namespace armfit::nine_muscle {

// ---------------------------------------------------------------------------------------------
// Derivatives of a sampled signal
// ---------------------------------------------------------------------------------------------

/// A sampled signal and its first two time derivatives.
struct Derivatives {
  std::vector<double> value, d1, d2;
};

/// Savitzky-Golay smoothing differentiator: at each sample, the least-squares polynomial of
/// degree `order` through the 2 h + 1 samples centred on it (h = half_width), evaluated with
/// its first two derivatives there. Inside the record the window is symmetric, so the value
/// and d2 filters are even and the d1 filter odd: zero phase (no lag), exact for polynomials of
/// degree <= order (d1 of a cubic fit is exact to degree 4). In the first and last h samples
/// the window is the first / last 2 h + 1 samples and the polynomial is evaluated off-centre
/// (still exact to degree `order`, no longer zero-phase). dt > 0 [s]; 1 <= half_width;
/// 2 <= order <= 2 half_width; y.size() >= 2 half_width + 1. Throws std::invalid_argument.
Derivatives savitzky_golay(const std::vector<double>& y, double dt, int half_width, int order = 3);

/// White-noise gain of the centred Savitzky-Golay filter for derivative `deriv` (0, 1, 2):
/// the standard deviation of the output per unit standard deviation of independent sample
/// noise, sqrt(sum_k c_k^2) (units 1/s^deriv).
double savitzky_golay_noise_gain(double dt, int half_width, int order, int deriv);

// ---------------------------------------------------------------------------------------------
// Eq. 7: poles and residues of one chain
// ---------------------------------------------------------------------------------------------

/// Eq. 7 of one chain in the paper's x0 = l0 - l:
///   P_p(t) = A2 x0'' + A1 x0' + A0 x0 + int_0^t sum_j B_j e^{s_j (t - tau)} x0(tau) dtau,
/// A2, A1, A0 from chain_eq7_polynomial; s_j the eight eigenvalues of the clamped taut chain
/// (chain_derivative's matrix with u0 = 0), B_j the residues of the strictly proper part
/// R(s) = H(s) - (A2 s^2 + A1 s + A0), B_j = (C V)_j (V^-1 b)_j from the eigenvectors V of the
/// derivative-free state form (docs/rheological-chain.md, secs. 2-3). Complex poles come in
/// conjugate pairs with conjugate residues. Assumes distinct poles (generic).
struct Eq7Modes {
  Eq7Polynomial poly{};
  std::array<std::complex<double>, chain_states> s{};  ///< poles [1/s], Re < 0
  std::array<std::complex<double>, chain_states> B{};  ///< residues [N/(m s)]
  /// H(0) = A0 - sum_j B_j / s_j [N/m]: the static map x0 -> P_p (= -series_stiffness).
  double static_gain() const;
};
Eq7Modes chain_eq7_modes(const ChainParams& c);

// ---------------------------------------------------------------------------------------------
// One passive chain driven by a prescribed insertion motion
// ---------------------------------------------------------------------------------------------

/// The insertion motion of one muscle at the samples: u0 = l - l0, u0' = l' alpha',
/// u0'' = l' alpha'' + l'' alpha'^2 [m, m/s, m/s^2], and the moment arm r = -l' [m].
struct InsertionMotion {
  std::vector<double> u0, u0d, u0dd, r, dl, d2l;
};

/// Passive chain response, state-space route: the chain (chain_derivative with P = 0) driven
/// by u0(t), piecewise linear between the samples (u0' inside a step is that slope; the
/// derivative-free state z = s - (L0/m1) u0 e_{u1'} removes it, docs/rheological-chain.md
/// sec. 2), integrated exactly by the matrix exponential of the augmented system
/// [[A, b, 0], [0, 0, 1], [0, 0, 0]]. With slack = true the tendon force is clipped at zero as in
/// model.hpp's modes (slack while the unclipped f0 < 0, the chain then free); a step in which
/// the unclipped force changes sign is split at its linearly interpolated zero. The chain starts
/// at rest under u0[0] (chain_at_rest; s = 0 in the relaxed start, u0[0] = 0).
/// Returns the states at each sample (8 per sample) and f0 (clipped when slack).
struct ChainResponse {
  std::vector<std::array<double, chain_states>> s;
  std::vector<double> f0;       ///< tendon force [N] (eq. 9 without m0)
  std::vector<double> tension;  ///< f0 + m0 u0'' [N]: eq. 9's P_ext, the tension on the bone
  std::vector<char> taut;       ///< mode at each sample
};
ChainResponse passive_chain_state_space(const ChainParams& c, const InsertionMotion& mo, double dt, bool slack);

/// Passive tension by eq. 7 literally (taut, linear): the polynomial part in x0 = -u0 with
/// x0' = -u0', x0'' = -u0'' at the samples, plus the eight convolutions, each by the exact
/// recursive update for a piecewise-linear x0, I_j(t + h) = e^{s_j h} I_j(t) + a (e^{s_j h} - 1)/s_j
/// + b (e^{s_j h} - 1 - s_j h)/s_j^2 (x0 = a + b tau on the step). The chain starts at rest with
/// x0(0) = 0 (the relaxed start; eq. 7 has no initial-state term): requires u0[0] = 0.
std::vector<double> passive_tension_eq7(const ChainParams& c, const InsertionMotion& mo, double dt);

// ---------------------------------------------------------------------------------------------
// The inverse evaluation (sec. 4.2) and Delta M (eq. 11)
// ---------------------------------------------------------------------------------------------

/// How the fifth internal force is fixed. The four mass equations of eq. 10 determine
/// P11, P2 - P12, P31 - P2 and P32; eq. 10's first line (with eq. 8) is implied by them (the
/// chain responds to the internal forces only through these four generalised forces), so
/// P12 = P2 = P31 + c is free along (0, 1, 1, 1, 0). docs/nine-muscle-inverse.md, sec. 3.
enum class InternalForceRule {
  EqualAsPossible,  ///< c minimising the spread of the five forces about their mean (a uniformly
                    ///< activated muscle, all five equal, is recovered exactly)
  MinimumNorm,      ///< c minimising P11^2 + ... + P32^2
};

struct InverseOptions {
  int half_width = 5;  ///< Savitzky-Golay half window [samples], >= 1 (window 2 h + 1)
  int order = 3;       ///< Savitzky-Golay polynomial degree, 2..2 h
  bool slack = true;   ///< clip tendon forces at zero (model.hpp's slack mode); false: linear
  InternalForceRule rule = InternalForceRule::EqualAsPossible;
};

/// Recorded data on a uniform grid t_k = k dt, k = 0..N-1.
struct InverseInput {
  double dt = 0;                 ///< sample interval [s], > 0
  std::vector<double> alpha;     ///< flexion angle [rad], N >= 2 h + 1
  std::vector<double> M_ext;     ///< external moment about k [N m], flexion positive (model.hpp's
                                 ///< Inputs::M_ext; the paper's M_ext_y = -M_ext); empty = 0
  /// Per muscle (empty outer vector, or an empty inner one: a passive muscle), per sample, the
  /// chain points' displacements u1..u4 [m] in ELONGATION coordinates (the paper's -x1..-x4).
  std::vector<std::vector<std::array<double, 4>>> u;
  /// Optional exact alpha', alpha'' [rad/s, rad/s^2] (empty: the differentiator's).
  std::vector<double> omega, accel;
};

struct InverseResult {
  std::vector<double> t, alpha, omega, accel;  ///< [s, rad, rad/s, rad/s^2] (derivatives used)
  /// Unexplained moment [N m]: J_eff alpha'' - (sum_i r_i f0_i + insertion + tau_g + M_lig
  /// - b_arm alpha' + M_ext) = J_y alpha'' - (sum_i r_i F_i + tau_g + M_lig - b_arm alpha' + M_ext):
  /// eq. 11 with the ligament and damping of eq. 3 added; > 0 a missing flexing moment.
  std::vector<double> delta_M;
  /// Per muscle, per sample [N]: P_ext (eq. 9, tension on the bone), P_p (eq. 7, state-space
  /// route), P_p_eq7 (eq. 7 literally, linear, no clip; cross-check), P_a = P_ext - P_p,
  /// F = P_p + P_a (= P_ext), P_a_eq8 (eq. 8: the tension the recovered internal forces
  /// produce in a clamped chain, taut; recorded muscles only) [N].
  std::vector<std::vector<double>> P_ext, P_p, P_p_eq7, P_a, F, P_a_eq8;
  /// Per recorded muscle, per sample: P11, P12, P2, P31, P32 [N] (eq. 10, with `rule`);
  /// empty for a passive muscle.
  std::vector<std::vector<std::array<double, 5>>> P_internal;
  /// Per muscle, per sample: the passive chain's mode (1 taut, 0 slack) behind P_p.
  std::vector<std::vector<char>> taut;
  /// The torque pieces of eq. 3 at each sample (model.hpp's Torques; external = M_ext).
  std::vector<Torques<double>> torques;
};

/// Sec. 4.2 with eq. 11. For each muscle and sample: x0 = l0 - l(alpha) (eq. 2) with
/// x0' = -l' alpha', x0'' = -l' alpha'' - l'' alpha'^2; for a RECORDED muscle P_ext from eq. 9
/// with the recorded u1 (and its derivative) and the internal forces from eq. 10's mass
/// equations with the recorded u and their derivatives (savitzky_golay); for a PASSIVE muscle
/// the chain driven by x0 (passive_chain_state_space) gives the states. P_p from eq. 7 by the
/// state-space route (with the slack clip when options.slack) and, as a check, literally;
/// P_a and F as in the file's comment; Delta M as documented in InverseResult.
/// l0[i]: muscle i's reference length (eq. 2) [m]; the chains start at rest at t = 0.
/// Throws std::invalid_argument on inconsistent sizes.
InverseResult inverse_evaluation(const NineMuscleModel& m, const std::vector<double>& l0, const InverseInput& in,
                                 const InverseOptions& opt = {});

/// The free-fall case: every muscle passive (no recorded chain points), Delta M(t) of the
/// passive model against a recorded alpha(t). Same as inverse_evaluation with in.u empty.
InverseResult passive_moment_deviation(const NineMuscleModel& m, const std::vector<double>& l0,
                                       const std::vector<double>& alpha, double dt,
                                       const std::vector<double>& M_ext = {}, const InverseOptions& opt = {});

/// Eq. 10's four mass equations solved for the internal forces of one chain at one instant, in
/// elongation coordinates (chain_derivative inverted): s = (u1..u4, u1'..u4'), a = (u1''..u4''),
/// f0 the tendon force. Returns P11, P12, P2, P31, P32 with the free component fixed by `rule`.
InternalForces<double> internal_forces(const ChainParams& c, const double* s, const double* a, double f0,
                                       InternalForceRule rule);

}  // namespace armfit::nine_muscle
