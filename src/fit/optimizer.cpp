#include "fit/optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

namespace armfit {

namespace {

std::vector<double> passive_column(double ParamSpec::*field) {
  std::vector<double> v;
  for (const ParamSpec& p : passive_parameters) v.push_back(p.*field);
  return v;
}

}  // namespace

std::vector<double> lower_bounds() { return passive_column(&ParamSpec::lower); }
std::vector<double> upper_bounds() { return passive_column(&ParamSpec::upper); }
std::vector<double> typical_scale() { return passive_column(&ParamSpec::scale); }

namespace {

struct NloptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using NloptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDeleter>;

struct CallbackState {
  const VectorObjective* f = nullptr;
  nlopt_opt opt = nullptr;
  const std::atomic<bool>* stop = nullptr;
  const ProgressFunction* progress = nullptr;
  std::size_t evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> x, best_x;
  std::exception_ptr error;
  bool interrupted = false;
};

// NLopt's C callback: no exception leaves it; a stop request or an error ends the run.
double nlopt_objective(unsigned n, const double* x, double* /*grad*/, void* data) noexcept {
  auto* s = static_cast<CallbackState*>(data);
  try {
    if (s->stop && s->stop->load(std::memory_order_relaxed)) {
      s->interrupted = true;
      nlopt_force_stop(s->opt);
      return s->best;
    }
    std::copy(x, x + n, s->x.begin());
    const double f = (*s->f)(s->x);
    ++s->evaluations;
    if (f < s->best) {
      s->best = f;
      s->best_x = s->x;
    }
    if (s->progress && *s->progress) (*s->progress)(s->best, s->evaluations);
    return f;
  } catch (...) {
    s->error = std::current_exception();
    nlopt_force_stop(s->opt);
    return std::numeric_limits<double>::infinity();
  }
}

const char* describe(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol_rel reached";
    case NLOPT_XTOL_REACHED: return "xtol_rel reached";
    case NLOPT_MAXEVAL_REACHED: return "maxeval reached";
    case NLOPT_MAXTIME_REACHED: return "maxtime reached";
    case NLOPT_FAILURE: return "NLopt failure";
    case NLOPT_INVALID_ARGS: return "NLopt: invalid arguments";
    case NLOPT_OUT_OF_MEMORY: return "NLopt: out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "stopped";
    default: break;
  }
  return "unknown NLopt result";
}

void check(nlopt_result r, const char* what) {
  if (r < 0) throw std::runtime_error(std::string("NLopt setup failed: ") + what + ": " + describe(r));
}

}  // namespace

VectorRunResult minimise_vector(const VectorObjective& f, std::vector<double> x,
                                const std::vector<double>& lo, const std::vector<double>& hi,
                                const std::vector<double>& scale, const LocalRunOptions& options,
                                const std::atomic<bool>* stop, const ProgressFunction& progress) {
  const auto n = static_cast<unsigned>(x.size());
  if (n == 0 || lo.size() != n || hi.size() != n || scale.size() != n)
    throw std::invalid_argument("minimise_vector: inconsistent dimensions");
  const nlopt_algorithm algorithm =
      options.algorithm == FitAlgorithm::subplex ? NLOPT_LN_SBPLX : NLOPT_LN_NELDERMEAD;
  NloptHandle opt(nlopt_create(algorithm, n));
  if (!opt) throw std::runtime_error("NLopt: nlopt_create failed");

  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i) {
    x[i] = std::clamp(x[i], lo[i], hi[i]);
    step[i] = std::min(options.initial_step * std::max(std::abs(x[i]), scale[i]), 0.5 * (hi[i] - lo[i]));
  }
  check(nlopt_set_lower_bounds(opt.get(), lo.data()), "lower bounds");
  check(nlopt_set_upper_bounds(opt.get(), hi.data()), "upper bounds");
  check(nlopt_set_initial_step(opt.get(), step.data()), "initial step");
  check(nlopt_set_ftol_rel(opt.get(), options.ftol_rel), "ftol_rel");
  check(nlopt_set_xtol_rel(opt.get(), options.xtol_rel), "xtol_rel");
  check(nlopt_set_maxeval(opt.get(), static_cast<int>(options.max_evaluations)), "maxeval");

  CallbackState state;
  state.f = &f;
  state.opt = opt.get();
  state.stop = stop;
  state.progress = &progress;
  state.x = x;
  state.best_x = x;
  check(nlopt_set_min_objective(opt.get(), &nlopt_objective, &state), "objective");
  double value = 0;
  const nlopt_result r = nlopt_optimize(opt.get(), x.data(), &value);
  if (state.error) std::rethrow_exception(state.error);
  if (r < 0 && r != NLOPT_FORCED_STOP && r != NLOPT_ROUNDOFF_LIMITED)
    throw std::runtime_error(std::string("NLopt failed: ") + describe(r));

  VectorRunResult out;
  out.x = state.best_x;  // the best point evaluated (NLopt's x is the same except after a forced stop)
  out.value = state.best;
  out.evaluations = state.evaluations;
  out.stop_reason = describe(r);
  out.interrupted = state.interrupted;
  return out;
}

LocalRunResult minimise(Objective& objective, const PassiveParams<double>& start,
                        const LocalRunOptions& options, const std::atomic<bool>* stop,
                        const ProgressFunction& progress) {
  constexpr std::size_t n = PassiveParams<>::size;
  const auto lo = lower_bounds(), hi = upper_bounds(), scale = typical_scale();
  const auto x0 = start.as_array();
  const VectorObjective f = [&](const std::vector<double>& x) {
    std::array<double, n> v{};
    std::copy(x.begin(), x.end(), v.begin());
    return objective(PassiveParams<double>::from_array(v));
  };
  const VectorRunResult r = minimise_vector(f, {x0.begin(), x0.end()}, lo, hi, scale, options, stop, progress);
  LocalRunResult out;
  out.start = start;
  std::array<double, n> best{};
  std::copy(r.x.begin(), r.x.end(), best.begin());
  out.params = PassiveParams<double>::from_array(best);
  out.mae = r.value;
  out.evaluations = r.evaluations;
  out.stop_reason = r.stop_reason;
  out.interrupted = r.interrupted;
  return out;
}

}  // namespace armfit
