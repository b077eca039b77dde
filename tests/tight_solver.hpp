// The solver settings of tests that compare against an analytic or reference solution: tight
// enough that the integrator's error is far below what the test asserts.
#pragma once

#include "simulate/simulator.hpp"

namespace armfit_test {

inline armfit::SolverOptions tight() {
  armfit::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.max_steps = 2000000;
  o.max_events = 100000;
  return o;
}

}  // namespace armfit_test
