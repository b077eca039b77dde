// Independent reference integrator for the hybrid arm model: classical fixed-step RK4 on
// (theta, theta') with the right-hand side of one held armfit::Mode, and exact switch handling.
//
// After every step the switching functions (armfit::switching_functions, evaluated in the held
// mode) are compared with their values at the step start. If any changed sign, the fraction s
// of the step at which the earliest one reaches zero is found by bracketing on s (Illinois
// false position with a bisection safeguard), re-doing the RK4 step from the step start with
// step h*s, until the bracket is shorter than 1e-13 s. The partial step to the far end of the
// bracket is taken (so the crossed function has its new sign), the event is recorded, and the
// mode is recomputed with armfit::mode_from_state given the crossing directions. Output lands
// exactly on the grid times. Nothing here shares code with the CVODE simulator.
//
// Candidate terms (armfit/terms/) get their inputs as the simulator defines them: the
// time since grid[0], the rest angle theta0, and for the stretch reflex the muscles'
// lengthening velocities reflex_delay earlier, by cubic Hermite interpolation of this
// integrator's own step ends (zero before grid[0]; the delayed time of every RK4 stage
// lies within the stored steps, as h << reflex_delay).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "armfit/model.hpp"

namespace armfit_test {

struct RefEvent {
  double t;       ///< event time [s]
  int index;      ///< armfit::SwitchIndex
  int direction;  ///< +1 increasing, -1 decreasing
  double theta;   ///< state just past the root [rad]
  double omega;   ///< [rad/s]
};

struct RefOptions {
  double h = 1e-4;             ///< RK4 step [s]
  double event_dt = 1e-13;     ///< bracket width at which a switching time is accepted [s]
  int max_events = 100000;     ///< guard against chattering
};

struct RefTrajectory {
  std::vector<double> t, theta, omega;
  std::vector<RefEvent> events;
  long steps = 0;
  bool ok = true;
};

using RefActiveForces = std::function<armfit::ActiveForces<double>(double)>;

namespace detail {

using State = std::array<double, 2>;

/// Step ends (t, theta, theta', theta'') for the delayed inputs of the stretch reflex.
struct StepEnd {
  double t, theta, omega, acc;
};

struct Rk4 {
  const armfit::ArmModel<double>& m;
  const RefActiveForces* active;
  double t0 = 0;          ///< start of the motion (the release)
  double theta_rest = 0;  ///< theta0
  const std::vector<StepEnd>* history = nullptr;

  armfit::ActiveForces<double> fce(double t) const {
    return active && *active ? (*active)(t) : armfit::ActiveForces<double>{};
  }
  armfit::EffectInputs<double> inputs(double t) const {
    armfit::EffectInputs<double> in;
    in.t = t - t0;
    in.theta_rest = theta_rest;
    const double lag = armfit::delayed_state_lag(m.effects);
    const double td = t - lag;
    if (lag > 0 && td > t0 && history && !history->empty()) {
      const std::vector<StepEnd>& H = *history;
      double th = H.back().theta, om = H.back().omega;
      if (td < H.back().t) {
        // Last node at or before td (of equal times, the later: the state after a switch).
        auto it = std::upper_bound(H.begin(), H.end(), td, [](double v, const StepEnd& e) { return v < e.t; });
        const StepEnd& a = *(it - 1);
        const StepEnd& b = *it;
        const double dt = b.t - a.t, s = (td - a.t) / dt;
        const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
        const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
        th = h00 * a.theta + h10 * dt * a.omega + h01 * b.theta + h11 * dt * b.omega;
        om = h00 * a.omega + h10 * dt * a.acc + h01 * b.omega + h11 * dt * b.acc;
      }
      in.v_delayed = {armfit::biceps_path(m.arm, th).dl * om, armfit::triceps_path(m.arm, th).dl * om};
    }
    return in;
  }
  double acc(const armfit::Mode& mode, double t, double th, double om) const {
    return armfit::acceleration(m, mode, th, om, fce(t), inputs(t));
  }
  State step(const armfit::Mode& mode, double t, const State& y, double h) const {
    const double k1t = y[1];
    const double k1w = acc(mode, t, y[0], y[1]);
    const double k2t = y[1] + 0.5 * h * k1w;
    const double k2w = acc(mode, t + 0.5 * h, y[0] + 0.5 * h * k1t, y[1] + 0.5 * h * k1w);
    const double k3t = y[1] + 0.5 * h * k2w;
    const double k3w = acc(mode, t + 0.5 * h, y[0] + 0.5 * h * k2t, y[1] + 0.5 * h * k2w);
    const double k4t = y[1] + h * k3w;
    const double k4w = acc(mode, t + h, y[0] + h * k3t, y[1] + h * k3w);
    return {y[0] + h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t),
            y[1] + h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w)};
  }
  std::array<double, armfit::switch_count> g(const armfit::Mode& mode, double t, const State& y) const {
    std::array<double, armfit::switch_count> v{};
    armfit::switching_functions(m, mode, y[0], y[1], fce(t), v.data(), inputs(t));
    return v;
  }
  armfit::Mode mode_at(double t, const State& y, const int* crossing) const {
    return armfit::mode_from_state(m, y[0], y[1], fce(t), crossing, inputs(t));
  }
};

inline int sgn(double v) { return (v > 0) - (v < 0); }

}  // namespace detail

/// Simulates from rest at theta0 at time grid[0] and samples theta, theta' at every grid time
/// (strictly increasing). Passive unless `active` is given.
inline RefTrajectory rk4_reference(const armfit::ArmModel<double>& m, double theta0,
                                   const std::vector<double>& grid, RefOptions opt = {},
                                   const RefActiveForces* active = nullptr) {
  using detail::State;
  if (grid.empty()) throw std::invalid_argument("rk4_reference: empty grid");
  std::vector<detail::StepEnd> history;
  const detail::Rk4 rk{m, active, grid[0], theta0, &history};
  RefTrajectory out;
  double t = grid[0];
  State y{theta0, 0.0};
  armfit::Mode mode = rk.mode_at(t, y, nullptr);
  const bool reflex = armfit::delayed_state_lag(m.effects) > 0;
  auto record = [&] {
    if (reflex) history.push_back({t, y[0], y[1], rk.acc(mode, t, y[0], y[1])});
  };
  record();
  out.t.push_back(t);
  out.theta.push_back(y[0]);
  out.omega.push_back(y[1]);

  for (std::size_t k = 1; k < grid.size(); ++k) {
    const double target = grid[k];
    while (t < target) {
      const double remaining = target - t;
      const bool land = remaining <= opt.h * (1.0 + 1e-9);
      const double hs = land ? remaining : opt.h;
      const auto g0 = rk.g(mode, t, y);
      const State y1 = rk.step(mode, t, y, hs);
      const auto g1 = rk.g(mode, t + hs, y1);
      ++out.steps;

      std::array<bool, armfit::switch_count> crossed{};
      bool any = false;
      for (int i = 0; i < armfit::switch_count; ++i) {
        crossed[i] = detail::sgn(g0[i]) * detail::sgn(g1[i]) < 0;
        any = any || crossed[i];
      }
      if (!any) {
        y = y1;
        t = land ? target : t + hs;
        record();
        continue;
      }

      // Earliest root among the crossed functions, as a fraction of the step.
      double s_first = 2.0;
      for (int i = 0; i < armfit::switch_count; ++i) {
        if (!crossed[i]) continue;
        double lo = 0.0, hi = 1.0, glo = g0[i], ghi = g1[i];
        int side = 0;  // Illinois bookkeeping
        while ((hi - lo) * hs > opt.event_dt) {
          double s = (lo * ghi - hi * glo) / (ghi - glo);
          // Bisection safeguard: keep s well inside the bracket.
          const double w = hi - lo;
          if (!(s > lo + 0.01 * w && s < hi - 0.01 * w)) s = 0.5 * (lo + hi);
          const State ys = rk.step(mode, t, y, hs * s);
          const double gs = rk.g(mode, t + hs * s, ys)[i];
          if (gs == 0.0 || detail::sgn(gs) == detail::sgn(g0[i])) {
            // A value exactly zero counts as not yet crossed: the step is taken to the far
            // end of the bracket, where the function has its new sign.
            lo = s;
            if (gs != 0.0) glo = gs;
            if (side == -1) ghi *= 0.5;
            side = -1;
          } else {
            hi = s;
            ghi = gs;
            if (side == +1) glo *= 0.5;
            side = +1;
          }
        }
        s_first = std::min(s_first, hi);
      }

      const double h_ev = hs * s_first;
      const State ye = rk.step(mode, t, y, h_ev);
      const double te = t + h_ev;
      const auto ge = rk.g(mode, te, ye);
      std::array<int, armfit::switch_count> direction{};
      for (int i = 0; i < armfit::switch_count; ++i) {
        if (detail::sgn(g0[i]) * detail::sgn(ge[i]) < 0) {
          direction[i] = detail::sgn(ge[i]);
          out.events.push_back({te, i, direction[i], ye[0], ye[1]});
        }
      }
      if (static_cast<int>(out.events.size()) > opt.max_events) {
        out.ok = false;
        return out;
      }
      y = ye;
      t = te;
      record();  // with the acceleration of the mode before the switch
      mode = rk.mode_at(t, y, direction.data());
      record();  // and after it
    }
    out.t.push_back(target);
    out.theta.push_back(y[0]);
    out.omega.push_back(y[1]);
  }
  return out;
}

}  // namespace armfit_test
