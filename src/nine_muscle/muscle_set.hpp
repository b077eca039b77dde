// The passive parameters of the nine-muscle model and its default rheological chains: armfit's
// choice, as no published values exist (Wojnicz & Wittbrodt, Part II, give the structure of
// Fig. 3B but no masses, springs or dampers); docs/nine-muscle-model.md gives the derivation.
#pragma once

#include <vector>

#include "armfit/experiment.hpp"
#include "armfit/subject.hpp"
#include "muscle_data.hpp"

namespace armfit::nine_muscle {

/// Muscle density [kg/m^3] and specific tension [Pa] of the default chain's mass.
inline constexpr double muscle_density = 1060.0;
inline constexpr double specific_tension = 0.3e6;

/// The passive parameters, per muscle in data order (an empty kappa or eta: the default for
/// every muscle).
struct NinePassiveParams {
  std::vector<double> kappa;   ///< stiffness scale [-], > 0: belly stiffness k_m = kappa F_max / l_opt (default 0.01)
  std::vector<double> eta;     ///< damping time [s], >= 0: belly damping b_m = eta F_max / l_opt (default 2e-4)
  double K_lig = 0.5;                  ///< ligament moment at a border [N m], >= 0
  double w_lig = 5.0 * M_PI / 180.0;   ///< ligament stiffening width [rad], > 0
  double b_arm = 0.05;                 ///< joint damping [N m s/rad], >= 0

  static constexpr double default_kappa = 0.01;
  static constexpr double default_eta = 2e-4;
};

/// The default chain of one muscle (docs/nine-muscle-model.md, sec. 4):
///   muscle mass M = rho F_max l_opt / sigma, m = [M/8, M/4, M/4, M/4, M/8];
///   belly k_m = kappa F_max / l_opt, b_m = eta F_max / l_opt, split into three equal
///   Kelvin-Voigt parts in series: K1 = K2 = K3 = 3 k_m, L1 = L2 = L3 = 3 b_m;
///   tendon k_t = 35 F_max / max(l_ts, 0.01 m) in two halves: K0 = K4 = 2 k_t;
///   L0 = L4 = 2 sqrt(K0 m1) (the tendon end mass critically damped: its 400-600 Hz mode is an
///   artefact of lumping the muscle into five masses that nothing measures; lightly damped, it
///   rings after every jerk and limits the integrator to BDF3 and small steps).
/// Throws std::invalid_argument for kappa <= 0, eta < 0 or a muscle without F_max, l_opt.
ChainParams default_chain(const MuscleSpec& m, double kappa, double eta);

/// The model of one subject's configuration: the data's muscles with default chains from p,
/// J_y = s.J(m_load), mass_moment = (m_arm d_arm + m_load d_load) times the unit direction of
/// the data's arm26 centre of mass, gravity = gravity_in_humerus_frame(posture_angle(e), beta,
/// s.gravity), ligament borders from the subject's joint limits (journal theta is the included
/// angle, alpha = pi - theta): alpha_min = pi - theta_lim1, alpha_max = pi - theta_lim2.
NineMuscleModel make_nine_muscle_model(const MuscleData& d, const Subject& s, Experiment e, double m_load,
                                       const NinePassiveParams& p, double beta = 0);

/// The data's own forearm (arm26 mass times centre of mass, arm26 J about the axis), the
/// paper's borders [5, 150] deg, g = 9.81 m/s^2, posture phi [rad] and abduction beta [rad].
NineMuscleModel make_nine_muscle_model(const MuscleData& d, const NinePassiveParams& p, double phi, double beta);

}  // namespace armfit::nine_muscle
