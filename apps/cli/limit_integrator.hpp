// The benchmarks' speed limit: a plain Dormand-Prince 5(4) integrator of the passive arm
// with exact switch location, no library (docs/cvode-build.md, "The limit").
//
// It shares the model (armfit/model.hpp: acceleration, switching_functions, mode_from_state,
// the TermSet the simulator picks)
// with the simulator and nothing else: its own steps, error control, dense output, event
// location and output sampling. It is what a hand-written integrator costs on this model, so
// that the benchmark can say how far the CVODE simulator is from it, measured in the same
// run. It is not used by the engine.
//
// Method (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.4-II.6): the explicit RK pair of
// Dormand & Prince with FSAL, error norm sqrt(mean((err_i / (atol + rtol max(|y0_i|,
// |y1_i|)))^2)), step factor 0.9 err^(-1/5) within [0.2, 5] (at most 1 after a rejection),
// the initial step of their hinit; dense output of order 4 (their contd5 coefficients).
// After each accepted step the switching functions of the held mode are evaluated at its
// end; a sign change is located on the dense output by the Illinois false-position method
// to 1e-13 s relative, the mode changes there and the integration restarts at the root.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "armfit/model.hpp"

namespace armfit_bench {

struct LimitResult {
  bool ok = true;
  long steps = 0, rejected = 0, rhs_evals = 0, g_evals = 0, events = 0;
};

/// Passive free fall from rest at theta0 at grid[0], theta sampled at every grid time (the
/// grid strictly increasing). Models whose terms read the delayed state are not supported.
class DormandPrinceLimit {
 public:
  DormandPrinceLimit(double rtol, double atol) : rtol_(rtol), atol_(atol) {}

  LimitResult simulate(const armfit::ArmModel<double>& m, double theta0, const std::vector<double>& grid,
                       std::vector<double>& theta_out) {
    using State = std::array<double, 2>;
    LimitResult r;
    theta_out.resize(grid.size());
    const double t0 = grid.front(), t_end = grid.back();
    armfit::EffectInputs<double> in;
    in.theta_rest = theta0;
    // The model evaluated as the simulator evaluates it: the journal's model without the
    // per-term checks when no candidate term is on.
    const bool terms_on = m.effects.any();
    using armfit::TermSet;
    auto f = [&](const armfit::Mode& mode, double t, const State& y) {
      in.t = t - t0;
      ++r.rhs_evals;
      return State{y[1], terms_on ? armfit::acceleration(m, mode, y[0], y[1], {}, in)
                                  : armfit::acceleration<TermSet::none>(m, mode, y[0], y[1], {}, in)};
    };
    auto g = [&](const armfit::Mode& mode, double t, const State& y) {
      in.t = t - t0;
      ++r.g_evals;
      std::array<double, armfit::switch_count> v;
      if (terms_on)
        armfit::switching_functions(m, mode, y[0], y[1], {}, v.data(), in);
      else
        armfit::switching_functions<TermSet::none>(m, mode, y[0], y[1], {}, v.data(), in);
      return v;
    };
    auto norm = [&](const State& e, const State& y0, const State& y1) {
      double s = 0;
      for (int i = 0; i < 2; ++i) {
        const double w = atol_ + rtol_ * std::max(std::fabs(y0[i]), std::fabs(y1[i]));
        s += (e[i] / w) * (e[i] / w);
      }
      return std::sqrt(0.5 * s);
    };

    double t = t0;
    State y{theta0, 0.0};
    in.t = 0;
    armfit::Mode mode = armfit::mode_from_state(m, y[0], y[1], {}, nullptr, in);
    std::size_t next = 0;
    theta_out[next++] = y[0];
    bool restart = true;
    State k1{};
    double h = 0;
    std::array<double, armfit::switch_count> g0{};

    while (next < grid.size()) {
      if (restart) {
        k1 = f(mode, t, y);
        g0 = g(mode, t, y);
        h = initial_step(f, mode, t, y, k1, t_end - t, norm);
        restart = false;
      }
      if (r.steps > 100000) {
        r.ok = false;
        return r;
      }
      const bool last = t + h >= t_end - 1e-12 * std::fabs(t_end);
      const double hs = last ? t_end - t : h;
      // The stages (Dormand & Prince's Butcher tableau).
      auto lin = [&](std::initializer_list<std::pair<double, const State*>> terms) {
        State z = y;
        for (const auto& [c, k] : terms) {
          z[0] += hs * c * (*k)[0];
          z[1] += hs * c * (*k)[1];
        }
        return z;
      };
      const State k2 = f(mode, t + hs / 5, lin({{1.0 / 5, &k1}}));
      const State k3 = f(mode, t + 3 * hs / 10, lin({{3.0 / 40, &k1}, {9.0 / 40, &k2}}));
      const State k4 = f(mode, t + 4 * hs / 5, lin({{44.0 / 45, &k1}, {-56.0 / 15, &k2}, {32.0 / 9, &k3}}));
      const State k5 = f(mode, t + 8 * hs / 9,
                         lin({{19372.0 / 6561, &k1}, {-25360.0 / 2187, &k2}, {64448.0 / 6561, &k3}, {-212.0 / 729, &k4}}));
      const State k6 = f(mode, t + hs,
                         lin({{9017.0 / 3168, &k1}, {-355.0 / 33, &k2}, {46732.0 / 5247, &k3}, {49.0 / 176, &k4},
                              {-5103.0 / 18656, &k5}}));
      const State y1 = lin({{35.0 / 384, &k1}, {500.0 / 1113, &k3}, {125.0 / 192, &k4}, {-2187.0 / 6784, &k5},
                            {11.0 / 84, &k6}});
      const State k7 = f(mode, t + hs, y1);
      State e;
      for (int i = 0; i < 2; ++i)
        e[i] = hs * (71.0 / 57600 * k1[i] - 71.0 / 16695 * k3[i] + 71.0 / 1920 * k4[i] - 17253.0 / 339200 * k5[i] +
                     22.0 / 525 * k6[i] - 1.0 / 40 * k7[i]);
      const double err = norm(e, y, y1);
      if (!std::isfinite(err)) {
        r.ok = false;
        return r;
      }
      if (err > 1) {
        ++r.rejected;
        h = hs * std::max(0.2, 0.9 * std::pow(err, -0.2));
        continue;
      }
      ++r.steps;
      // Dense output of order 4 on [t, t + hs]: y(t + s hs) = c0 + s (c1 + (1-s) (c2 + s (c3 + (1-s) c4))).
      std::array<State, 5> c;
      for (int i = 0; i < 2; ++i) {
        const double dy = y1[i] - y[i], bspl = hs * k1[i] - dy;
        c[0][i] = y[i];
        c[1][i] = dy;
        c[2][i] = bspl;
        c[3][i] = dy - hs * k7[i] - bspl;
        c[4][i] = hs * (-12715105075.0 / 11282082432 * k1[i] + 87487479700.0 / 32700410799 * k3[i] -
                        10690763975.0 / 1880347072 * k4[i] + 701980252875.0 / 199316789632 * k5[i] -
                        1453857185.0 / 822651844 * k6[i] + 69997945.0 / 29380423 * k7[i]);
      }
      const double t_lo = t;
      auto dense = [&](double tt) {
        const double s = (tt - t_lo) / hs, s1 = 1 - s;
        State z;
        for (int i = 0; i < 2; ++i) z[i] = c[0][i] + s * (c[1][i] + s1 * (c[2][i] + s * (c[3][i] + s1 * c[4][i])));
        return z;
      };
      const double t_hi = last ? t_end : t + hs;
      const auto g1 = g(mode, t_hi, y1);
      // The earliest sign change among the switching functions, by Illinois false position.
      double t_root = t_hi;
      int first = -1;
      for (int i = 0; i < armfit::switch_count; ++i) {
        if (!(g0[i] * g1[i] < 0)) continue;
        double lo = t_lo, hi = t_hi, glo = g0[i], ghi = g1[i];
        int side = 0;
        while (hi - lo > 1e-13 * std::max(1.0, std::fabs(hi))) {
          double tm = (lo * ghi - hi * glo) / (ghi - glo);
          const double w = hi - lo;
          if (!(tm > lo + 0.01 * w && tm < hi - 0.01 * w)) tm = 0.5 * (lo + hi);
          const double gm = g(mode, tm, dense(tm))[i];
          if ((gm > 0) == (g0[i] > 0) && gm != 0) {
            lo = tm;
            glo = gm;
            if (side == -1) ghi *= 0.5;
            side = -1;
          } else {
            hi = tm;
            ghi = gm;
            if (side == +1) glo *= 0.5;
            side = +1;
          }
        }
        if (hi < t_root || first < 0) {
          t_root = hi;
          first = i;
        }
      }
      const double t_new = first >= 0 ? t_root : t_hi;
      for (; next < grid.size() && grid[next] <= t_new; ++next) theta_out[next] = dense(grid[next])[0];
      if (first >= 0) {
        // Restart at the root in the mode past it.
        y = dense(t_root);
        t = t_root;
        std::array<int, armfit::switch_count> crossing{};
        const auto gr = g(mode, t, y);
        for (int i = 0; i < armfit::switch_count; ++i)
          if (g0[i] * g1[i] < 0 && (i == first || gr[i] * g0[i] <= 0)) crossing[i] = g1[i] > 0 ? 1 : -1;
        in.t = t - t0;
        mode = armfit::mode_from_state(m, y[0], y[1], {}, crossing.data(), in);
        ++r.events;
        restart = true;
        if (r.events > 1000) {
          r.ok = false;
          return r;
        }
        continue;
      }
      t = t_hi;
      y = y1;
      k1 = k7;  // first same as last
      g0 = g1;
      h = hs * std::min(5.0, std::max(0.2, 0.9 * std::pow(err, -0.2)));
    }
    return r;
  }

 private:
  // Hairer's hinit (order 5): a step from the sizes of y, y' and y''.
  template <typename F, typename Norm>
  double initial_step(F& f, const armfit::Mode& mode, double t, const std::array<double, 2>& y,
                      const std::array<double, 2>& f0, double span, Norm& norm) const {
    const double d0 = norm(y, y, y), d1 = norm(f0, y, y);
    double h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, span);
    const std::array<double, 2> y1{y[0] + h0 * f0[0], y[1] + h0 * f0[1]};
    const std::array<double, 2> f1 = f(mode, t + h0, y1);
    const std::array<double, 2> df{f1[0] - f0[0], f1[1] - f0[1]};
    const double d2 = norm(df, y, y) / h0;
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 0.2);
    return std::min({100 * h0, h1, span});
  }

  double rtol_, atol_;
};

}  // namespace armfit_bench
