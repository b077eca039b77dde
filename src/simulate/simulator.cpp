#include "simulate/simulator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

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
  N_Vector y = nullptr;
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

}  // namespace

struct Simulator::Impl {
  SolverOptions opt;
  SundialsHandles h;

  // Per-simulation workspace, read by the C callbacks through user_data.
  const ArmModel<double>* model = nullptr;
  const ActiveForceFunction* active = nullptr;
  Workspace<double> ws;
  std::exception_ptr callback_error;
  std::string last_message;
  std::vector<SwitchEvent> events;

  explicit Impl(SolverOptions o) : opt(o) {
    check_flag(SUNContext_Create(nullptr, &h.ctx), "SUNContext_Create");
    h.y = check_ptr(N_VNew_Serial(2, h.ctx), "N_VNew_Serial");
    N_VConst(0.0, h.y);
    const bool adams = opt.method != IntegrationMethod::bdf_newton;
    h.cvode = check_ptr(CVodeCreate(adams ? CV_ADAMS : CV_BDF, h.ctx), "CVodeCreate");
    check_flag(CVodeInit(h.cvode, &Impl::rhs, 0.0, h.y), "CVodeInit");
    check_flag(CVodeSetUserData(h.cvode, this), "CVodeSetUserData");
    check_flag(CVodeSetErrHandlerFn(h.cvode, &Impl::error_handler, this), "CVodeSetErrHandlerFn");
    check_flag(CVodeSStolerances(h.cvode, opt.rtol, opt.atol), "CVodeSStolerances");
    check_flag(CVodeSetMaxNumSteps(h.cvode, opt.max_steps), "CVodeSetMaxNumSteps");
    check_flag(CVodeRootInit(h.cvode, switch_count, &Impl::roots), "CVodeRootInit");
    check_flag(CVodeSetNoInactiveRootWarn(h.cvode), "CVodeSetNoInactiveRootWarn");
    if (opt.method == IntegrationMethod::adams_fixed_point) {
      h.nls = check_ptr(SUNNonlinSol_FixedPoint(h.y, 0, h.ctx), "SUNNonlinSol_FixedPoint");
      check_flag(CVodeSetNonlinearSolver(h.cvode, h.nls), "CVodeSetNonlinearSolver");
    } else {
      h.nls = check_ptr(SUNNonlinSol_Newton(h.y, h.ctx), "SUNNonlinSol_Newton");
      check_flag(CVodeSetNonlinearSolver(h.cvode, h.nls), "CVodeSetNonlinearSolver");
      h.A = check_ptr(SUNDenseMatrix(2, 2, h.ctx), "SUNDenseMatrix");
      h.ls = check_ptr(SUNLinSol_Dense(h.y, h.A, h.ctx), "SUNLinSol_Dense");
      check_flag(CVodeSetLinearSolver(h.cvode, h.ls, h.A), "CVodeSetLinearSolver");
      check_flag(CVodeSetJacFn(h.cvode, &Impl::jacobian), "CVodeSetJacFn");
    }
    events.reserve(static_cast<std::size_t>(opt.max_events) + 1);
  }

  void refresh_active_forces(double t) {
    ws.fce = active && *active ? (*active)(t) : ActiveForces<double>{};
  }

  // C callbacks: no exception may leave them. An exception is stored and the solver told to
  // stop (negative return); simulate() rethrows it once CVODE has returned.
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const double* yv = N_VGetArrayPointer(y);
      double* dv = N_VGetArrayPointer(ydot);
      self->refresh_active_forces(t);
      const auto d = state_derivative(*self->model, self->ws, {yv[0], yv[1]});
      dv[0] = d[0];
      dv[1] = d[1];
      return std::isfinite(d[1]) ? 0 : 1;  // recoverable: CVODE retries with a smaller step
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static int roots(realtype t, N_Vector y, realtype* g, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const double* yv = N_VGetArrayPointer(y);
      self->refresh_active_forces(t);
      switching_functions(*self->model, self->ws.mode, yv[0], yv[1], self->ws.fce, g);
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static int jacobian(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user_data,
                      N_Vector, N_Vector, N_Vector) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const double* yv = N_VGetArrayPointer(y);
      self->refresh_active_forces(t);
      const auto jac = acceleration_jacobian(*self->model, self->ws.mode, yv[0], yv[1], self->ws.fce);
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
  Impl& s = *impl_;
  SimResult r;
  s.events.clear();
  s.callback_error = nullptr;
  s.last_message.clear();
  const std::size_t n = t_grid.size();
  out.t.assign(t_grid.begin(), t_grid.end());
  out.theta.assign(n, std::nan(""));
  out.omega.assign(n, std::nan(""));

  auto fail = [&](SimStatus st, std::string msg) {
    r.status = st;
    r.message = std::move(msg);
    return r;
  };
  for (std::size_t k = 1; k < n; ++k)
    if (!(t_grid[k] > t_grid[k - 1]))
      return fail(SimStatus::invalid_input, "time grid is not strictly increasing at sample " +
                                                std::to_string(k));
  if (!std::isfinite(theta0) || !std::isfinite(t_grid.front()) || !std::isfinite(t_grid.back()))
    return fail(SimStatus::invalid_input, "initial angle or time grid is not finite");
  if (!(model.J > 0) || !std::isfinite(model.J))
    return fail(SimStatus::invalid_input, "moment of inertia J must be positive and finite");

  s.model = &model;
  s.active = active;
  double t = t_grid.front();
  double* y = N_VGetArrayPointer(s.h.y);
  y[0] = theta0;
  y[1] = 0.0;
  s.refresh_active_forces(t);
  s.ws.mode = mode_from_state(model, y[0], y[1], s.ws.fce);

  // Counters restart at every CVodeReInit; add each segment's.
  auto add_counters = [&] {
    long v = 0;
    if (CVodeGetNumSteps(s.h.cvode, &v) == CV_SUCCESS) r.steps += v;
    if (CVodeGetNumRhsEvals(s.h.cvode, &v) == CV_SUCCESS) r.rhs_evals += v;
    if (CVodeGetNumGEvals(s.h.cvode, &v) == CV_SUCCESS) r.root_evals += v;
  };

  int flag = CVodeReInit(s.h.cvode, t, s.h.y);
  if (flag != CV_SUCCESS) return fail(status_of_cvode_flag(flag), "CVodeReInit failed: " + s.last_message);
  out.theta[0] = y[0];
  out.omega[0] = y[1];

  std::array<int, switch_count> crossing{};
  std::size_t k = 1;
  while (k < n) {
    const double tout = t_grid[k];
    double tret = t;
    flag = CVode(s.h.cvode, tout, s.h.y, &tret, CV_NORMAL);
    if (s.callback_error) {
      add_counters();
      std::rethrow_exception(s.callback_error);
    }
    if (flag == CV_SUCCESS || flag == CV_TSTOP_RETURN) {
      // CVODE's own step limit counts per output interval; the budget is per simulation.
      long segment_steps = 0;
      if (CVodeGetNumSteps(s.h.cvode, &segment_steps) == CV_SUCCESS &&
          r.steps + segment_steps > s.opt.max_steps) {
        add_counters();
        return fail(SimStatus::too_much_work,
                    "more than " + std::to_string(s.opt.max_steps) + " steps in one simulation");
      }
      out.theta[k] = y[0];
      out.omega[k] = y[1];
      t = tret;
      ++k;
      continue;
    }
    if (flag != CV_ROOT_RETURN) {
      add_counters();
      return fail(status_of_cvode_flag(flag),
                  s.last_message.empty() ? "CVode failed with flag " + std::to_string(flag)
                                         : s.last_message);
    }
    // A switching surface was crossed at tret: record it, enter the new mode, restart there.
    if (CVodeGetRootInfo(s.h.cvode, crossing.data()) != CV_SUCCESS) {
      add_counters();
      return fail(SimStatus::solver_error, "CVodeGetRootInfo failed");
    }
    for (int i = 0; i < switch_count; ++i) {
      if (crossing[i] == 0) continue;
      if (static_cast<int>(s.events.size()) >= s.opt.max_events) {
        add_counters();
        return fail(SimStatus::too_many_events,
                    "more than " + std::to_string(s.opt.max_events) + " switching events");
      }
      s.events.push_back({tret, i, crossing[i]});
      ++r.events;
    }
    t = tret;
    s.refresh_active_forces(t);
    s.ws.mode = mode_from_state(model, y[0], y[1], s.ws.fce, crossing.data());
    add_counters();
    // A root on (or within rounding of) the next output time is that sample.
    while (k < n && t_grid[k] - t <= 1e-12 * std::max(1.0, std::abs(t_grid[k]))) {
      out.theta[k] = y[0];
      out.omega[k] = y[1];
      ++k;
    }
    flag = CVodeReInit(s.h.cvode, t, s.h.y);
    if (flag != CV_SUCCESS)
      return fail(status_of_cvode_flag(flag), "CVodeReInit failed: " + s.last_message);
  }
  add_counters();
  return r;
}

}  // namespace armfit
