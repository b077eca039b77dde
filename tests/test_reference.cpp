// Physics test: the CVODE Simulator against the independent fixed-step RK4 reference with
// located switches (reference_rk4.hpp): trajectories on the 200 Hz grid of the journal's
// recordings over the 2 s the MAE uses, and every located switching time.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "reference_rk4.hpp"
#include "simulate/simulator.hpp"
#include "table2.hpp"

namespace {

std::vector<double> grid_200hz_2s() {
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(k / 200.0);
  return t;
}

struct ParamSet {
  std::string name;
  int subject;
  armfit::PassiveParams<double> params;
};

std::vector<ParamSet> param_sets() {
  auto p1 = armfit_test::table3(1);
  p1.k_lim = 5.0;  // Table 3's 0.0361 Nm/rad does not stop the arm (see model notes)
  return {{"P1 Table 3, k_lim 5", 1, p1}, {"P3 Table 3", 3, armfit_test::table3(3)}};
}

std::string describe(const std::vector<armfit_test::RefEvent>& ev) {
  std::ostringstream s;
  for (const auto& e : ev) s << "(" << e.t << ", " << e.index << ", " << e.direction << ") ";
  return s.str();
}

std::string describe(const std::vector<armfit::SwitchEvent>& ev) {
  std::ostringstream s;
  for (const auto& e : ev) s << "(" << e.t << ", " << e.index << ", " << e.direction << ") ";
  return s.str();
}

struct Comparison {
  double max_theta_error = 0;
  double max_event_dt = 0;
  bool same_events = false;
};

Comparison compare(const armfit::Trajectory& tr, const std::vector<armfit::SwitchEvent>& ev,
                   const armfit_test::RefTrajectory& ref) {
  Comparison c;
  for (std::size_t k = 0; k < ref.t.size(); ++k)
    c.max_theta_error = std::max(c.max_theta_error, std::fabs(tr.theta[k] - ref.theta[k]));
  c.same_events = ev.size() == ref.events.size();
  for (std::size_t i = 0; c.same_events && i < ev.size(); ++i) {
    c.same_events = ev[i].index == ref.events[i].index && ev[i].direction == ref.events[i].direction;
    c.max_event_dt = std::max(c.max_event_dt, std::fabs(ev[i].t - ref.events[i].t));
  }
  return c;
}

}  // namespace

TEST_CASE("reference: Simulator at tight tolerance agrees with the RK4 reference") {
  const auto t = grid_200hz_2s();
  armfit::SolverOptions tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-12;
  tight.max_steps = 1000000;
  armfit::Simulator sim_tight(tight);
  armfit::Simulator sim_default{armfit::SolverOptions{}};
  double worst_tight = 0, worst_tight_dt = 0, worst_default = 0, worst_default_dt = 0;
  int total_events = 0;
  for (const auto& ps : param_sets()) {
    for (int e = 1; e <= 3; ++e) {
      for (double load : {0.0, 1.0, 2.0}) {
        const auto m = armfit_test::model(ps.subject, ps.params, e, load);
        const double th0 = armfit::nominal_theta0(m.experiment, m.limits.theta_lim1);
        const auto ref = armfit_test::rk4_reference(m, th0, t);
        REQUIRE(ref.ok);
        INFO(ps.name << ", experiment " << e << ", " << load << " kg");
        INFO("reference events: " << describe(ref.events));

        armfit::Trajectory tr;
        const auto r = sim_tight.simulate(m, th0, t, tr);
        INFO("status " << armfit::to_string(r.status) << " " << r.message);
        REQUIRE(r.ok());
        INFO("simulator events: " << describe(sim_tight.events()));
        const Comparison c = compare(tr, sim_tight.events(), ref);
        CHECK(c.max_theta_error < 1e-6);
        CHECK(c.same_events);
        CHECK(c.max_event_dt < 1e-7);
        worst_tight = std::max(worst_tight, c.max_theta_error);
        worst_tight_dt = std::max(worst_tight_dt, c.max_event_dt);
        total_events += static_cast<int>(ref.events.size());

        armfit::Trajectory trd;
        const auto rd = sim_default.simulate(m, th0, t, trd);
        REQUIRE(rd.ok());
        const Comparison cd = compare(trd, sim_default.events(), ref);
        CHECK(cd.max_theta_error < 1e-3);
        worst_default = std::max(worst_default, cd.max_theta_error);
        if (cd.same_events) worst_default_dt = std::max(worst_default_dt, cd.max_event_dt);
        std::cout << "reference: " << ps.name << ", exp " << e << ", " << load << " kg: "
                  << ref.events.size() << " events; tight max|dtheta| " << c.max_theta_error
                  << " rad, max|dt_event| " << c.max_event_dt << " s" << (c.same_events ? "" : " (EVENTS DIFFER)")
                  << "; default max|dtheta| " << cd.max_theta_error << " rad, max|dt_event| "
                  << cd.max_event_dt << " s" << (cd.same_events ? "" : " (events differ)") << "\n";
      }
    }
  }
  CHECK(total_events >= 18);  // the runs do go through switches
  WARN("reference: over 18 runs, rtol 1e-10: max |theta error| " << worst_tight << " rad, max event-time error "
       << worst_tight_dt << " s; SolverOptions{} (rtol 1e-6): max |theta error| " << worst_default
       << " rad, max event-time error " << worst_default_dt << " s");
}

TEST_CASE("reference: the RK4 reference converges at fourth order and locates events") {
  // Self-check of the reference: halving h shrinks the error ~16x (against h/4 as truth),
  // and located event times converge. Experiment 2, P1, k_lim 5, 1 kg: limits entered.
  auto p = armfit_test::table3(1);
  p.k_lim = 5.0;
  const auto m = armfit_test::model(1, p, 2, 1.0);
  const auto t = grid_200hz_2s();
  armfit_test::RefOptions o1, o2, o4;
  o1.h = 4e-3;
  o2.h = 2e-3;
  o4.h = 2.5e-4;
  const auto r1 = armfit_test::rk4_reference(m, m.limits.theta_lim1, t, o1);
  const auto r2 = armfit_test::rk4_reference(m, m.limits.theta_lim1, t, o2);
  const auto r4 = armfit_test::rk4_reference(m, m.limits.theta_lim1, t, o4);
  REQUIRE(r4.events.size() >= 3);
  REQUIRE(r1.events.size() == r4.events.size());
  REQUIRE(r2.events.size() == r4.events.size());
  double e1 = 0, e2 = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    e1 = std::max(e1, std::fabs(r1.theta[k] - r4.theta[k]));
    e2 = std::max(e2, std::fabs(r2.theta[k] - r4.theta[k]));
  }
  INFO("errors " << e1 << " " << e2 << " ratio " << e1 / e2);
  CHECK(e1 / e2 > 10.0);
  CHECK(e1 / e2 < 25.0);
  for (std::size_t i = 0; i < r4.events.size(); ++i) {
    CHECK(r1.events[i].index == r4.events[i].index);
    CHECK(r1.events[i].t == Approx(r4.events[i].t).margin(1e-6));
  }
  // Every event lies on its surface: theta at a limit event is the limit angle, theta' at a
  // limit-rate event is zero, the unclipped muscle force at a slack event is zero.
  for (const auto& ev : r4.events) {
    INFO("event t " << ev.t << " index " << ev.index);
    CHECK(ev.t > 0);
    CHECK(ev.t < 2.0);
    std::array<double, armfit::switch_count> g{};
    armfit::Mode in_zone;
    in_zone.zone = armfit::LimitZone::extension;
    armfit::switching_functions(m, in_zone, ev.theta, ev.omega, {}, g.data());
    const double scale = ev.index >= armfit::switch_biceps ? 1e-9 : 1e-11;
    CHECK(std::fabs(g[static_cast<std::size_t>(ev.index)]) < scale);
  }
}
