#include "bench_stepper.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <vector>

#include "armfit/inverse.hpp"
#include "io/subject_file.hpp"
#include "simulate/feedforward.hpp"
#include "simulate/stepper.hpp"

namespace armfit_bench {

namespace {

using Clock = std::chrono::steady_clock;

// CPU time of this thread [s]: unlike the wall time, not inflated when other processes
// take the core.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A computed-torque tracking law with the inverse model: the acceleration the desired
// trajectory asks for plus PD on the measured error, turned into activations by the inverse
// model at the measured state, into the excitation that reaches them in one period, and into
// pulse widths. What a 1-kHz FES controller would run each period.
class TrackingLaw {
 public:
  TrackingLaw(const armfit::Stepper& st, armfit::DesiredTrajectory d, double h)
      : st_(st), desired_(std::move(d)), h_(h) {}
  armfit::MuscleCommand operator()(double t, const armfit::StepperState& x) const {
    const armfit::DesiredState d = desired_(t + h_);
    const armfit::DesiredState now = desired_(t);
    const double alpha = d.alpha + kp_ * (now.theta - x.theta) + kd_ * (now.omega - x.omega);
    const auto inv = armfit::inverse_muscle_forces(st_.model(), st_.muscles(), x.theta, x.omega, alpha, 0.02);
    armfit::MuscleCommand c = armfit::MuscleCommand::pulse_width(0, 0);
    for (int i = 0; i < 2; ++i) {
      const auto& mu = st_.muscles()[static_cast<std::size_t>(i)];
      double u = armfit::excitation_for_activation(mu.activation, x.activation[i], inv.activation[i], h_);
      u = std::clamp(u, 0.0, 1.0);
      c.value[i] = armfit::pulse_width_for_recruitment(mu.recruitment, u);
    }
    return c;
  }

 private:
  const armfit::Stepper& st_;
  armfit::DesiredTrajectory desired_;
  double h_;
  double kp_ = 400, kd_ = 40;
};

}  // namespace

int run_stepper_benchmarks(const std::string& subject_file, const std::string& params_file,
                           const StepperBenchOptions& o) {
  try {
    const armfit::Subject subject = armfit::load_subject(subject_file).subject;
    const armfit::PassiveParams<double> params = armfit::load_params(params_file);
    const double h = 1e-3;
    const double th0 = 120 * M_PI / 180, th1 = 60 * M_PI / 180;
    fmt::print("\n== Stepper ({}, {}; upper arm hanging, default tolerances rtol 1e-6, one thread) ==\n",
               subject_file, params_file);

    // 1. One control step: a new stimulation pair every 1 ms (the tracking law sampled at the
    //    step's start, then one step through recruitment, activation and the Hill CE).
    std::vector<double> step_medians, run_times, run_cpu, rms_errors;
    std::vector<double> cvode_steps;
    for (int r = 0; r < o.runs; ++r) {
      armfit::Stepper st(subject, params, 0.0);
      const armfit::DesiredTrajectory desired = armfit::minimum_jerk(th0, th1, 1.0, 0.5);
      TrackingLaw law(st, desired, h);
      armfit::StepperState x;
      x.theta = th0;
      x.activation = armfit::inverse_muscle_forces(st.model(), st.muscles(), th0, 0.0, 0.0, 0.02).activation;
      st.set_state(x);
      std::vector<double> per_step;
      per_step.reserve(static_cast<std::size_t>(o.steps));
      long steps = 0;
      for (int k = 0; k < o.steps; ++k) {
        const auto t0 = Clock::now();
        const armfit::MuscleCommand c = law(st.state().t, st.state());
        const armfit::StepOutput out = st.step(h, c);
        const std::chrono::duration<double, std::micro> dt = Clock::now() - t0;
        if (!out.sim.ok()) throw std::runtime_error(std::string("stepper failed: ") + out.sim.message);
        per_step.push_back(dt.count());
        steps += out.sim.steps;
      }
      step_medians.push_back(median(per_step));
      cvode_steps.push_back(static_cast<double>(steps) / o.steps);
    }
    fmt::print("one 1-ms control step (stimulation, activation, law + inverse model included): median {:.2f} us "
               "(runs: {:.2f}-{:.2f} us; {:.1f} CVODE steps per control step; target <= 20 us)\n",
               median(step_medians), *std::min_element(step_medians.begin(), step_medians.end()),
               *std::max_element(step_medians.begin(), step_medians.end()), median(cvode_steps));

    // 2. A 10-s closed-loop run at 1 kHz: the same law through a ZeroOrderHold, one call.
    for (int r = 0; r < o.runs; ++r) {
      armfit::Stepper st(subject, params, 0.0);
      const armfit::DesiredTrajectory desired = armfit::minimum_jerk(th0, th1, 1.0, 0.5);
      TrackingLaw law(st, desired, h);
      armfit::StepperState x;
      x.theta = th0;
      x.activation = armfit::inverse_muscle_forces(st.model(), st.muscles(), th0, 0.0, 0.0, 0.02).activation;
      st.set_state(x);
      armfit::ZeroOrderHold zoh([&](double t, const armfit::StepperState& s) { return law(t, s); }, h);
      double sq = 0;
      const auto t0 = Clock::now();
      const double c0 = thread_cpu_seconds();
      for (int k = 0; k < o.steps; ++k) {
        const armfit::StepOutput out = st.step(h, zoh);
        if (!out.sim.ok()) throw std::runtime_error(std::string("stepper failed: ") + out.sim.message);
        const double e = out.state.theta - desired(out.state.t).theta;
        sq += e * e;
      }
      const std::chrono::duration<double> dt = Clock::now() - t0;
      run_times.push_back(dt.count());
      run_cpu.push_back(thread_cpu_seconds() - c0);
      rms_errors.push_back(std::sqrt(sq / o.steps) * 180 / M_PI);
    }
    fmt::print("{}-s closed-loop run at 1 kHz (zero-order hold, tracking 60 deg min-jerk): median wall {:.3f} s "
               "(runs: {:.3f}-{:.3f} s), median thread CPU {:.3f} s (runs: {:.3f}-{:.3f} s); target <= 0.2 s; "
               "RMS tracking error {:.4f} deg\n",
               o.steps * h, median(run_times), *std::min_element(run_times.begin(), run_times.end()),
               *std::max_element(run_times.begin(), run_times.end()), median(run_cpu),
               *std::min_element(run_cpu.begin(), run_cpu.end()), *std::max_element(run_cpu.begin(), run_cpu.end()),
               median(rms_errors));

    // 3. The four-state continuous mode against the held mode: the same PD law on
    //    stimulation (tracking the min-jerk movement), sampled at each 1-ms step's start and
    //    held (two states, exact activation), or evaluated inside the integration (four
    //    states). Both in the same run, one after the other, so that their ratio is of the
    //    same machine load.
    {
      const armfit::DesiredTrajectory desired = armfit::minimum_jerk(th0, th1, 1.0, 0.5);
      auto pd = [&desired](double t, const armfit::StepperState& x) {
        const armfit::DesiredState d = desired(t);
        const double e = 3.0 * (x.theta - d.theta) + 0.3 * (x.omega - d.omega);
        return armfit::MuscleCommand::intensity(std::clamp(0.2 + e, 0.0, 1.0), std::clamp(0.2 - e, 0.0, 1.0));
      };
      const armfit::Controller law = pd;
      std::vector<double> held_med, cont_med, ratios, held_steps, cont_steps, cont_switches;
      for (int r = 0; r < o.runs; ++r) {
        for (int mode = 0; mode < 2; ++mode) {
          armfit::Stepper st(subject, params, 0.0);
          armfit::StepperState x;
          x.theta = th0;
          st.set_state(x);
          std::vector<double> per_step;
          per_step.reserve(static_cast<std::size_t>(o.steps));
          long steps = 0, switches = 0;
          for (int k = 0; k < o.steps; ++k) {
            const auto t0 = Clock::now();
            const armfit::StepOutput out = mode == 0 ? st.step(h, pd(st.state().t, st.state())) : st.step(h, law);
            const std::chrono::duration<double, std::micro> dt = Clock::now() - t0;
            if (!out.sim.ok()) throw std::runtime_error(std::string("stepper failed: ") + out.sim.message);
            per_step.push_back(dt.count());
            steps += out.sim.steps;
            for (const armfit::SwitchEvent& ev : st.events()) switches += ev.index >= armfit::switch_count;
          }
          (mode == 0 ? held_med : cont_med).push_back(median(per_step));
          (mode == 0 ? held_steps : cont_steps).push_back(static_cast<double>(steps) / o.steps);
          if (mode == 1) cont_switches.push_back(static_cast<double>(switches));
        }
        ratios.push_back(cont_med.back() / held_med.back());
      }
      fmt::print("PD law on stimulation, 1-ms steps: held per step (2 states, exact activation) median {:.2f} us "
                 "(runs {:.2f}-{:.2f}, {:.1f} CVODE steps per step); continuous (4 states) median {:.2f} us "
                 "(runs {:.2f}-{:.2f}, {:.1f} CVODE steps per step, {:.0f} activation switches per run); "
                 "ratio continuous / held in the same run: median {:.2f} (runs {:.2f}-{:.2f})\n",
                 median(held_med), *std::min_element(held_med.begin(), held_med.end()),
                 *std::max_element(held_med.begin(), held_med.end()), median(held_steps), median(cont_med),
                 *std::min_element(cont_med.begin(), cont_med.end()), *std::max_element(cont_med.begin(), cont_med.end()),
                 median(cont_steps), median(cont_switches), median(ratios),
                 *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()));
    }

    // 4. Accuracy at the fit's tolerance: a free fall stepped at 1 ms against the simulator,
    //    without and with a stretch reflex (g_r 300 N s/m; the stepper's history of the
    //    delayed state against the simulator's).
    for (const bool with_reflex : {false, true})
    for (const double rtol : {1e-6, 1e-10})
    for (int e = 1; e <= 3; ++e) {
      armfit::SolverOptions solver;
      solver.rtol = rtol;
      solver.atol = rtol * 1e-2;
      solver.max_steps = 1000000;
      const armfit::Experiment ex = *armfit::experiment_from_number(e);
      armfit::EffectParams<double> fx;
      if (with_reflex) fx["g_r"] = 300;
      const armfit::ArmModel<double> m = armfit::make_model(subject, params, ex, 0.0, fx);
      const double theta0 = armfit::nominal_theta0(ex, subject.limits.theta_lim1);
      const std::vector<double> grid = armfit::uniform_grid(2.0, 1000.0);
      armfit::Simulator sim(solver);
      armfit::Trajectory ref;
      if (!sim.simulate(m, theta0, grid, ref).ok()) throw std::runtime_error("free fall failed");
      armfit::StepperOptions so;
      so.experiment = ex;
      so.solver = solver;
      so.effects = fx;
      armfit::Stepper st(subject, params, armfit::posture_angle(ex), so);
      armfit::StepperState x;
      x.theta = theta0;
      st.set_state(x);
      st.set_release(0.0, theta0);
      double worst = 0;
      long events = 0;
      for (std::size_t k = 1; k < grid.size(); ++k) {
        const armfit::StepOutput out = st.step(h, armfit::MuscleCommand::forces(0, 0));
        worst = std::max(worst, std::fabs(out.state.theta - ref.theta[k]));
        events += out.sim.events;
      }
      fmt::print("free fall{}, experiment {}, stepped at 1 ms vs Simulator::simulate (rtol {:.0e}, atol {:.0e}): "
                 "max |dtheta| {:.2e} rad over 2 s, {} events stepped, {} in the free fall\n",
                 with_reflex ? " with stretch reflex (g_r 300)" : "", e, rtol, solver.atol, worst, events,
                 sim.events().size());
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "armfit_bench: error: {}\n", e.what());
    return 1;
  }
}

}  // namespace armfit_bench
