// The ligaments' non-linear torsion spring Sp (Wojnicz & Wittbrodt, Part II, sec. 2): the
// compensation moment M_y_com that keeps alpha in the admissible range [5, 150] deg. The paper
// names it non-linear and gives no law; armfit's is smooth everywhere and stiffens
// exponentially at both borders:
//
//   M_lig(alpha) = K_lig [exp((alpha_min - alpha)/w) - exp((alpha - alpha_max)/w)],
//
// positive (flexing) near full extension, negative near full flexion, conservative with the
// potential V(alpha) = K_lig w [exp((alpha_min - alpha)/w) + exp((alpha - alpha_max)/w)].
//
// Beyond the paper: the ligaments and capsule also dissipate. armfit adds a damper with the same
// border profile that acts, like the journal's limit damper b_lim (its eqs. 8-9), only while the
// joint moves towards a border:
//   M_d = -b_lig [exp((alpha_min - alpha)/w) min(alpha', 0) + exp((alpha - alpha_max)/w) max(alpha', 0)]
// (b_lig at a border, fading inside the range; continuous, its slope in alpha' jumps at alpha' = 0).
// b_lig = 0 is the paper's spring alone.
#pragma once

#include <cmath>

namespace armfit::nine_muscle {

struct Ligament {
  double alpha_min = 5.0 * M_PI / 180;    ///< border of full extension [rad], in [0, alpha_max)
  double alpha_max = 150.0 * M_PI / 180;  ///< border of full flexion [rad], <= pi
  double K_lig = 0.5;                     ///< moment at a border [N m], >= 0
  double w = 5.0 * M_PI / 180;            ///< stiffening width [rad], > 0 (moment x e per w inside)
  double b_lig = 0;                       ///< damping at a border [N m s/rad], >= 0 (0: the paper)
};

/// M_lig(alpha) [N m] (flexion positive).
template <typename T>
T ligament_moment(const Ligament& s, const T& alpha) {
  using std::exp;
  return T(s.K_lig) * (exp((T(s.alpha_min) - alpha) / T(s.w)) - exp((alpha - T(s.alpha_max)) / T(s.w)));
}

/// M_d(alpha, alpha') [N m]: the ligaments' damper, acting while the joint moves towards a border.
template <typename T>
T ligament_damping_moment(const Ligament& s, const T& alpha, const T& omega) {
  using std::exp;
  if (s.b_lig == 0) return T(0);
  const T towards_extension = omega < T(0) ? omega : T(0);
  const T towards_flexion = omega > T(0) ? omega : T(0);
  return -T(s.b_lig) * (exp((T(s.alpha_min) - alpha) / T(s.w)) * towards_extension +
                        exp((alpha - T(s.alpha_max)) / T(s.w)) * towards_flexion);
}

/// V(alpha) [J] with -dV/dalpha = M_lig.
template <typename T>
T ligament_potential(const Ligament& s, const T& alpha) {
  using std::exp;
  return T(s.K_lig * s.w) * (exp((T(s.alpha_min) - alpha) / T(s.w)) + exp((alpha - T(s.alpha_max)) / T(s.w)));
}

}  // namespace armfit::nine_muscle
