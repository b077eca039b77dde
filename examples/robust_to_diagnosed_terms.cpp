// A controller designed on the journal's model (the seven fitted passive parameters only),
// run on a plant that also has the extra physics a diagnosis finds: does it keep working?
//
//   robust_to_diagnosed_terms data/P1.yaml data/P1.table3.yaml out_dir
//
// The controller is track_minimum_jerk's (tracking_controller.hpp: inverse-model
// feedforward + PID, stimulation at 1 kHz, zero-order hold), tracking a 60-deg minimum-jerk
// flexion in 1 s (120 to 60 deg, held for 1 s), upper arm hanging. Its inverse model is the
// base model's. The plant is run
//   1. without terms (the plant is the design model),
//   2. with the diagnosed terms, with the PID feedback,
//   3. with the diagnosed terms, feedforward only (armfit::FeedforwardController: the same
//      inverse model, no measurement),
// and, as a check of the design, 0. without terms, feedforward only.
//
// The terms are constructed here, at the values the diagnosis estimated on the demo
// datasets (docs/diagnosis.md, "The demo datasets"): joint Coulomb friction tau_c = 0.0423
// N m, thixotropy k_thix = 1.01 N m/rad (a spring about the rest angle fading in 0.2 s after
// the movement starts from rest), and a gravity-moment error dmd = 0.0218 kg m (m_arm d_arm
// 16 % above the measured 0.138 kg m). A diagnosed parameters file would give the same terms;
// the engine had no reader for one when this was written. The joint-limit stiffening is left
// out because the movement stays 10 deg inside both limits, where it is zero; the stretch
// reflex because the stepper refused terms reading the delayed state when this was written
// (it steps them now, docs/stepper.md; the numbers in docs/library.md are without it).
//
// Writes out_dir/robust_to_diagnosed_terms.csv (per 1-ms period: time, desired angle, the
// angle of runs 1-3, the pulse widths of runs 1-3) and out_dir/robust_to_diagnosed_terms.png
// (the three trajectories against the desired one, and their errors; left out with a warning
// if gnuplot cannot run). Prints the RMS error of each run, and of runs 2 and 3 with each
// term alone.
//
// Exit status 0; 4 when the result is physically wrong: an RMS error above 0.05 deg on the
// plant without terms (runs 0 and 1), above 0.5 deg with the terms and the feedback (run 2),
// or feedforward only on the plant with terms (run 3) not at least 5 times worse than run 2
// (the terms would then not matter, and the example would show nothing);
// 3 when the solver fails; 1 on bad input.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <armfit/armfit.hpp>
#include <armfit/engine/io/atomic_file.hpp>
#include <armfit/engine/io/subject_file.hpp>
#include <armfit/engine/report/gnuplot.hpp>
#include <armfit/engine/simulate/feedforward.hpp>
#include <armfit/engine/simulate/stepper.hpp>

#include "tracking_controller.hpp"

namespace {

constexpr double deg = M_PI / 180;
constexpr double h = 1e-3;                // control period [s]
constexpr double t_end = 2.0;
constexpr double co_contraction = 0.05;
constexpr double design_bound_deg = 0.05;   // RMS on the design plant above this: a broken design
constexpr double feedback_bound_deg = 0.5;  // RMS with the terms above this: the feedback did not cope
constexpr double feedback_gain_min = 5;     // feedforward-only at least this much worse

struct Run {
  std::vector<double> t, theta, pw_b, pw_t;
  double rms_deg = 0;
  long saturated = 0;
};

// One run of 2 s from rest at 120 deg with the holding activations of the design model.
// `feedback`: the PID controller; otherwise FeedforwardController alone.
Run run(const armfit::Subject& subject, const armfit::PassiveParams<double>& params,
        const armfit::EffectParams<double>& terms, const armfit::DesiredTrajectory& desired, bool feedback) {
  // The design model: no terms.
  const armfit::Stepper design(subject, params, 0.0);
  armfit::StepperOptions po;
  po.effects = terms;
  armfit::Stepper plant(subject, params, 0.0, po);

  examples::TrackingController pid(design.model(), design.muscles(), desired, examples::PidGains::triple_pole(15),
                                   h, co_contraction);
  armfit::FeedforwardOptions fo;
  fo.co_contraction = co_contraction;
  armfit::FeedforwardController ff(design.model(), design.muscles(), desired, fo);

  armfit::StepperState x;
  x.theta = desired(0).theta;
  x.activation = pid.holding_activation(0.0);
  plant.set_state(x);
  plant.set_release(0.0, x.theta);  // at rest at the start: thixotropy counts from here
  pid.reset(x.activation);
  ff.reset(x.activation);
  armfit::ZeroOrderHold zoh(feedback ? pid.law() : ff.law(h), h);

  Run r;
  double sq = 0;
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int k = 1; k <= n; ++k) {
    const armfit::StepOutput o = plant.step(h, zoh);
    if (!o.sim.ok())
      throw std::runtime_error("solver failed at t = " + std::to_string(o.state.t) + " s: " + o.sim.message);
    const double e = o.state.theta - desired(o.state.t).theta;
    sq += e * e;
    r.t.push_back(o.state.t);
    r.theta.push_back(o.state.theta);
    r.pw_b.push_back(o.command.value[0]);
    r.pw_t.push_back(o.command.value[1]);
  }
  r.rms_deg = std::sqrt(sq / n) / deg;
  r.saturated = feedback ? pid.saturated_commands() : ff.saturated_commands();
  return r;
}

std::string csv(const std::vector<double>& theta_d, const Run& bare, const Run& fb, const Run& ffo) {
  std::string s =
      "t_s,theta_desired_rad,theta_no_terms_rad,theta_terms_feedback_rad,theta_terms_feedforward_only_rad,"
      "pw_biceps_no_terms_us,pw_triceps_no_terms_us,pw_biceps_terms_feedback_us,pw_triceps_terms_feedback_us,"
      "pw_biceps_terms_feedforward_only_us,pw_triceps_terms_feedforward_only_us\n";
  char line[512];
  for (std::size_t k = 0; k < bare.t.size(); ++k) {
    std::snprintf(line, sizeof line, "%.3f,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", bare.t[k], theta_d[k],
                  bare.theta[k], fb.theta[k], ffo.theta[k], bare.pw_b[k], bare.pw_t[k], fb.pw_b[k], fb.pw_t[k],
                  ffo.pw_b[k], ffo.pw_t[k]);
    s += line;
  }
  return s;
}

std::string figure_script(const std::vector<double>& theta_d, const Run& bare, const Run& fb, const Run& ffo,
                          const std::string& subject) {
  std::vector<std::vector<double>> cols(8);
  for (std::size_t k = 0; k < bare.t.size(); ++k) {
    cols[0].push_back(bare.t[k]);
    cols[1].push_back(theta_d[k] / deg);
    cols[2].push_back(bare.theta[k] / deg);
    cols[3].push_back(fb.theta[k] / deg);
    cols[4].push_back(ffo.theta[k] / deg);
    // |achieved - desired|, for a logarithmic axis (an exact zero, at the start, is left out).
    cols[5].push_back(std::fabs(bare.theta[k] - theta_d[k]) / deg);
    cols[6].push_back(std::fabs(fb.theta[k] - theta_d[k]) / deg);
    cols[7].push_back(std::fabs(ffo.theta[k] - theta_d[k]) / deg);
  }
  char l1[128], l2[128], l3[128];
  std::snprintf(l1, sizeof l1, "no terms, PID + feedforward (RMS %.4f deg)", bare.rms_deg);
  std::snprintf(l2, sizeof l2, "diagnosed terms, PID + feedforward (RMS %.4f deg)", fb.rms_deg);
  std::snprintf(l3, sizeof l3, "diagnosed terms, feedforward only (RMS %.3f deg)", ffo.rms_deg);
  std::string s = armfit::gnuplot_datablock("d", cols);
  s += "set multiplot layout 2,1 title " +
       armfit::gnuplot_quote("Controller designed without the diagnosed terms, run on a plant with them\nsubject " +
                             subject +
                             ", upper arm hanging; terms: Coulomb friction, thixotropy, gravity-moment error") +
       " font ',13'\n";
  s += "set grid\nset xrange [0:2]\nset lmargin 12\nset key bottom right box opaque noenhanced\n";
  s += "set yrange [30:135]\n";  // room for the key below the hold at 60 deg
  s += "set ylabel 'elbow angle [deg]'\nset format x ''\nunset xlabel\n";
  s += "plot $d using 1:2 with lines lw 6 lc rgb '#c8c8c8' title 'desired', "
       "$d using 1:3 with lines lw 1.5 lc rgb '#3b6fb6' title " + armfit::gnuplot_quote(l1) +
       ", $d using 1:4 with lines lw 1.5 dt 2 lc rgb '#27864a' title " + armfit::gnuplot_quote(l2) +
       ", $d using 1:5 with lines lw 1.5 lc rgb '#c0392b' title " + armfit::gnuplot_quote(l3) + "\n";
  s += "set format x '%g'\nset xlabel 'time [s]'\nset ylabel '|achieved - desired| [deg]'\n"
       "set logscale y\nset yrange [1e-5:1e3]\nset format y '10^{%T}'\nset key top left box opaque\n";
  s += "plot $d using 1:6 with lines lw 1.5 lc rgb '#3b6fb6' title 'no terms, PID + feedforward', "
       "$d using 1:7 with lines lw 1.5 dt 2 lc rgb '#27864a' title 'diagnosed terms, PID + feedforward', "
       "$d using 1:8 with lines lw 1.5 lc rgb '#c0392b' title 'diagnosed terms, feedforward only'\n";
  s += "unset multiplot\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: robust_to_diagnosed_terms SUBJECT.yaml PARAMS.yaml OUT_DIR\n");
    return 2;
  }
  try {
    const armfit::Subject subject = armfit::load_subject(argv[1]).subject;
    const armfit::PassiveParams<double> params = armfit::load_params(argv[2]);
    const std::filesystem::path out_dir = argv[3];
    std::filesystem::create_directories(out_dir);

    armfit::EffectParams<double> terms;  // the diagnosis's estimates on the demos
    terms["tau_c"] = 0.0423;             // joint_coulomb_friction [N m]
    terms["k_thix"] = 1.01;              // thixotropy [N m/rad]
    terms["dmd"] = 0.0218;               // gravity_moment_error [kg m]

    const armfit::DesiredTrajectory desired = armfit::minimum_jerk(120 * deg, 60 * deg, 1.0, 0.0);
    const armfit::EffectParams<double> none;
    Run bare_ff, bare, fb, ffo;
    try {
      bare_ff = run(subject, params, none, desired, false);
      bare = run(subject, params, none, desired, true);
      fb = run(subject, params, terms, desired, true);
      ffo = run(subject, params, terms, desired, false);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "robust_to_diagnosed_terms: %s\n", e.what());
      return 3;
    }
    std::vector<double> theta_d;
    for (double t : bare.t) theta_d.push_back(desired(t).theta);

    const std::filesystem::path csv_file = out_dir / "robust_to_diagnosed_terms.csv";
    armfit::write_file_atomically(csv_file, csv(theta_d, bare, fb, ffo));
    const std::filesystem::path png = out_dir / "robust_to_diagnosed_terms.png";
    try {
      armfit::render_png(figure_script(theta_d, bare, fb, ffo, subject.name), png, 1100, 850);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "robust_to_diagnosed_terms: warning: no figure: %s\n", e.what());
    }

    std::printf("%s, upper arm hanging, 60 deg minimum-jerk flexion in 1 s; controller designed without terms\n",
                subject.name.c_str());
    std::printf("RMS tracking error over %.1f s [deg] (saturated commands in parentheses):\n", t_end);
    std::printf("  plant without terms, feedforward only:  %.4f (%ld)\n", bare_ff.rms_deg, bare_ff.saturated);
    std::printf("  plant without terms, PID + feedforward: %.4f (%ld)\n", bare.rms_deg, bare.saturated);
    std::printf("  plant with terms,    PID + feedforward: %.4f (%ld)\n", fb.rms_deg, fb.saturated);
    std::printf("  plant with terms,    feedforward only:  %.4f (%ld)\n", ffo.rms_deg, ffo.saturated);

    // What each term alone does to the same controller, with and without feedback.
    std::printf("each term alone, RMS [deg] feedforward only / PID + feedforward:\n");
    for (const char* name : {"tau_c", "k_thix", "dmd"}) {
      armfit::EffectParams<double> one;
      one[name] = terms[name];
      const double ff_one = run(subject, params, one, desired, false).rms_deg;
      const double fb_one = run(subject, params, one, desired, true).rms_deg;
      std::printf("  %-6s = %-7g %8.4f / %.4f\n", name, terms[name], ff_one, fb_one);
    }
    std::printf("-> %s\n", csv_file.string().c_str());

    const bool ok = bare_ff.rms_deg <= design_bound_deg && bare.rms_deg <= design_bound_deg &&
                    fb.rms_deg <= feedback_bound_deg && ffo.rms_deg >= feedback_gain_min * fb.rms_deg;
    if (!ok) {
      std::fprintf(stderr,
                   "robust_to_diagnosed_terms: physically wrong: the RMS error must stay within %.2f deg on the "
                   "plant without terms and %.2f deg with the terms and feedback, and feedforward only on the plant "
                   "with terms be at least %.0f times worse than with feedback\n",
                   design_bound_deg, feedback_bound_deg, feedback_gain_min);
      return 4;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robust_to_diagnosed_terms: %s\n", e.what());
    return 1;
  }
}
