// The equation of motion of the nine-muscle elbow (Wojnicz & Wittbrodt, Part II, eq. 3) with
// one rheological chain per muscle (eqs. 7-10), the ligaments' torsion spring and an external
// moment, as a first-order system for CVODE:
//
//   (J_y + sum_i m0_i l_i'^2) alpha'' = sum_i r_i f0_i - sum_i m0_i l_i' l_i'' alpha'^2
//        + tau_g(alpha) + M_lig(alpha) + M_d(alpha, alpha') - b_arm alpha' + M_ext(t)
//
// with r_i = -dl_i/dalpha the moment arm of muscle i, f0_i its tendon force (chain.hpp, zero
// while slack), m0_i the insertion mass that moves with the bone (eq. 9's m0 x0'' term, which
// makes eq. 3 implicit in alpha'' unless moved to the left), and the gravity moment
//
//   tau_g = k . ((R(k, alpha) c) x g_h),   c = sum m p_com in the forearm frame,
//
// of the forearm-hand (and a hand load) under the gravity vector g_h in the humerus frame.
// Eq. 3's printed "+ m g OW sin(alpha)" is the case g_h = -g y (arm hanging, beta = 0) with
// the opposite sign: gravity extends a forearm that hangs from a vertical upper arm
// (docs/nine-muscle-data.md, finding 6); armfit uses the sign the mechanics give.
//
// State y = [alpha, alpha', then per muscle i: u1..u4, u1'..u4'] (2 + 8 n entries).
// The model is const data; the reference lengths l0_i (eq. 2: each muscle's length at t0) and
// the slack/taut mode are per simulation and passed in.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "armfit/nine_muscle/chain.hpp"
#include "armfit/nine_muscle/geometry.hpp"
#include "armfit/nine_muscle/ligament.hpp"

namespace armfit::nine_muscle {

/// One muscle: its path, its chain and the data it came with.
struct MuscleSpec {
  std::string name;               ///< e.g. "BIClong" (the data file's name)
  int seed_index = 0;             ///< the paper's i (1..9), 0 for a muscle not of the paper
  std::vector<PathPoint> path;    ///< origin, via points, insertion; >= 2 points
  ChainParams chain;              ///< Fig. 3B masses, springs, dampers
  double max_isometric_force = 0; ///< F_max [N], > 0 (data; used by the default chain)
  double optimal_fiber_length = 0;///< l_opt [m], > 0 (data)
  double tendon_slack_length = 0; ///< l_ts [m], >= 0 (data)
};

/// Gravity vector [m/s^2] in the humerus-elbow frame (x anterior, y superior along the shaft,
/// z lateral) for an upper arm at the journal's posture angle phi [rad] (0: hanging, as in
/// experiment 1; pi/2: horizontal with its anterior side down, experiment 2; pi/4, experiment
/// 3; the same phi as armfit::posture_angle, so that beta = 0 gives the journal's G(theta)
/// with theta = pi - alpha) and abducted by beta [rad] out of the plane of motion (the paper's
/// beta): g_h = g (cos(beta) sin(phi), -cos(beta) cos(phi), -sin(beta)).
inline Vec3<double> gravity_in_humerus_frame(double phi, double beta, double g) {
  return {g * std::cos(beta) * std::sin(phi), -g * std::cos(beta) * std::cos(phi), -g * std::sin(beta)};
}

/// Everything the dynamics of one configuration depend on.
struct NineMuscleModel {
  std::vector<MuscleSpec> muscles;      ///< the paper's nine (any number >= 1 works)
  Vec3<double> k{0, 0, 1};              ///< unit hinge axis through the elbow centre
  double J_y = 0.07;                    ///< forearm-hand (+ load) inertia about k [kg m^2], > 0
  Vec3<double> mass_moment{0, -0.28, 0};///< sum of m p_com in the forearm frame [kg m]
  Vec3<double> gravity{0, -9.81, 0};    ///< gravity vector in the humerus frame [m/s^2]
  double b_arm = 0;                     ///< joint damping [N m s/rad], >= 0
  Ligament ligament{};                  ///< the torsion spring Sp

  int state_size() const { return 2 + chain_states * static_cast<int>(muscles.size()); }
};

/// Inputs at one time: the external moment M_ext_y(t) [N m] (flexion positive) and, when not
/// null, each muscle's five internal forces (eq. 8; nullptr: a passive muscle group).
template <typename T>
struct Inputs {
  T M_ext = T(0);
  const InternalForces<T>* P = nullptr;  ///< array of muscles.size(), or nullptr
};

/// Gravity moment about k [N m] and its potential [J] at alpha.
template <typename T>
T gravity_moment(const NineMuscleModel& m, const Rotation<T>& rot) {
  const Vec3<T> p = rotate(m.k, rot, m.mass_moment);
  const Vec3<T> g{T(m.gravity[0]), T(m.gravity[1]), T(m.gravity[2])};
  return dot(m.k, cross(p, g));
}
template <typename T>
T gravity_moment(const NineMuscleModel& m, const T& alpha) {
  return gravity_moment(m, Rotation<T>(alpha));
}
template <typename T>
T gravity_potential(const NineMuscleModel& m, const T& alpha) {
  const Vec3<T> p = rotate(m.k, alpha, m.mass_moment);
  return -dot(p, m.gravity);
}

/// The torques of eq. 3 at one state, by name [N m], and the effective inertia.
template <typename T>
struct Torques {
  T muscles = T(0);     ///< sum_i r_i f0_i (tendon forces)
  T insertion = T(0);   ///< -sum_i m0_i l_i' l_i'' alpha'^2 (the insertion masses' centripetal part)
  T gravity = T(0);     ///< tau_g
  T ligament = T(0);    ///< M_lig (the spring)
  T ligament_damping = T(0);  ///< M_d (the ligaments' damper; zero in the paper's model)
  T damping = T(0);     ///< -b_arm alpha'
  T external = T(0);    ///< M_ext
  T J_eff = T(0);       ///< J_y + sum_i m0_i l_i'^2 [kg m^2]
  T total() const { return muscles + insertion + gravity + ligament + ligament_damping + damping + external; }
};

/// Right-hand side dy/dt of the first-order system (see the file's comment) for reference
/// lengths l0[i] [m] and modes taut[i] (0: slack, the tendon force is zero). Allocation-free;
/// dydt may not alias y. Returns the torques.
template <typename T>
Torques<T> rhs(const NineMuscleModel& m, const double* l0, const char* taut, const T* y, const Inputs<T>& in,
               T* dydt) {
  const T& alpha = y[0];
  const T& omega = y[1];
  Torques<T> tq;
  tq.J_eff = T(m.J_y);
  const InternalForces<T> none{T(0), T(0), T(0), T(0), T(0)};
  const Rotation<T> rot(alpha);
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const MuscleSpec& mu = m.muscles[i];
    const PathState<T> ps = path_state(mu.path, m.k, rot);
    const T u0 = ps.l - T(l0[i]);
    const T u0dot = ps.dl * omega;
    const T* s = y + 2 + chain_states * i;
    const T f0 = taut[i] ? tendon_force(mu.chain, s, u0, u0dot) : T(0);
    chain_derivative(mu.chain, s, f0, in.P ? in.P[i] : none, dydt + 2 + chain_states * i);
    tq.muscles += -ps.dl * f0;
    tq.insertion -= T(mu.chain.m[0]) * ps.dl * ps.d2l * omega * omega;
    tq.J_eff += T(mu.chain.m[0]) * ps.dl * ps.dl;
  }
  tq.gravity = gravity_moment(m, rot);
  tq.ligament = ligament_moment(m.ligament, alpha);
  tq.ligament_damping = ligament_damping_moment(m.ligament, alpha, omega);
  tq.damping = -T(m.b_arm) * omega;
  tq.external = in.M_ext;
  dydt[0] = omega;
  dydt[1] = tq.total() / tq.J_eff;
  return tq;
}

/// Switching function of muscle i: its unclipped tendon force f0_i [N] (chain.hpp), whose
/// zero is where it goes slack or taut, in either mode.
template <typename T>
T slack_function(const NineMuscleModel& m, const double* l0, const T* y, std::size_t i) {
  const PathState<T> ps = path_state(m.muscles[i].path, m.k, y[0]);
  return tendon_force(m.muscles[i].chain, y + 2 + chain_states * i, ps.l - T(l0[i]), ps.dl * y[1]);
}

/// All switching functions at once, g[i] = slack_function(m, l0, y, i), with one cos/sin of alpha.
template <typename T>
void slack_functions(const NineMuscleModel& m, const double* l0, const T* y, T* g) {
  const Rotation<T> rot(y[0]);
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const PathState<T> ps = path_state(m.muscles[i].path, m.k, rot);
    g[i] = tendon_force(m.muscles[i].chain, y + 2 + chain_states * i, ps.l - T(l0[i]), ps.dl * y[1]);
  }
}

/// Total mechanical energy [J]: the forearm's kinetic energy with the insertion masses,
/// (1/2) J_eff alpha'^2, each chain's energy (its K0 only while taut), gravity's and the
/// ligament's potentials. Conserved when every L_j, b_arm and b_lig are zero and M_ext = 0.
inline double energy(const NineMuscleModel& m, const double* l0, const char* taut, const double* y) {
  const double alpha = y[0], omega = y[1];
  double J_eff = m.J_y;
  double e = 0;
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const MuscleSpec& mu = m.muscles[i];
    const PathState<double> ps = path_state(mu.path, m.k, alpha);
    J_eff += mu.chain.m[0] * ps.dl * ps.dl;
    e += chain_energy(mu.chain, y + 2 + chain_states * i, ps.l - l0[i], taut[i]);
  }
  return e + 0.5 * J_eff * omega * omega + gravity_potential(m, alpha) + ligament_potential(m.ligament, alpha);
}

/// The start of a free fall at rest at alpha0 [rad]: the reference lengths l0 (eq. 2: the
/// paper's relaxed start, l0_i = l_i(alpha0), every chain at rest and unloaded), the state
/// and each muscle's mode. A muscle whose tendon force is exactly zero (all of them, in the
/// relaxed start) is taut when it is being lengthened at the start: by the sign of
/// l_i' alpha'' with alpha'' computed with every such muscle's force zero.
struct Start {
  std::vector<double> l0;
  std::vector<double> y;
  std::vector<char> taut;  ///< per muscle: 1 taut, 0 slack (the mode rhs reads)
};
inline Start relaxed_start(const NineMuscleModel& m, double alpha0, double M_ext0 = 0) {
  Start st;
  const std::size_t n = m.muscles.size();
  st.l0.resize(n);
  st.y.assign(static_cast<std::size_t>(m.state_size()), 0.0);
  st.taut.assign(n, 0);
  st.y[0] = alpha0;
  for (std::size_t i = 0; i < n; ++i) st.l0[i] = path_state(m.muscles[i].path, m.k, alpha0).l;
  std::vector<double> dy(st.y.size());
  const std::vector<char> slack(n, 0);
  Inputs<double> in;
  in.M_ext = M_ext0;
  rhs(m, st.l0.data(), slack.data(), st.y.data(), in, dy.data());
  const double acc = dy[1];
  for (std::size_t i = 0; i < n; ++i) {
    const double dl = path_state(m.muscles[i].path, m.k, alpha0).dl;
    st.taut[i] = dl * acc > 0 ? 1 : 0;
  }
  return st;
}

}  // namespace armfit::nine_muscle
