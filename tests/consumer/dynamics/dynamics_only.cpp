// An FES controller prototype using only the header-only dynamics, with a biceps
// contractile force: the active force must flex the elbow (reduce theta'').
#include <cstdio>

#include <armfit/armfit.hpp>
#include <armfit/version.hpp>

int main() {
  armfit::ArmModel<double> m;
  m.arm = {0.92, 0.045, 0.269, 0.045, 0.240, 0.100, 0.123, 0.146, 0.155, 0.340, 0.150, 0.330, 0.035};
  m.limits = {2.618, 0.873};
  m.params = {0.221, 207, 0.0395, 126, 1.99, 0.0361, 0.006};
  m.experiment = armfit::Experiment::extension_vertical;
  m.J = armfit::inertia_eq12(m.arm, 0.0);
  const armfit::Mode mode = armfit::mode_from_state(m, 1.5708, 0.0);
  const double passive = armfit::acceleration(m, mode, 1.5708, 0.0);
  const double active = armfit::acceleration(m, mode, 1.5708, 0.0, armfit::ActiveForces<double>{50.0, 0.0});
  static_assert(armfit::version_number >= 100, "armfit/version.hpp gives the version");
  std::printf("armfit %s, dynamics only: theta'' passive %.3f, with 50 N biceps %.3f rad/s^2\n", armfit::version_string, passive, active);
  return active < passive ? 0 : 1;
}
