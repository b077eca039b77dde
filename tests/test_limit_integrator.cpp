// The benchmarks' speed limit (apps/cli/limit_integrator.hpp, a plain Dormand-Prince 5(4) with
// exact switches) computes the same free fall as the independent RK4 reference
// (reference_rk4.hpp), to its tolerance, and converges as the tolerance shrinks: what the
// benchmark times is a correct solution, not a cheaper wrong one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../apps/cli/limit_integrator.hpp"
#include "reference_rk4.hpp"
#include "table2.hpp"

TEST_CASE("limit integrator: agrees with the RK4 reference and converges in the tolerance") {
  std::vector<double> grid;
  for (int k = 0; k <= 400; ++k) grid.push_back(k / 200.0);
  auto p1 = armfit_test::table3(1);
  p1.k_lim = 5.0;  // so that the arm enters the limits (events of every kind)
  double worst[3] = {0, 0, 0};
  long events = 0;
  for (int subject : {1, 3}) {
    const armfit::PassiveParams<double> params = subject == 1 ? p1 : armfit_test::table3(3);
    for (int e = 1; e <= 3; ++e) {
      for (double load : {0.0, 2.0}) {
        const auto m = armfit_test::model(subject, params, e, load);
        const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
        armfit_test::RefOptions ro;
        ro.h = 2.5e-5;
        const auto ref = armfit_test::rk4_reference(m, th0, grid, ro);
        REQUIRE(ref.ok);
        const double rtols[3] = {1e-6, 1e-8, 1e-10};
        for (int i = 0; i < 3; ++i) {
          armfit_bench::DormandPrinceLimit dp(rtols[i], rtols[i] * 1e-2);
          std::vector<double> theta;
          const armfit_bench::LimitResult r = dp.simulate(m, th0, grid, theta);
          REQUIRE(r.ok);
          if (i == 2) {
            INFO("experiment " << e << ", " << load << " kg");
            CHECK(r.events == static_cast<long>(ref.events.size()));
            events += r.events;
          }
          for (std::size_t k = 0; k < grid.size(); ++k)
            worst[i] = std::max(worst[i], std::fabs(theta[k] - ref.theta[k]));
        }
      }
    }
  }
  CHECK(events >= 12);
  CHECK(worst[0] < 1e-3);   // the fit's tolerance
  CHECK(worst[2] < 1e-7);
  CHECK(worst[1] < worst[0] / 10);  // converges: each hundredfold tighter tolerance, tenfold closer at least
  CHECK(worst[2] < worst[1] / 10);
  WARN("limit integrator vs RK4 reference, 12 runs: max |theta error| " << worst[0] << ", " << worst[1] << ", "
       << worst[2] << " rad at rtol 1e-6, 1e-8, 1e-10; " << events << " events");
}
