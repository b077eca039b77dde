#include "nine_muscle/simulator.hpp"
#include "nine_muscle/block_arrow_solver.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

namespace armfit::nine_muscle {

namespace {

constexpr int block_dirs = 2 + chain_states;  // alpha, alpha', the muscle's own 8 states
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, block_dirs, 1>>;

AD seeded(double v, int dir) {
  AD a(v);
  a.derivatives().setZero();
  a.derivatives()[dir] = 1.0;
  return a;
}
AD constant(double v) {
  AD a(v);
  a.derivatives().setZero();
  return a;
}

}  // namespace

void rhs_jacobian(const NineMuscleModel& m, const double* l0, const char* taut, const double* y,
                  const Inputs<double>& in, double* J) {
  const auto N = static_cast<std::size_t>(m.state_size());
  std::fill(J, J + N * N, 0.0);
  auto at = [&](std::size_t row, std::size_t col) -> double& { return J[col * N + row]; };
  const AD alpha = seeded(y[0], 0);
  const AD omega = seeded(y[1], 1);
  // The alpha'' row: a = num / J_eff with num = sum_i n_i(alpha, alpha', s_i) + the common
  // torques (alpha, alpha', t) and J_eff = J_y + sum_i m0_i l_i'^2 (alpha), as in rhs().
  double num = in.M_ext, Jeff = m.J_y, dnum_da = 0, dnum_dw = 0, dJ_da = 0;
  AD s[chain_states], ds[chain_states];
  const std::size_t cs = chain_states;
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const MuscleSpec& mu = m.muscles[i];
    const std::size_t base = 2 + cs * i;
    for (std::size_t j = 0; j < cs; ++j) s[j] = seeded(y[base + j], static_cast<int>(2 + j));
    const PathState<AD> ps = path_state(mu.path, m.k, alpha);
    const AD u0 = ps.l - l0[i];
    const AD u0dot = ps.dl * omega;
    const AD f0 = taut[i] ? tendon_force(mu.chain, s, u0, u0dot) : constant(0);
    InternalForces<AD> Pi;
    for (std::size_t j = 0; j < 5; ++j) Pi[j] = constant(in.P ? in.P[i][j] : 0.0);
    chain_derivative(mu.chain, s, f0, Pi, ds);
    for (std::size_t r = 0; r < cs; ++r) {
      const auto& d = ds[r].derivatives();
      at(base + r, 0) = d[0];
      at(base + r, 1) = d[1];
      for (std::size_t c = 0; c < cs; ++c) at(base + r, base + c) = d[static_cast<Eigen::Index>(2 + c)];
    }
    const double m0 = mu.chain.m[0];
    const AD ni = -ps.dl * f0 - m0 * ps.dl * ps.d2l * omega * omega;
    const AD ji = m0 * ps.dl * ps.dl;
    num += ni.value();
    dnum_da += ni.derivatives()[0];
    dnum_dw += ni.derivatives()[1];
    for (std::size_t c = 0; c < cs; ++c) at(1, base + c) = ni.derivatives()[static_cast<Eigen::Index>(2 + c)];
    Jeff += ji.value();
    dJ_da += ji.derivatives()[0];
  }
  const AD common = gravity_moment(m, alpha) + ligament_moment(m.ligament, alpha) - m.b_arm * omega;
  num += common.value();
  dnum_da += common.derivatives()[0];
  dnum_dw += common.derivatives()[1];
  const double acc = num / Jeff;
  at(0, 1) = 1.0;
  at(1, 0) = (dnum_da - acc * dJ_da) / Jeff;
  at(1, 1) = dnum_dw / Jeff;
  for (std::size_t c = 2; c < N; ++c) at(1, c) /= Jeff;
}

namespace {

// df0/dt of muscle i at state y with derivative dy (rhs in the current modes):
// K0 (u0' - u1') + L0 (u0'' - u1''), u0' = l' alpha', u0'' = l'' alpha'^2 + l' alpha''.
double tendon_force_rate(const NineMuscleModel& m, const double* y, const double* dy,
                         std::size_t i) {
  const ChainParams& c = m.muscles[i].chain;
  const PathState<double> ps = path_state(m.muscles[i].path, m.k, y[0]);
  const double* s = y + 2 + chain_states * i;
  const double* ds = dy + 2 + chain_states * i;
  const double u0dot = ps.dl * y[1];
  const double u0ddot = ps.d2l * y[1] * y[1] + ps.dl * dy[1];
  return c.K[0] * (u0dot - s[4]) + c.L[0] * (u0ddot - ds[4]);
}

void check_flag(int flag, const char* what) {
  if (flag < 0)
    throw SimulationError(std::string("SUNDIALS setup failed in ") + what + " (flag " + std::to_string(flag) + ")");
}
template <typename P>
P check_ptr(P p, const char* what) {
  if (!p) throw SimulationError(std::string("SUNDIALS setup failed: ") + what + " returned null");
  return p;
}

}  // namespace

struct NineMuscleSimulator::Impl {
  SimulationOptions opt;
  // SUNDIALS objects, released in reverse order of creation.
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  void* cvode = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  int n = 0;          // state size of the CVODE memory (0: none yet)
  int n_muscles = 0;

  // Per-run data read by the callbacks.
  const NineMuscleModel* model = nullptr;
  const double* l0 = nullptr;
  std::vector<char> taut;
  std::vector<int> root_dir;
  std::vector<int> roots;
  const ExternalInputs* ext = nullptr;
  std::vector<InternalForces<double>> P;
  std::exception_ptr callback_error;
  std::string last_message;
  long rhs_evals = 0, jac_evals = 0;
  std::vector<double> chain_tol;  // per state: absolute tolerance of a chain state (force_tol > 0)

  // Error weights (CVodeWFtolerances): alpha, alpha' as with rtol and atol; each chain state
  // by the force its error would put on the elements it joins.
  static int ewt_cb(N_Vector yv, N_Vector ewt, void* ud) noexcept {
    auto* self = static_cast<Impl*>(ud);
    const double* yy = N_VGetArrayPointer(yv);
    double* w = N_VGetArrayPointer(ewt);
    const long len = N_VGetLength(yv);
    for (long i = 0; i < 2; ++i) w[i] = 1.0 / (self->opt.rtol * std::abs(yy[i]) + self->opt.atol);
    for (long i = 2; i < len; ++i) w[i] = 1.0 / self->chain_tol[static_cast<std::size_t>(i)];
    return 0;
  }

  explicit Impl(const SimulationOptions& o) : opt(o) {
    if (!(opt.rtol > 0) || !(opt.atol > 0) || !(opt.force_tol >= 0) || !(opt.chain_atol_scale > 0) || !(opt.chain_velocity_atol_scale > 0) || opt.max_steps <= 0 ||
        opt.max_switches <= 0 || opt.max_order < 1 || opt.max_order > 5)
      throw std::invalid_argument("nine_muscle::SimulationOptions: tolerances, scales and limits must be positive, "
                                  "max_order 1..5");
    check_flag(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  }
  ~Impl() {
    release();
    if (ctx) SUNContext_Free(&ctx);
  }
  void release() {
    if (cvode) CVodeFree(&cvode);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    cvode = nullptr;
    ls = nullptr;
    A = nullptr;
    atol = y = nullptr;
    n = 0;
  }

  // CVODE memory for nstate states and nm root functions.
  void setup(int nstate, int nm, double t0) {
    release();
    const auto len = static_cast<sunindextype>(nstate);
    y = check_ptr(N_VNew_Serial(len, ctx), "N_VNew_Serial");
    atol = check_ptr(N_VNew_Serial(len, ctx), "N_VNew_Serial");
    double* a = N_VGetArrayPointer(atol);
    a[0] = opt.atol;
    a[1] = opt.atol;
    for (int i = 2; i < nstate; ++i)
      a[i] = opt.atol * ((i - 2) % chain_states < 4 ? opt.chain_atol_scale : opt.chain_velocity_atol_scale);
    cvode = check_ptr(CVodeCreate(CV_BDF, ctx), "CVodeCreate");
    check_flag(CVodeInit(cvode, &Impl::rhs_cb, t0, y), "CVodeInit");
    check_flag(CVodeSetUserData(cvode, this), "CVodeSetUserData");
    check_flag(CVodeSetErrHandlerFn(cvode, &Impl::error_handler, this), "CVodeSetErrHandlerFn");
    if (opt.force_tol > 0)
      check_flag(CVodeWFtolerances(cvode, &Impl::ewt_cb), "CVodeWFtolerances");
    else
      check_flag(CVodeSVtolerances(cvode, opt.rtol, atol), "CVodeSVtolerances");
    check_flag(CVodeSetMaxNumSteps(cvode, opt.max_steps), "CVodeSetMaxNumSteps");
    check_flag(CVodeSetMaxOrd(cvode, opt.max_order), "CVodeSetMaxOrd");
    A = check_ptr(SUNDenseMatrix(len, len, ctx), "SUNDenseMatrix");
    ls = opt.linear_solver == LinearSolver::dense ? check_ptr(SUNLinSol_Dense(y, A, ctx), "SUNLinSol_Dense")
                                                  : block_arrow_linear_solver(nm, ctx);
    check_flag(CVodeSetLinearSolver(cvode, ls, A), "CVodeSetLinearSolver");
    check_flag(CVodeSetJacFn(cvode, &Impl::jac_cb), "CVodeSetJacFn");
    check_flag(CVodeRootInit(cvode, nm, &Impl::root_cb), "CVodeRootInit");
    n = nstate;
    n_muscles = nm;
  }

  Inputs<double> inputs(double t) {
    Inputs<double> in;
    if (ext->M_ext) in.M_ext = ext->M_ext(t);
    if (ext->internal_forces) {
      ext->internal_forces(t, P.data());
      in.P = P.data();
    }
    return in;
  }

  static int rhs_cb(realtype t, N_Vector yv, N_Vector ydot, void* ud) noexcept {
    auto* self = static_cast<Impl*>(ud);
    try {
      ++self->rhs_evals;
      const double* yy = N_VGetArrayPointer(yv);
      double* dy = N_VGetArrayPointer(ydot);
      rhs(*self->model, self->l0, self->taut.data(), yy, self->inputs(t), dy);
      for (int i = 0; i < self->n; ++i)
        if (!std::isfinite(dy[i])) return 1;  // recoverable: CVODE retries with a smaller step
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static int jac_cb(realtype t, N_Vector yv, N_Vector, SUNMatrix Jm, void* ud, N_Vector, N_Vector, N_Vector) noexcept {
    auto* self = static_cast<Impl*>(ud);
    try {
      ++self->jac_evals;
      rhs_jacobian(*self->model, self->l0, self->taut.data(), N_VGetArrayPointer(yv), self->inputs(t),
                   SM_DATA_D(Jm));
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static int root_cb(realtype, N_Vector yv, realtype* g, void* ud) noexcept {
    auto* self = static_cast<Impl*>(ud);
    try {
      const double* yy = N_VGetArrayPointer(yv);
      slack_functions(*self->model, self->l0, yy, g);
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static void error_handler(int code, const char* module, const char* function, char* msg, void* ud) noexcept {
    if (code >= 0) return;
    auto* self = static_cast<Impl*>(ud);
    try {
      self->last_message = std::string(module ? module : "CVODE") + "/" + (function ? function : "?") + ": " +
                           (msg ? msg : "");
    } catch (...) {
    }
  }

  // Root directions of the current modes: a taut muscle waits for its force to fall
  // through zero, a slack one for its unclipped force to rise through zero.
  void set_root_directions() {
    for (std::size_t i = 0; i < taut.size(); ++i) root_dir[i] = taut[i] ? -1 : 1;
    check_flag(CVodeSetRootDirection(cvode, root_dir.data()), "CVodeSetRootDirection");
  }

  void add_counters(SimulationResult& r) {
    long steps = 0;
    check_flag(CVodeGetNumSteps(cvode, &steps), "CVodeGetNumSteps");
    r.steps += steps;
    long setups = 0, error_fails = 0, newton_fails = 0;
    check_flag(CVodeGetNumLinSolvSetups(cvode, &setups), "CVodeGetNumLinSolvSetups");
    check_flag(CVodeGetNumErrTestFails(cvode, &error_fails), "CVodeGetNumErrTestFails");
    check_flag(CVodeGetNumNonlinSolvConvFails(cvode, &newton_fails), "CVodeGetNumNonlinSolvConvFails");
    r.linear_setups += setups;
    r.error_test_failures += error_fails;
    r.newton_failures += newton_fails;
  }

  [[noreturn]] void fail(int flag, double t) {
    if (callback_error) std::rethrow_exception(callback_error);
    throw SimulationError("nine-muscle simulation failed at t = " + std::to_string(t) + " s (CVODE flag " +
                          std::to_string(flag) + "): " + last_message);
  }

  SimulationResult run(const NineMuscleModel& m, const Start& st, const std::vector<double>& t_out,
                       const ExternalInputs& in) {
    const int nstate = m.state_size();
    const std::size_t nm = m.muscles.size();
    if (nm == 0) throw std::invalid_argument("nine_muscle::simulate: a model without muscles");
    if (st.y.size() != static_cast<std::size_t>(nstate) || st.l0.size() != nm || st.taut.size() != nm)
      throw std::invalid_argument("nine_muscle::simulate: the start does not match the model's size");
    if (t_out.empty()) throw std::invalid_argument("nine_muscle::simulate: no output times");
    for (std::size_t k = 0; k < t_out.size(); ++k)
      if (!std::isfinite(t_out[k]) || (k > 0 && t_out[k] < t_out[k - 1]))
        throw std::invalid_argument("nine_muscle::simulate: output times must be finite and non-decreasing");
    for (double v : st.y)
      if (!std::isfinite(v)) throw std::invalid_argument("nine_muscle::simulate: non-finite start state");

    model = &m;
    if (opt.force_tol > 0) {
      chain_tol.assign(static_cast<std::size_t>(nstate), 0.0);
      for (std::size_t i = 0; i < nm; ++i) {
        const ChainParams& c = m.muscles[i].chain;
        for (int j = 1; j <= 4; ++j) {
          const double K = std::max(c.K[j - 1], c.K[j]);
          const double tol_u = opt.force_tol / K;
          chain_tol[2 + chain_states * i + (j - 1)] = tol_u;
          chain_tol[2 + chain_states * i + 4 + (j - 1)] = tol_u * std::sqrt(K / c.m[j]);
        }
      }
    }
    l0 = st.l0.data();
    taut = st.taut;
    root_dir.assign(nm, 0);
    roots.assign(nm, 0);
    ext = &in;
    P.assign(nm, InternalForces<double>{0, 0, 0, 0, 0});
    callback_error = nullptr;
    last_message.clear();
    rhs_evals = jac_evals = 0;

    double t = t_out[0];
    if (n != nstate || n_muscles != static_cast<int>(nm)) setup(nstate, static_cast<int>(nm), t);
    double* yy = N_VGetArrayPointer(y);
    std::copy(st.y.begin(), st.y.end(), yy);
    check_flag(CVodeReInit(cvode, t, y), "CVodeReInit");
    set_root_directions();

    SimulationResult r;
    r.t = t_out;
    r.y.reserve(t_out.size());
    r.taut.reserve(t_out.size());
    r.y.emplace_back(yy, yy + nstate);
    r.taut.push_back(taut);
    std::vector<double> dy(static_cast<std::size_t>(nstate));
    for (std::size_t k = 1; k < t_out.size(); ++k) {
      const double tout = t_out[k];
      while (t < tout) {
        const int flag = CVode(cvode, tout, y, &t, CV_NORMAL);
        if (callback_error) std::rethrow_exception(callback_error);
        if (flag == CV_TOO_CLOSE) {
          // An output time a few roundoffs past a root: one Euler step there.
          rhs(m, l0, taut.data(), yy, inputs(t), dy.data());
          for (int i = 0; i < nstate; ++i) yy[i] += (tout - t) * dy[static_cast<std::size_t>(i)];
          t = tout;
          check_flag(CVodeReInit(cvode, t, y), "CVodeReInit");
          break;
        }
        if (flag < 0) fail(flag, t);
        if (r.steps > opt.max_steps) throw SimulationError("nine-muscle simulation: more than max_steps steps");
        if (flag == CV_ROOT_RETURN) {
          check_flag(CVodeGetRootInfo(cvode, roots.data()), "CVodeGetRootInfo");
          // A muscle switches where its force crosses zero in the direction of the switch
          // (df0/dt is the same in both modes at f0 = 0: m1 and alpha'' see f0 = 0 either
          // way). A root whose slope says otherwise is a grazing touch of zero, found through
          // the numerical error of f0 = K0 (u0 - u1), a difference of two near-equal
          // displacements: the mode is kept.
          rhs(m, l0, taut.data(), yy, inputs(t), dy.data());
          bool switched = false;
          for (std::size_t i = 0; i < nm; ++i) {
            if (roots[i] == 0) continue;
            const double slope = tendon_force_rate(m, yy, dy.data(), i);
            if (taut[i] ? slope > 0 : slope < 0) continue;
            taut[i] = static_cast<char>(!taut[i]);
            switched = true;
          }
          if (!switched) {  // CVODE goes on past the root without a restart
            if (++r.grazings > opt.max_switches)
              throw SimulationError("nine-muscle simulation: more than max_switches grazing roots");
            continue;
          }
          ++r.switches;
          r.switch_times.push_back(t);
          if (r.switches > opt.max_switches)
            throw SimulationError("nine-muscle simulation: more than max_switches slack/taut switches (chattering)");
          add_counters(r);
          check_flag(CVodeReInit(cvode, t, y), "CVodeReInit");
          set_root_directions();
        }
      }
      r.y.emplace_back(yy, yy + nstate);
      r.taut.push_back(taut);
    }
    add_counters(r);
    r.rhs_evals = rhs_evals;
    r.jac_evals = jac_evals;
    return r;
  }
};

NineMuscleSimulator::NineMuscleSimulator(const SimulationOptions& opt) : impl_(std::make_unique<Impl>(opt)) {}
NineMuscleSimulator::~NineMuscleSimulator() = default;

SimulationResult NineMuscleSimulator::simulate(const NineMuscleModel& m, const Start& start,
                                               const std::vector<double>& t_out, const ExternalInputs& in) {
  return impl_->run(m, start, t_out, in);
}

SimulationResult simulate(const NineMuscleModel& m, const Start& start, const std::vector<double>& t_out,
                          const SimulationOptions& opt, const ExternalInputs& in) {
  NineMuscleSimulator sim(opt);
  return sim.simulate(m, start, t_out, in);
}

}  // namespace armfit::nine_muscle
