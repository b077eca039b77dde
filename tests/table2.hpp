// Tables 2 and 3 of Yu & Wilson (journal), hard-coded for the physics tests, in SI units
// (Table 2 prints lengths in mm; they are given here in m). Kept independent of any subject
// file reader, so the tests do not depend on the I/O code.
#pragma once

#include <array>
#include <stdexcept>

#include "armfit/model.hpp"

namespace armfit_test {

/// One column of Table 2.
struct Table2Subject {
  const char* name;
  double height;     ///< [m]
  double body_mass;  ///< [kg]
  armfit::ArmGeometry<double> arm;
  std::array<double, 3> J;  ///< listed J [kg m^2] with 0, 1, 2 kg in the hand
};

/// Table 2, columns P1..P4. ArmGeometry field order:
/// m_arm, d11, d12, d21, d22, x1t, x2t, x10, x20, l_arm, d_arm, d_load, r_arm.
inline const std::array<Table2Subject, 4>& table2() {
  static const std::array<Table2Subject, 4> t{{
      {"P1", 1.65, 55,
       {0.92, 0.045, 0.269, 0.045, 0.240, 0.100, 0.123, 0.146, 0.155, 0.340, 0.150, 0.330, 0.035},
       {0.0279, 0.133, 0.246}},
      {"P2", 1.75, 74,
       {1.28, 0.050, 0.285, 0.050, 0.255, 0.116, 0.130, 0.150, 0.161, 0.370, 0.163, 0.360, 0.039},
       {0.0589, 0.168, 0.277}},
      {"P3", 1.80, 75,
       {1.88, 0.0375, 0.250, 0.055, 0.248, 0.120, 0.135, 0.155, 0.140, 0.380, 0.168, 0.330, 0.040},
       {0.0912, 0.200, 0.309}},
      {"P4", 1.70, 54,
       {0.96, 0.045, 0.275, 0.050, 0.248, 0.112, 0.126, 0.145, 0.156, 0.340, 0.152, 0.292, 0.035},
       {0.0373, 0.137, 0.235}},
  }};
  return t;
}

/// Table 2 column of subject p (1..4).
inline const Table2Subject& table2(int p) {
  if (p < 1 || p > 4) throw std::out_of_range("table2: subject must be 1..4");
  return table2()[static_cast<std::size_t>(p - 1)];
}

/// The limit angles of sec. 6 (measured on P1, used for all subjects) [rad].
inline armfit::JointLimits<double> journal_limits() { return {2.618, 0.873}; }

/// Table 3, fitted passive parameters of subject p (1..4), in the order
/// b_arm, k_m1, b_m1, k_m2, b_m2, k_lim, b_lim.
inline armfit::PassiveParams<double> table3(int p) {
  static const std::array<armfit::PassiveParams<double>, 4> t{{
      {0.221, 207, 0.0395, 126, 1.99, 0.0361, 6.00e-3},
      {0.285, 218, 0.188, 148, 0.192, 0.0436, 0.306},
      {0.114, 21.4, 0.920, 389, 5.88, 2.33, 0.0733},
      {0.126, 41.4, 0.110, 0.419, 4.57, 1.13e-6, 0.0106},
  }};
  if (p < 1 || p > 4) throw std::out_of_range("table3: subject must be 1..4");
  return t[static_cast<std::size_t>(p - 1)];
}

/// Subject p (1..4) with Table 2 anthropometry, the journal's limits and the listed J values.
inline armfit::Subject subject(int p,
                               armfit::MuscleTorqueSign sign = armfit::MuscleTorqueSign::consistent) {
  const Table2Subject& c = table2(p);
  armfit::Subject s;
  s.name = c.name;
  s.height = c.height;
  s.body_mass = c.body_mass;
  s.arm = c.arm;
  s.limits = journal_limits();
  s.J_listed = {{0.0, c.J[0]}, {1.0, c.J[1]}, {2.0, c.J[2]}};
  s.sign = sign;
  s.gravity = armfit::standard_gravity;
  return s;
}

/// Model of subject p in experiment e (1..3) with hand load m_load [kg].
inline armfit::ArmModel<double> model(int p, const armfit::PassiveParams<double>& params, int e,
                                      double m_load,
                                      armfit::MuscleTorqueSign sign = armfit::MuscleTorqueSign::consistent) {
  const auto ex = armfit::experiment_from_number(e);
  if (!ex) throw std::out_of_range("model: experiment must be 1..3");
  return armfit::make_model(subject(p, sign), params, *ex, m_load);
}

}  // namespace armfit_test
