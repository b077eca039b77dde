// Counts heap allocations during repeated simulations: after the first, a Simulator must
// allocate nothing (the fit runs hundreds of thousands of them). Global operator new is
// replaced, so this test has a binary of its own.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "simulate/simulator.hpp"

// GCC 12 flags free() of a pointer from the replaced operator new as a mismatch once both
// are inlined here; they are a matched pair by construction.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

armfit::ArmModel<double> p1_model(armfit::Experiment e, double load) {
  armfit::Subject s;
  s.arm = {0.92, 0.045, 0.269, 0.045, 0.240, 0.100, 0.123, 0.146, 0.155, 0.340, 0.150, 0.330, 0.035};
  s.limits = {2.618, 0.873};
  // Table 3 of P1, but a limit spring that stops the arm, so limit events happen too.
  const armfit::PassiveParams<double> p{0.221, 207, 0.0395, 126, 1.99, 5.0, 0.5};
  return armfit::make_model(s, p, e, load);
}

}  // namespace

TEST_CASE("simulations after the first allocate nothing", "[alloc]") {
  armfit::Simulator sim;
  armfit::Trajectory traj;
  const std::vector<double> grid = armfit::uniform_grid(2.0, 200.0);
  const armfit::ActiveForceFunction tone = [](double t) {
    return armfit::ActiveForces<double>{t < 0.5 ? 3.0 : 0.0, 0.0};
  };
  std::vector<armfit::ArmModel<double>> models;
  for (int e = 1; e <= 3; ++e)
    for (double load : {0.0, 1.0, 2.0}) models.push_back(p1_model(*armfit::experiment_from_number(e), load));

  long events = 0;
  for (const auto& m : models) sim.simulate(m, armfit::nominal_theta0(m.experiment, 2.618), grid, traj);
  const long before = allocations.load();
  for (int rep = 0; rep < 3; ++rep) {
    for (const auto& m : models) {
      const double theta0 = armfit::nominal_theta0(m.experiment, 2.618);
      const armfit::SimResult r = sim.simulate(m, theta0, grid, traj);
      REQUIRE(r.ok());
      events += r.events;
      REQUIRE(sim.simulate(m, theta0, grid, traj, &tone).ok());
    }
  }
  CHECK(allocations.load() - before == 0);
  CHECK(events > 0);  // the runs did cross switching surfaces
}
