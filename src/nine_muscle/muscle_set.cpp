#include "nine_muscle/muscle_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armfit::nine_muscle {

ChainParams default_chain(const MuscleSpec& mu, double kappa, double eta) {
  if (!(kappa > 0) || !std::isfinite(kappa))
    throw std::invalid_argument("default_chain: kappa of " + mu.name + " must be > 0");
  if (!(eta >= 0) || !std::isfinite(eta))
    throw std::invalid_argument("default_chain: eta of " + mu.name + " must be >= 0");
  const double F = mu.max_isometric_force, l_opt = mu.optimal_fiber_length;
  if (!(F > 0) || !(l_opt > 0))
    throw std::invalid_argument("default_chain: " + mu.name + " needs F_max > 0 and l_opt > 0");
  const double M = muscle_density * F * l_opt / specific_tension;
  const double k_m = kappa * F / l_opt;
  const double b_m = eta * F / l_opt;
  const double k_t = 35.0 * F / std::max(mu.tendon_slack_length, 0.01);
  ChainParams c;
  c.m = {M / 8, M / 4, M / 4, M / 4, M / 8};
  c.K = {2 * k_t, 3 * k_m, 3 * k_m, 3 * k_m, 2 * k_t};
  const double L_t = 2 * std::sqrt(c.K[0] * c.m[1]);  // damping ratio 1 (see muscle_set.hpp)
  c.L = {L_t, 3 * b_m, 3 * b_m, 3 * b_m, L_t};
  return c;
}

namespace {

double pick(const std::vector<double>& v, std::size_t i, double dflt, const char* name) {
  if (v.empty()) return dflt;
  if (v.size() <= i)
    throw std::invalid_argument(std::string("NinePassiveParams: ") + name + " has fewer entries than muscles");
  return v[i];
}

NineMuscleModel base_model(const MuscleData& d, const NinePassiveParams& p) {
  if (!(p.K_lig >= 0) || !(p.w_lig > 0) || !(p.b_arm >= 0))
    throw std::invalid_argument("NinePassiveParams: K_lig >= 0, w_lig > 0, b_arm >= 0 required");
  if ((!p.kappa.empty() && p.kappa.size() != d.muscles.size()) || (!p.eta.empty() && p.eta.size() != d.muscles.size()))
    throw std::invalid_argument("NinePassiveParams: kappa and eta need one entry per muscle (or none)");
  NineMuscleModel m;
  m.muscles = d.muscles;
  for (std::size_t i = 0; i < m.muscles.size(); ++i)
    m.muscles[i].chain = default_chain(m.muscles[i], pick(p.kappa, i, NinePassiveParams::default_kappa, "kappa"),
                                       pick(p.eta, i, NinePassiveParams::default_eta, "eta"));
  m.k = d.axis;
  m.b_arm = p.b_arm;
  m.ligament.K_lig = p.K_lig;
  m.ligament.w = p.w_lig;
  return m;
}

}  // namespace

NineMuscleModel make_nine_muscle_model(const MuscleData& d, const Subject& s, Experiment e, double m_load,
                                       const NinePassiveParams& p, double beta) {
  NineMuscleModel m = base_model(d, p);
  m.J_y = s.J(m_load);
  const Vec3<double>& c = d.arm26.com_forearm_m;
  const double cn = std::sqrt(dot(c, c));
  if (!(cn > 0)) throw std::invalid_argument("make_nine_muscle_model: the data's centre of mass is at the axis");
  const double moment = s.arm.m_arm * s.arm.d_arm + m_load * s.arm.d_load;
  m.mass_moment = {moment * c[0] / cn, moment * c[1] / cn, moment * c[2] / cn};
  m.gravity = gravity_in_humerus_frame(posture_angle(e), beta, s.gravity);
  m.ligament.alpha_min = M_PI - s.limits.theta_lim1;
  m.ligament.alpha_max = M_PI - s.limits.theta_lim2;
  return m;
}

NineMuscleModel make_nine_muscle_model(const MuscleData& d, const NinePassiveParams& p, double phi, double beta) {
  NineMuscleModel m = base_model(d, p);
  m.J_y = d.arm26.J_about_axis_kgm2;
  const double mass = d.arm26.mass_kg;
  const Vec3<double>& c = d.arm26.com_forearm_m;
  m.mass_moment = {mass * c[0], mass * c[1], mass * c[2]};
  m.gravity = gravity_in_humerus_frame(phi, beta, 9.81);
  m.ligament.alpha_min = 5.0 * M_PI / 180;
  m.ligament.alpha_max = 150.0 * M_PI / 180;
  return m;
}

}  // namespace armfit::nine_muscle
