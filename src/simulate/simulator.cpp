#include "simulate/simulator.hpp"

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "simulate/delay_history.hpp"
#include "simulate/hermite.hpp"
#include "simulate/sundials_fixed2.hpp"

namespace armfit {

const char* to_string(SimStatus s) {
  switch (s) {
    case SimStatus::ok: return "ok";
    case SimStatus::too_much_work: return "too_much_work";
    case SimStatus::too_many_events: return "too_many_events";
    case SimStatus::accuracy_failure: return "accuracy_failure";
    case SimStatus::rhs_failure: return "rhs_failure";
    case SimStatus::invalid_input: return "invalid_input";
    case SimStatus::solver_error: return "solver_error";
  }
  return "unknown";
}

std::vector<double> uniform_grid(double duration, double rate_hz) {
  if (!(duration > 0) || !(rate_hz > 0) || !std::isfinite(duration) || !std::isfinite(rate_hz))
    throw std::invalid_argument("uniform_grid: duration and rate must be positive and finite");
  // Round so that e.g. 2 s at 200 Hz gives exactly 401 samples despite floating point.
  const auto n = static_cast<std::size_t>(std::floor(duration * rate_hz + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) / rate_hz;
  return t;
}

namespace {

// The SUNDIALS objects, each owned once and released in reverse order of creation.
struct SundialsHandles {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;     // the state CVODE returns
  N_Vector ytmp = nullptr;  // interpolated states (samples, root search)
  void* cvode = nullptr;
  SUNNonlinearSolver nls = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;

  SundialsHandles() = default;
  SundialsHandles(const SundialsHandles&) = delete;
  SundialsHandles& operator=(const SundialsHandles&) = delete;
  ~SundialsHandles() {
    if (cvode) CVodeFree(&cvode);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (nls) SUNNonlinSolFree(nls);
    if (ytmp) N_VDestroy(ytmp);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void check_flag(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS setup failed in ") + what +
                                         " (flag " + std::to_string(flag) + ")");
}

template <typename P>
P check_ptr(P p, const char* what) {
  if (!p) throw std::runtime_error(std::string("SUNDIALS setup failed: ") + what + " returned null");
  return p;
}

SimStatus status_of_cvode_flag(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK: return SimStatus::too_much_work;
    case CV_TOO_MUCH_ACC:
    case CV_ERR_FAILURE:
    case CV_CONV_FAILURE: return SimStatus::accuracy_failure;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
    case CV_RTFUNC_FAIL: return SimStatus::rhs_failure;
    case CV_ILL_INPUT:
    case CV_TOO_CLOSE: return SimStatus::invalid_input;
    default: return SimStatus::solver_error;
  }
}

constexpr int sign_of(double v) { return (v > 0) - (v < 0); }

// SUNDIALS' unit roundoff (UNIT_ROUNDOFF of double precision).
constexpr double uround = DBL_EPSILON;

// Switching functions at most: the model's and the two of the augmented states.
constexpr int g_max = switch_count + 2;

// One CVODE instance with its vectors and solvers, of the state length dim (2: theta,
// theta'; 4: with the two augmented states).
struct SolverSet {
  int dim = 2;
  SundialsHandles h;
  double* y = nullptr;          // N_VGetArrayPointer(h.y)
  double* ytmp = nullptr;       // N_VGetArrayPointer(h.ytmp)
  const double* zn1 = nullptr;  // CVODE's Nordsieck column zn[1] = h y'(t_n)
  double step_bound = 0;        // CVodeSetMaxStep in force (0: none)
};

}  // namespace

// A cache line of its own at both ends: one Simulator per thread writes it at every step.
struct alignas(64) Simulator::Impl {
  SolverOptions opt;
  // The length-2 solver, made with the Simulator; the length-4 one at its first use.
  SolverSet s2;
  std::unique_ptr<SolverSet> s4;
  SolverSet* cur = &s2;  // the one of the current simulation
  double* y = nullptr;     // cur->y
  double* ytmp = nullptr;  // cur->ytmp
  int dim = 2;             // cur->dim
  int n_g = switch_count;  // switching functions of the current simulation

  // Per-simulation workspace, read by the C callbacks through user_data.
  const ArmModel<double>* model = nullptr;
  // Whether a candidate term of the model is on; if none is, the right-hand side and the
  // switching functions skip the per-term checks (TermSet::none: the same values).
  bool terms_on = true;
  const ActiveForceFunction* active = nullptr;
  const StateForceFunction* active_state = nullptr;  // instead of active (simulate_from)
  const AugmentedFunction* augmented = nullptr;      // instead of both (simulate_augmented)
  AugmentedEval aug{};                               // its last evaluation
  Workspace<double> ws;
  std::exception_ptr callback_error;
  std::string last_message;
  std::vector<SwitchEvent> events;

  // Switching-function tracking over the current step [t_lo, t_hi]: values at both ends,
  // and the sign each function had at t_lo (0: not known yet, a function exactly on its
  // surface where the motion started; it takes the sign it first has, without an event).
  // The model's switch_count functions, then those of the augmented states (n_g in all).
  using GArray = std::array<double, g_max>;
  GArray g_lo{}, g_hi{}, g_mid{};
  std::array<int, g_max> s_lo{};
  double t_lo = 0;
  long g_evals = 0;
  // The ends of the current segment's last steps, for sampling the output grid.
  detail::HermiteHistory hist;

  // Inputs of the candidate terms (armfit/terms/): time since the start of the simulation
  // (the release), the rest angle, and for terms reading the delayed state the muscles'
  // lengthening velocities `lag` earlier, from the accepted history.
  double t_start = 0;
  double lag = 0;         // delay of the delayed state (delayed_state_lag); 0: no history kept
  // Accepted step ends of the whole simulation, for the delayed look-ups: the simulation's
  // own (cleared at each start, capacity kept), or the caller's (StartState::history),
  // continued across simulations.
  detail::DelayHistory own_delay;
  detail::DelayHistory* delay = &own_delay;
  bool delay_continued = false;  // delay is the caller's

  void push_delay(double t, const double* yv, double acc) {
    if (lag > 0) delay->push(t, yv[0], yv[1], acc);
  }

  // The effect inputs at time t (ws.in); the delayed velocities only if a term reads them.
  void refresh_inputs(double t) {
    ws.in.t = t - t_start;
    if (!(lag > 0)) return;
    const double td = t - lag;
    if (!delay_continued && td <= t_start) {
      ws.in.v_delayed = {0.0, 0.0};  // at rest before the release
      return;
    }
    ws.in.v_delayed = delay->lengthening_velocities(model->arm, td);
  }

  // Starts the history of a new segment at the state in y (current mode, active forces).
  void reset_history(double t) {
    const double yp[2] = {y[1], acceleration(*model, ws.mode, y[0], y[1], ws.fce, ws.in)};
    hist.reset(t, y, yp);
    push_delay(t, y, yp[1]);
  }

  // Appends the end t of the step just taken: y and CVODE's y' = zn[1] / h there (the slope
  // of its polynomial; it equals f(t, y) to the nonlinear solver's tolerance, and costs no
  // evaluation of the model).
  bool push_step_end(double t) {
    double hu = 0;
    if (CVodeGetLastStep(cur->h.cvode, &hu) != CV_SUCCESS || hu == 0) return false;
    const double yp[2] = {cur->zn1[0] / hu, cur->zn1[1] / hu};
    hist.push(t, y, yp);
    push_delay(t, y, yp[1]);
    return true;
  }

  // The state at t inside the step just taken, on CVODE's interpolating polynomial.
  bool interpolate_cvode(double t, double* out) {
    if (CVodeGetDky(cur->h.cvode, t, 0, cur->h.ytmp) != CV_SUCCESS) return false;
    for (int i = 0; i < dim; ++i) out[i] = ytmp[i];
    return true;
  }

  // An output sample at t inside the step just taken: the Hermite polynomial through the
  // last three step ends of the segment when their steps are comparable (the step before
  // the last at least half as long), else CVODE's polynomial (the first steps after a
  // restart).
  bool sample_at(double t, double* out) {
    if (dim == 2 && hist.usable(0.5)) {
      hist.eval(t, out);
      return true;
    }
    return interpolate_cvode(t, out);
  }

  explicit Impl(SolverOptions o) : opt(o) {
    setup(s2, 2);
    use(s2);
    events.reserve(static_cast<std::size_t>(opt.max_events) + 1);
  }

  // Makes the CVODE instance of S for states of length dim (2 or 4).
  void setup(SolverSet& S, int d) {
    SundialsHandles& h = S.h;
    S.dim = d;
    check_flag(SUNContext_Create(nullptr, &h.ctx), "SUNContext_Create");
    h.y = check_ptr(d == 2 ? detail::new_fixed2_vector(h.ctx) : detail::new_fixed4_vector(h.ctx), "new_fixed_vector");
    h.ytmp = check_ptr(N_VClone(h.y), "N_VClone");
    S.y = N_VGetArrayPointer(h.y);
    S.ytmp = N_VGetArrayPointer(h.ytmp);
    const bool adams = opt.method != IntegrationMethod::bdf_newton;
    h.cvode = check_ptr(CVodeCreate(adams ? CV_ADAMS : CV_BDF, h.ctx), "CVodeCreate");
    check_flag(CVodeInit(h.cvode, &Impl::rhs, 0.0, h.y), "CVodeInit");
    check_flag(CVodeSetUserData(h.cvode, this), "CVodeSetUserData");
    check_flag(CVodeSetErrHandlerFn(h.cvode, &Impl::error_handler, this), "CVodeSetErrHandlerFn");
    check_flag(CVodeSStolerances(h.cvode, opt.rtol, opt.atol), "CVodeSStolerances");  // validates
    // The same weights as those scalar tolerances, 1 / (rtol |y_i| + atol), computed here in
    // one call instead of five unoptimised vector operations per step.
    check_flag(CVodeWFtolerances(h.cvode, &Impl::error_weights), "CVodeWFtolerances");
    check_flag(CVodeSetMaxNumSteps(h.cvode, opt.max_steps), "CVodeSetMaxNumSteps");
    {
      realtype tcur = 0, gamma = 0, rl1 = 0;
      N_Vector ypred = nullptr, yn = nullptr, fn = nullptr, z1 = nullptr;
      void* ud = nullptr;
      check_flag(CVodeGetNonlinearSystemData(h.cvode, &tcur, &ypred, &yn, &fn, &gamma, &rl1, &z1, &ud),
                 "CVodeGetNonlinearSystemData");
      S.zn1 = detail::fixed_data(check_ptr(z1, "CVodeGetNonlinearSystemData (zn[1])"));
    }
    if (opt.method == IntegrationMethod::adams_fixed_point) {
      h.nls = check_ptr(detail::new_cvode_fixed_point_solver(h.ctx, h.y, &Impl::fp_rhs, this),
                        "new_cvode_fixed_point_solver");
      check_flag(CVodeSetNonlinearSolver(h.cvode, h.nls), "CVodeSetNonlinearSolver");
      // CVODE keeps the step size unless it may grow by more than 1.5, which saves Jacobian
      // updates in Newton iteration; with functional iteration a change costs only a rescale
      // of the Nordsieck array. Growing from 1.2 on took 9 % fewer steps on the 72 2-s runs
      // of P1-P4 (Table 3 and synthetic truths, nine configurations each) at rtol 1e-6, and
      // 10-14 % fewer at rtol 1e-10, with no larger error against rtol-1e-12 references.
      check_flag(CVodeSetEtaFixedStepBounds(h.cvode, 0.0, 1.2), "CVodeSetEtaFixedStepBounds");
    } else {
      h.nls = check_ptr(SUNNonlinSol_Newton(h.y, h.ctx), "SUNNonlinSol_Newton");
      check_flag(CVodeSetNonlinearSolver(h.cvode, h.nls), "CVodeSetNonlinearSolver");
      h.A = check_ptr(SUNDenseMatrix(d, d, h.ctx), "SUNDenseMatrix");
      h.ls = check_ptr(d == 2 ? detail::new_dense2_solver(h.ctx) : detail::new_dense4_solver(h.ctx), "new_dense_solver");
      check_flag(CVodeSetLinearSolver(h.cvode, h.ls, h.A), "CVodeSetLinearSolver");
      check_flag(CVodeSetJacFn(h.cvode, &Impl::jacobian), "CVodeSetJacFn");
    }
  }

  // Makes S the solver of the following simulation.
  void use(SolverSet& S) {
    cur = &S;
    y = S.y;
    ytmp = S.ytmp;
    dim = S.dim;
  }

  // Active forces and effect inputs at time t and state (theta, theta').
  void refresh_active_forces(double t, const double* state) {
    if (augmented) {
      (*augmented)(t, state, aug);
      ws.fce = aug.fce;
    } else if (active_state && *active_state)
      ws.fce = (*active_state)(t, state[0], state[1]);
    else
      ws.fce = active && *active ? (*active)(t) : ActiveForces<double>{};
    refresh_inputs(t);
  }

  // The switching functions of the current mode at (t, state). Runs in simulate(), not in
  // a CVODE callback: an exception of the active-force function propagates directly.
  // Returns false (and sets g_nonfinite) if a value is not finite.
  bool eval_g(double t, const double* state, double* g) {
    refresh_active_forces(t, state);
    if (terms_on)
      switching_functions(*model, ws.mode, state[0], state[1], ws.fce, g, ws.in);
    else
      switching_functions<TermSet::none>(*model, ws.mode, state[0], state[1], ws.fce, g, ws.in);
    if (augmented) {
      g[switch_count] = aug.switching[0];
      g[switch_count + 1] = aug.switching[1];
    }
    ++g_evals;
    for (int i = 0; i < n_g; ++i)
      if (!std::isfinite(g[i])) g_nonfinite = true;
    return !g_nonfinite;
  }
  bool g_nonfinite = false;

  // The first step after a (re)start, as CVODE's own estimate (cvHin: half the order-1 step
  // whose local error is the tolerance, at most a tenth of the remaining time) but from the
  // analytic y'' = (theta'', d theta''/dt) of the model in the current mode. cvHin's further
  // bound |y|/|y'| / 10 per component made it 1e-11 s whenever theta' = 0 (every start
  // from rest), which cost several extra steps. 0 (let CVODE estimate) if not finite.
  double initial_step(double t0, double t_end) const {
    const double acc = acceleration(*model, ws.mode, y[0], y[1], ws.fce, ws.in);
    const auto jac = acceleration_jacobian(*model, ws.mode, y[0], y[1], ws.fce, ws.in);
    const double ydd0 = acc / (opt.rtol * std::fabs(y[0]) + opt.atol);
    const double ydd1 = (jac.dtheta * y[1] + jac.domega * acc) / (opt.rtol * std::fabs(y[1]) + opt.atol);
    const double yddnrm = std::sqrt(0.5 * (ydd0 * ydd0 + ydd1 * ydd1));
    const double hub = lag > 0 ? std::min(0.1 * (t_end - t0), lag) : 0.1 * (t_end - t0);
    const double hlb = 100 * uround * std::max(std::fabs(t0), std::fabs(t_end));
    const double hnew = yddnrm * hub * hub > 2.0 ? std::sqrt(2.0 / yddnrm) : hub;
    const double h0 = std::min(std::max(0.5 * hnew, hlb), hub);
    return std::isfinite(h0) && h0 > 0 ? h0 : 0.0;
  }

  // Locates the first root in (t_lo, t_hi] of the functions that change sign there (or
  // vanish at t_hi), on CVODE's interpolating polynomial of the step just taken: the
  // Illinois variant of the secant method CVODE's own root finder uses (Hiebert & Shampine),
  // to the same tolerance, 100 units of roundoff in t. The root returned is the end of the
  // final bracket past the crossing, as CVODE's. Sets t_root, the state there (in h.y), and
  // crossing[i] = +1 / -1 for each function crossing up / down there. Returns false if
  // CVodeGetDky failed or a switching function was not finite (g_nonfinite).
  bool locate_root(double t_hi, double t_step, double& t_root, std::array<int, g_max>& crossing) {
    const double ttol = (std::fabs(t_hi) + std::fabs(t_step)) * uround * 100;
    double tlo = t_lo, thi = t_hi;
    GArray glo = g_lo, ghi = g_hi;
    std::array<int, g_max> slo = s_lo;
    double y_root[4] = {y[0], y[1], 0.0, 0.0};
    for (int i = 2; i < dim; ++i) y_root[i] = y[i];
    // The function with the largest fraction |g_hi / (g_hi - g_lo)| among those that change
    // sign in (tlo, thi); -1 if none does. `zero` is set if one vanishes at thi.
    auto pick = [&](const GArray& g, bool& zero) {
      int imax = -1;
      double maxfrac = 0;
      zero = false;
      for (int i = 0; i < n_g; ++i) {
        if (slo[i] == 0) continue;
        if (g[i] == 0) {
          zero = true;
        } else if (sign_of(g[i]) != slo[i]) {
          const double frac = std::fabs(g[i] / (g[i] - glo[i]));
          if (imax < 0 || frac > maxfrac) {
            imax = i;
            maxfrac = frac;
          }
        }
      }
      return imax;
    };
    bool zero = false;
    int imax = pick(ghi, zero);
    if (imax >= 0) {
      double alpha = 1;
      int side = 0, side_prev = -1;
      for (int iter = 0; iter < 400 && std::fabs(thi - tlo) > ttol; ++iter) {
        alpha = side_prev == side ? (side == 2 ? alpha * 2 : alpha * 0.5) : 1.0;
        double tmid = thi - (thi - tlo) * ghi[imax] / (ghi[imax] - alpha * glo[imax]);
        if (std::fabs(tmid - tlo) < 0.5 * ttol) {
          const double fracint = std::fabs(thi - tlo) / ttol;
          tmid = tlo + (fracint > 5 ? 0.1 : 0.5 / fracint) * (thi - tlo);
        }
        if (std::fabs(thi - tmid) < 0.5 * ttol) {
          const double fracint = std::fabs(thi - tlo) / ttol;
          tmid = thi - (fracint > 5 ? 0.1 : 0.5 / fracint) * (thi - tlo);
        }
        double ymid[4];
        if (!interpolate_cvode(tmid, ymid) || !eval_g(tmid, ymid, g_mid.data())) return false;
        side_prev = side;
        bool zero_mid = false;
        const int i_mid = pick(g_mid, zero_mid);
        if (i_mid >= 0 || zero_mid) {  // the first crossing is in (tlo, tmid]
          thi = tmid;
          ghi = g_mid;
          for (int i = 0; i < dim; ++i) y_root[i] = ymid[i];
          if (i_mid < 0) break;  // a zero exactly at tmid, no sign change before it
          imax = i_mid;
          side = 1;
        } else {  // in (tmid, thi]
          tlo = tmid;
          glo = g_mid;
          for (int i = 0; i < n_g; ++i)
            if (slo[i] != 0) slo[i] = sign_of(glo[i]);
          side = 2;
        }
      }
    }
    t_root = thi;
    for (int i = 0; i < n_g; ++i)
      crossing[i] = slo[i] != 0 && (ghi[i] == 0 || sign_of(ghi[i]) != slo[i]) ? -slo[i] : 0;
    g_hi = ghi;
    for (int i = 0; i < dim; ++i) y[i] = y_root[i];
    return true;
  }

  // C callbacks: no exception may leave them. An exception is stored and the solver told to
  // stop (negative return); simulate() rethrows it once CVODE has returned.
  int eval_rhs(double t, const double* s, double* d) noexcept {
    try {
      refresh_active_forces(t, s);
      const double acc = terms_on ? acceleration(*model, ws.mode, s[0], s[1], ws.fce, ws.in)
                                  : acceleration<TermSet::none>(*model, ws.mode, s[0], s[1], ws.fce, ws.in);
      d[0] = s[1];
      d[1] = acc;
      if (augmented) {
        d[2] = aug.rate[0];
        d[3] = aug.rate[1];
        if (!std::isfinite(d[2]) || !std::isfinite(d[3])) {
          nonfinite_rhs = true;
          return 1;
        }
      }
      if (std::isfinite(acc)) return 0;
      nonfinite_rhs = true;
      return 1;  // recoverable: CVODE retries with a smaller step
    } catch (...) {
      callback_error = std::current_exception();
      return -1;
    }
  }
  static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* user_data) noexcept {
    return static_cast<Impl*>(user_data)->eval_rhs(t, detail::fixed_data(yv), detail::fixed_data(ydot));
  }
  // The right-hand side as the fixed-point solver calls it (CVODE does not count these).
  static int fp_rhs(double t, const double* yv, double* f, void* data) noexcept {
    auto* self = static_cast<Impl*>(data);
    ++self->fp_rhs_evals;
    return self->eval_rhs(t, yv, f);
  }
  long fp_rhs_evals = 0;
  bool nonfinite_rhs = false;  // a right-hand side was not finite in the current step

  static int jacobian(realtype t, N_Vector yv, N_Vector /*fy*/, SUNMatrix J, void* user_data,
                      N_Vector, N_Vector, N_Vector) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    if (self->dim == 4) return self->jacobian_differences(t, yv, J);
    try {
      const double* s = detail::fixed2_data(yv);
      self->refresh_active_forces(t, s);
      const auto jac = acceleration_jacobian(*self->model, self->ws.mode, s[0], s[1], self->ws.fce, self->ws.in);
      SM_ELEMENT_D(J, 0, 0) = 0.0;
      SM_ELEMENT_D(J, 0, 1) = 1.0;
      SM_ELEMENT_D(J, 1, 0) = jac.dtheta;
      SM_ELEMENT_D(J, 1, 1) = jac.domega;
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  // The Jacobian of the length-4 system by forward differences, column j with CVODE's
  // increment (cvLsDenseDQJac): sqrt(uround) max(|y_j|, 1 / ewt_j) (the augmented function
  // is a black box: a control law). Each column costs one right-hand side.
  int jacobian_differences(double t, N_Vector yv, SUNMatrix J) noexcept {
    const double* s = detail::fixed_data(yv);
    double f0[4] = {}, f1[4] = {}, yj[4] = {}, w[4] = {};
    const int r0 = eval_rhs(t, s, f0);
    if (r0 != 0) return r0;
    for (int i = 0; i < 4; ++i) w[i] = opt.rtol * std::fabs(s[i]) + opt.atol;  // 1 / ewt
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) yj[i] = s[i];
      const double inc = std::sqrt(uround) * std::max(std::fabs(s[j]), w[j]);
      yj[j] += inc;
      const int r = eval_rhs(t, yj, f1);
      if (r != 0) return r;
      for (int i = 0; i < 4; ++i) SM_ELEMENT_D(J, i, j) = (f1[i] - f0[i]) / inc;
    }
    return 0;
  }

  static int error_weights(N_Vector yv, N_Vector ewt, void* user_data) noexcept {
    const auto* self = static_cast<const Impl*>(user_data);
    const double* s = detail::fixed_data(yv);
    double* w = detail::fixed_data(ewt);
    const double d0 = self->opt.rtol * std::fabs(s[0]) + self->opt.atol;
    const double d1 = self->opt.rtol * std::fabs(s[1]) + self->opt.atol;
    if (!(d0 > 0) || !(d1 > 0)) return -1;  // as CVODE's own check: a weight would be <= 0
    w[0] = 1.0 / d0;
    w[1] = 1.0 / d1;
    for (int i = 2; i < self->dim; ++i) {
      const double di = self->opt.rtol * std::fabs(s[i]) + self->opt.atol;
      if (!(di > 0)) return -1;
      w[i] = 1.0 / di;
    }
    return 0;
  }

  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    if (code >= 0) return;  // warnings are not failures
    try {
      self->last_message.assign(module ? module : "CVODE");
      self->last_message.append(": ").append(function ? function : "").append(": ").append(msg ? msg : "");
    } catch (...) {
      // Out of memory while formatting a message: keep the status, lose the text.
    }
  }
};

Simulator::Simulator(SolverOptions options) : impl_(std::make_unique<Impl>(options)) {}
Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

const std::vector<SwitchEvent>& Simulator::events() const { return impl_->events; }
const SolverOptions& Simulator::options() const { return impl_->opt; }

SimResult Simulator::simulate(const ArmModel<double>& model, double theta0,
                              const std::vector<double>& t_grid, Trajectory& out,
                              const ActiveForceFunction* active) {
  if (t_grid.empty()) throw std::invalid_argument("Simulator::simulate: empty time grid");
  impl_->active_state = nullptr;
  impl_->active = active;
  impl_->augmented = nullptr;
  StartState start;
  start.theta = theta0;
  start.omega = 0.0;
  start.t_release = t_grid.front();
  start.theta_rest = theta0;
  return run(model, start, t_grid, out, false);
}

SimResult Simulator::simulate_from(const ArmModel<double>& model, const StartState& start,
                                   const std::vector<double>& t_grid, Trajectory& out,
                                   const StateForceFunction* active) {
  if (t_grid.empty()) throw std::invalid_argument("Simulator::simulate_from: empty time grid");
  impl_->active_state = active;
  impl_->active = nullptr;
  impl_->augmented = nullptr;
  return run(model, start, t_grid, out, false);
}

SimResult Simulator::simulate_augmented(const ArmModel<double>& model, const StartState& start,
                                        const std::vector<double>& t_grid, Trajectory& out,
                                        const AugmentedFunction& f) {
  if (t_grid.empty()) throw std::invalid_argument("Simulator::simulate_augmented: empty time grid");
  if (!f) throw std::invalid_argument("Simulator::simulate_augmented: empty augmented function");
  impl_->active_state = nullptr;
  impl_->active = nullptr;
  impl_->augmented = &f;
  struct Reset {  // f is the caller's: not kept past the call
    Impl& s;
    ~Reset() { s.augmented = nullptr; }
  } reset{*impl_};
  return run(model, start, t_grid, out, true);
}

SimResult Simulator::run(const ArmModel<double>& model, const StartState& start,
                         const std::vector<double>& t_grid, Trajectory& out, bool augmented) {
  Impl& s = *impl_;
  if (augmented && !s.s4) {
    auto s4 = std::make_unique<SolverSet>();
    s.setup(*s4, 4);
    s.s4 = std::move(s4);
  }
  s.use(augmented ? *s.s4 : s.s2);
  s.n_g = augmented ? g_max : switch_count;
  SimResult r;
  s.events.clear();
  s.callback_error = nullptr;
  s.last_message.clear();
  s.g_evals = 0;
  s.g_nonfinite = false;
  s.fp_rhs_evals = 0;
  const std::size_t n = t_grid.size();
  out.t.assign(t_grid.begin(), t_grid.end());
  out.theta.assign(n, std::nan(""));
  out.omega.assign(n, std::nan(""));
  for (auto& z : out.z) {
    if (augmented)
      z.assign(n, std::nan(""));
    else
      z.clear();
  }
  // Sample k is the state v (of the current length).
  auto store = [&](std::size_t k, const double* v) {
    out.theta[k] = v[0];
    out.omega[k] = v[1];
    if (augmented) {
      out.z[0][k] = v[2];
      out.z[1][k] = v[3];
    }
  };

  auto fail = [&](SimStatus st, std::string msg) {
    r.status = st;
    r.message = std::move(msg);
    return r;
  };
  for (std::size_t k = 1; k < n; ++k)
    if (!(t_grid[k] > t_grid[k - 1]))
      return fail(SimStatus::invalid_input, "time grid is not strictly increasing at sample " +
                                                std::to_string(k));
  const double theta0 = start.theta;
  if (!std::isfinite(theta0) || !std::isfinite(start.omega) || !std::isfinite(t_grid.front()) ||
      !std::isfinite(t_grid.back()))
    return fail(SimStatus::invalid_input, "initial state or time grid is not finite");
  if (!std::isfinite(start.t_release) || !(start.t_release <= t_grid.front()) || !std::isfinite(start.theta_rest))
    return fail(SimStatus::invalid_input, "release time or rest angle is not finite, or the release is after the start");
  if (!(model.J > 0) || !std::isfinite(model.J))
    return fail(SimStatus::invalid_input, "moment of inertia J must be positive and finite");

  s.model = &model;
  s.terms_on = model.effects.any();
  double* const y = s.y;
  double t = t_grid.front();
  const double t_end = t_grid.back();
  y[0] = theta0;
  y[1] = start.omega;
  if (augmented) {
    if (!std::isfinite(start.z[0]) || !std::isfinite(start.z[1]))
      return fail(SimStatus::invalid_input, "initial augmented state is not finite");
    y[2] = start.z[0];
    y[3] = start.z[1];
  }
  // The effect inputs: time from the start (the release), rest angle theta0; for terms
  // reading the delayed state the delay history, and steps no longer than the delay, so
  // that the delayed time of every evaluation lies in the accepted history (method of
  // steps). The Simulator is reused: the step bound is set (or lifted, 0) for every simulation.
  s.t_start = start.t_release;
  s.ws.in = EffectInputs<double>{};
  s.ws.in.theta_rest = start.theta_rest;
  double lag = 0;
  try {
    lag = delayed_state_lag(model.effects);
  } catch (const std::invalid_argument& e) {
    return fail(SimStatus::invalid_input, e.what());
  }
  s.delay_continued = start.history != nullptr;
  s.delay = s.delay_continued ? start.history : &s.own_delay;
  if (lag > 0 && !s.delay_continued && (start.omega != 0.0 || start.t_release != t))
    return fail(SimStatus::invalid_input,
                "a term reads the delayed state, whose history before a start in motion is unknown");
  // (A root within rounding of the previous simulation's end is its last node.)
  if (lag > 0 && s.delay_continued && !s.delay->empty() &&
      std::abs(s.delay->back().t - t) > 1e-10 * std::max(1.0, std::abs(t)))
    return fail(SimStatus::invalid_input, "the delayed-state history does not end at the start time");
  if (lag != s.cur->step_bound) {
    if (CVodeSetMaxStep(s.cur->h.cvode, lag) != CV_SUCCESS)
      return fail(SimStatus::solver_error, "CVodeSetMaxStep failed: " + s.last_message);
    s.cur->step_bound = lag;
  }
  s.lag = lag;
  if (!s.delay_continued) s.delay->clear();
  if (lag > 0 && s.delay->capacity() == 0) s.delay->reserve(1024);
  // A continued history that is empty starts here: the state before is the start state
  // (its acceleration is never interpolated: the restart adds the node again, with it).
  if (lag > 0 && s.delay_continued && s.delay->empty()) s.delay->push(t, y[0], y[1], 0.0);
  s.refresh_active_forces(t, y);
  s.ws.mode = mode_from_state(model, y[0], y[1], s.ws.fce, nullptr, s.ws.in);
  store(0, y);

  // CVODE's counters restart at every CVodeReInit; add each segment's once.
  bool segment_open = false;
  auto add_counters = [&] {
    long v = 0;
    if (segment_open && CVodeGetNumSteps(s.cur->h.cvode, &v) == CV_SUCCESS) r.steps += v;
    if (segment_open && CVodeGetNumRhsEvals(s.cur->h.cvode, &v) == CV_SUCCESS) r.rhs_evals += v;
    segment_open = false;
    r.rhs_evals += s.fp_rhs_evals;
    s.fp_rhs_evals = 0;
    r.root_evals = s.g_evals;
  };

  // (Re)starts CVODE at t0 from the state in y, in the current mode. `crossing` holds the
  // functions that have just crossed zero there. Each of them has the sign it crossed into,
  // whatever the rounding of its value at the root says, so the next crossing found is the
  // opposite one. A function exactly zero at t0 (theta' at a limit-rate root, put on its
  // surface; a start on a surface) takes its sign from the motion, at the end of the first
  // step, without an event, as in CVODE's own root finder: at rest inside a limit zone,
  // theta' and theta'' both vanish, and the noise sign of theta' would otherwise toggle the
  // damper at each restart, a sequence of events 1e-13 s apart.
  std::array<int, g_max> crossing{};
  auto restart = [&](double t0) {
    if (!s.eval_g(t0, y, s.g_lo.data())) return CV_RTFUNC_FAIL;
    for (int i = 0; i < s.n_g; ++i) {
      const bool fiat = crossing[i] != 0 && s.g_lo[i] != 0;
      s.s_lo[i] = fiat ? crossing[i] : sign_of(s.g_lo[i]);
      if (fiat) s.g_lo[i] = 0;  // the secant steps of a search start from the root itself
    }
    s.t_lo = t0;
    s.reset_history(t0);
    int f = CVodeReInit(s.cur->h.cvode, t0, s.cur->h.y);
    segment_open = f == CV_SUCCESS;
    if (f == CV_SUCCESS) f = CVodeSetInitStep(s.cur->h.cvode, s.initial_step(t0, t_end));
    if (f == CV_SUCCESS) f = CVodeSetStopTime(s.cur->h.cvode, t_end);  // never step past t_end
    return f;
  };
  const char* const g_failed = "a switching function is not finite (active forces or parameters)";
  int flag = restart(t);
  if (flag != CV_SUCCESS)
    return fail(status_of_cvode_flag(flag), s.g_nonfinite ? std::string(g_failed) : "CVodeReInit failed: " + s.last_message);

  // Sample i at time tk inside the step just taken (HermiteHistory or CVODE's polynomial).
  auto sample = [&](std::size_t i, double tk) {
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    const bool ok = s.sample_at(tk, v);
    store(i, v);
    return ok;
  };
  auto fail_dky = [&] {
    add_counters();
    if (s.g_nonfinite) return fail(SimStatus::rhs_failure, g_failed);
    return fail(SimStatus::solver_error, "CVodeGetDky failed: " + s.last_message);
  };

  // One CVODE step per call (CV_ONE_STEP). After each step the switching functions are
  // checked at its end; a sign change is located on the step's polynomial, the mode changed
  // there and CVODE restarted, so no accepted step is used across a switch. Every grid time
  // the step covers (up to the root) is sampled inside it.
  long segment_steps = 0;  // steps since the last (re)start
  std::size_t k = 1;
  while (k < n) {
    double tret = t;
    s.nonfinite_rhs = false;
    flag = CVode(s.cur->h.cvode, t_end, s.cur->h.y, &tret, CV_ONE_STEP);
    if (s.callback_error) {
      add_counters();
      std::rethrow_exception(s.callback_error);
    }
    if (flag < 0) {
      add_counters();
      // The fixed-point solver reports a right-hand side that is not finite as a
      // convergence failure; CVODE's own reported it as repeated rhs errors.
      const SimStatus st = flag == CV_CONV_FAILURE && s.nonfinite_rhs ? SimStatus::rhs_failure
                                                                       : status_of_cvode_flag(flag);
      return fail(st, s.last_message.empty() ? "CVode failed with flag " + std::to_string(flag)
                                             : s.last_message);
    }
    // CVODE's own step limit counts per call; the budget is per simulation.
    if (r.steps + ++segment_steps > s.opt.max_steps) {
      add_counters();
      return fail(SimStatus::too_much_work,
                  "more than " + std::to_string(s.opt.max_steps) + " steps in one simulation");
    }

    const double t_step = tret - s.t_lo;
    if (!s.push_step_end(tret)) {
      add_counters();
      return fail(SimStatus::solver_error, "CVodeGetLastStep failed");
    }
    if (!s.eval_g(tret, y, s.g_hi.data())) {
      add_counters();
      return fail(SimStatus::rhs_failure, g_failed);
    }
    bool crossed = false;
    for (int i = 0; i < s.n_g && !crossed; ++i)
      crossed = s.s_lo[i] != 0 && (s.g_hi[i] == 0 || sign_of(s.g_hi[i]) != s.s_lo[i]);
    if (!crossed) {
      for (; k < n && t_grid[k] <= tret; ++k) {
        if (t_grid[k] == tret) {
          store(k, y);
        } else if (!sample(k, t_grid[k])) {
          return fail_dky();
        }
      }
      for (int i = 0; i < s.n_g; ++i) {
        s.g_lo[i] = s.g_hi[i];
        if (s.g_hi[i] != 0) s.s_lo[i] = sign_of(s.g_hi[i]);
      }
      s.t_lo = tret;
      t = tret;
      continue;
    }

    // A switching surface was crossed in this step: locate the root, take the samples
    // before it from this step, record the event, enter the new mode, restart there.
    double t_root = tret;
    if (!s.locate_root(tret, t_step, t_root, crossing)) return fail_dky();
    if (s.lag > 0) {
      // The step end past the root is not part of the trajectory; the root is, with the
      // acceleration of the mode that led to it (the new mode's is added at the restart).
      s.delay->pop_back();
      s.refresh_active_forces(t_root, y);
      s.push_delay(t_root, y, acceleration(model, s.ws.mode, y[0], y[1], s.ws.fce, s.ws.in));
    }
    const double root_tol = 1e-12 * std::max(1.0, std::abs(t_root));
    for (; k < n && t_grid[k] < t_root - root_tol; ++k)
      if (!sample(k, t_grid[k])) return fail_dky();
    for (int i = 0; i < s.n_g; ++i) {
      if (crossing[i] == 0) continue;
      if (static_cast<int>(s.events.size()) >= s.opt.max_events) {
        add_counters();
        return fail(SimStatus::too_many_events,
                    "more than " + std::to_string(s.opt.max_events) + " switching events");
      }
      s.events.push_back({t_root, i, crossing[i]});
      ++r.events;
    }
    t = t_root;
    // theta' is zero at a limit-rate root; put the state on that surface rather than keep
    // the rounding noise of the interpolated value (see restart).
    if (crossing[switch_limit_rate] != 0) y[1] = 0.0;
    s.refresh_active_forces(t, y);
    s.ws.mode = mode_from_state(model, y[0], y[1], s.ws.fce, crossing.data(), s.ws.in);
    add_counters();
    segment_steps = 0;
    // A root on (or within rounding of) the next output time is that sample.
    for (; k < n && t_grid[k] - t <= root_tol; ++k) store(k, y);
    if (k < n) {
      flag = restart(t);
      if (flag != CV_SUCCESS)
        return fail(status_of_cvode_flag(flag), s.g_nonfinite ? std::string(g_failed) : "CVodeReInit failed: " + s.last_message);
    }
  }
  add_counters();
  return r;
}

}  // namespace armfit
