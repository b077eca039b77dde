// The fusiform-muscle rheological chain of one muscle (Wojnicz & Wittbrodt, Part II, Fig. 3B,
// eqs. 7-10), as a linear mechanical system with its own states; the reading of the figure
// from eqs. 9-10 is docs/rheological-chain.md.
//
//   bone = m0 ==[K0||L0]== m1 ==[K1||L1]== m2 ==[K2||L2]== m3 ==[K3||L3]== m4 ==[K4||L4]== origin
//
// m0 moves with the insertion (it adds inertia to the forearm, no state); m1..m4 carry the
// states. Coordinates here are displacements in the direction of ELONGATION, u_j = -x_j of the
// paper (whose x_j point towards the origin): u0 = l(alpha) - l0 (eq. 2 negated). The state
// (u1..u4, u1'..u4') realises eq. 7's convolution with eight exponentials, so no history
// integral is needed: eq. 7's coefficients follow from it (A2 = -m0, A1 = -L0,
// A0 = -K0 + L0^2/m1, the eight poles = eigenvalues of the clamped chain; chain_eq7_polynomial).
//
// The force elements P11, P12, P2 (= P21 = P22), P31, P32 of eq. 10 act between neighbouring
// masses (towards the origin on m1, m2, m3; towards the insertion on m2, m3, m4); zero in a
// passive muscle.
//
// The tendon element K0||L0 does not push ("the compression of non-excited muscles is
// neglected", sec. 2): its force f0 is clipped at zero while the muscle is slack, a mode the
// simulator switches at the zero of the unclipped f0. Departure: the clip applies whether or
// not the muscle is excited (a tendon cannot push either way).
#pragma once

#include <array>

namespace armfit::nine_muscle {

/// Masses, springs and dampers of one chain (Fig. 3B). No published values exist; the
/// defaults of the engine (nine_muscle/muscle_set) derive them from each muscle's data and
/// say how.
struct ChainParams {
  std::array<double, 5> m{};  ///< m0..m4 reduced masses [kg], > 0 (m0 moves with the bone)
  std::array<double, 5> K{};  ///< K0..K4 stiffnesses [N/m], > 0 (K0 the insertion tendon)
  std::array<double, 5> L{};  ///< L0..L4 damping coefficients [N s/m], >= 0
};

/// Number of states of one chain: u1..u4 and u1'..u4'.
inline constexpr int chain_states = 8;

/// The five internal forces of eq. 8 / eq. 10 [N]: P11, P12, P2, P31, P32 (>= 0 pulls the
/// neighbouring masses together; all zero in a passive muscle).
template <typename T>
using InternalForces = std::array<T, 5>;

/// Unclipped tendon force f0 = K0 (u0 - u1) + L0 (u0' - u1') [N], tension > 0: eq. 9 without
/// its m0 term, in elongation coordinates. Its zero is the slack/taut switching surface.
template <typename T>
T tendon_force(const ChainParams& c, const T* s, const T& u0, const T& u0dot) {
  return T(c.K[0]) * (u0 - s[0]) + T(c.L[0]) * (u0dot - s[4]);
}

/// Time derivative of the chain's state s = (u1..u4, u1'..u4') for the insertion motion
/// (u0, u0') and internal forces P (eq. 10 in elongation coordinates):
///   m1 u1'' =  f0 - K1 (u1 - u2) - L1 (u1' - u2') - P11
///   m2 u2'' =  K1 (u1 - u2) + L1 (u1' - u2') - K2 (u2 - u3) - L2 (u2' - u3') + P12 - P2
///   m3 u3'' =  K2 (u2 - u3) + L2 (u2' - u3') - K3 (u3 - u4) - L3 (u3' - u4') + P2 - P31
///   m4 u4'' =  K3 (u3 - u4) + L3 (u3' - u4') - K4 u4 - L4 u4' + P32
/// with f0 = tendon_force when taut and 0 when slack. ds may not alias s.
template <typename T>
void chain_derivative(const ChainParams& c, const T* s, const T& f0, const InternalForces<T>& P, T* ds) {
  const T e1 = T(c.K[1]) * (s[0] - s[1]) + T(c.L[1]) * (s[4] - s[5]);  // element 1 tension
  const T e2 = T(c.K[2]) * (s[1] - s[2]) + T(c.L[2]) * (s[5] - s[6]);
  const T e3 = T(c.K[3]) * (s[2] - s[3]) + T(c.L[3]) * (s[6] - s[7]);
  const T e4 = T(c.K[4]) * s[3] + T(c.L[4]) * s[7];
  for (int j = 0; j < 4; ++j) ds[j] = s[4 + j];
  ds[4] = (f0 - e1 - P[0]) / T(c.m[1]);
  ds[5] = (e1 - e2 + P[1] - P[2]) / T(c.m[2]);
  ds[6] = (e2 - e3 + P[2] - P[3]) / T(c.m[3]);
  ds[7] = (e3 - e4 + P[4]) / T(c.m[4]);
}

/// Static series stiffness of the chain, (1/K0 + ... + 1/K4)^-1 [N/m]: its tension per metre
/// of elongation at rest (H(0) of docs/rheological-chain.md, sec. 3).
inline double series_stiffness(const ChainParams& c) {
  double compliance = 0;
  for (double k : c.K) compliance += 1.0 / k;
  return 1.0 / compliance;
}

/// The chain at rest under an insertion elongation u0 [m] (tension K_series u0 in every
/// element): u_j - u_{j+1} = f / K_j, u5 = 0 (the origin). The initial state of a muscle held
/// stretched; all zero for the paper's relaxed start (u0 = 0).
inline std::array<double, chain_states> chain_at_rest(const ChainParams& c, double u0) {
  std::array<double, chain_states> s{};
  const double f = series_stiffness(c) * u0;
  double u = 0;
  for (int j = 4; j >= 1; --j) {
    u += f / c.K[j];
    s[j - 1] = u;
  }
  return s;
}

/// Mechanical energy stored in the chain [J]: kinetic energy of m1..m4 and the potential of
/// K1..K4, plus that of K0 when taut (m0's kinetic energy is the forearm's; see the model).
template <typename T>
T chain_energy(const ChainParams& c, const T* s, const T& u0, bool taut) {
  T e = T(0);
  for (int j = 0; j < 4; ++j) e += T(0.5 * c.m[j + 1]) * s[4 + j] * s[4 + j];
  if (taut) e += T(0.5 * c.K[0]) * (u0 - s[0]) * (u0 - s[0]);
  e += T(0.5 * c.K[1]) * (s[0] - s[1]) * (s[0] - s[1]);
  e += T(0.5 * c.K[2]) * (s[1] - s[2]) * (s[1] - s[2]);
  e += T(0.5 * c.K[3]) * (s[2] - s[3]) * (s[2] - s[3]);
  e += T(0.5 * c.K[4]) * s[3] * s[3];
  return e;
}

/// Eq. 7's polynomial coefficients of the passive component P_p in the paper's x0 = l0 - l:
/// A2 = -m0, A1 = -L0, A0 = -K0 + L0^2/m1 (docs/rheological-chain.md, sec. 3). The eight
/// exponentials are the poles of the clamped chain (eigenvalues of chain_derivative's matrix
/// with u0 = 0).
struct Eq7Polynomial {
  double A2, A1, A0;
};
inline Eq7Polynomial chain_eq7_polynomial(const ChainParams& c) {
  return {-c.m[0], -c.L[0], -c.K[0] + c.L[0] * c.L[0] / c.m[1]};
}

}  // namespace armfit::nine_muscle
