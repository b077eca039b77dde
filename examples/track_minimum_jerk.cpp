// Closed-loop FES tracking: a 60-deg minimum-jerk elbow flexion in 1 s (120 to 60 deg, then
// held for 1 s), upper arm hanging, driven by biceps and triceps stimulation (pulse widths)
// from inverse-model feedforward with a PID correction (tracking_controller.hpp), sampled
// and held at 1 kHz (armfit::ZeroOrderHold), on a fitted subject's arm (armfit::Stepper).
//
//   track_minimum_jerk data/P1.yaml data/P1.table3.yaml out_dir
//
// Writes out_dir/track_minimum_jerk.csv (one row per 1-ms control period: time, desired and
// achieved angle, velocity, the pulse widths held over the period ending there, activations,
// contractile forces and muscle tensions) and out_dir/track_minimum_jerk.png (desired against
// achieved angle, the stimulation below; drawn by gnuplot, left out with a warning if gnuplot
// cannot run). Prints the RMS tracking error.
//
// Exit status 0; 4 when the tracking is physically wrong: RMS error above 0.05 deg, or the
// hold at 60 deg off by more than 0.05 deg; 3 when the solver fails; 1 on bad input.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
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
constexpr double h = 1e-3;             // control period [s]: 1 kHz
constexpr double t_end = 2.0;          // 1 s of movement, 1 s of hold
constexpr double rms_bound_deg = 0.05;  // a tracking error above this is a broken controller
constexpr double hold_bound_deg = 0.05;

struct Row {
  double t, theta_d, theta, omega, pw_b, pw_t, a_b, a_t, fce_b, fce_t, F_b, F_t;
};

std::string csv(const std::vector<Row>& rows) {
  std::string s =
      "t_s,theta_desired_rad,theta_rad,omega_rad_s,pw_biceps_us,pw_triceps_us,activation_biceps,"
      "activation_triceps,F_CE_biceps_N,F_CE_triceps_N,tension_biceps_N,tension_triceps_N\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%.3f,%.9g,%.9g,%.9g,%.6g,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", r.t, r.theta_d,
                  r.theta, r.omega, r.pw_b, r.pw_t, r.a_b, r.a_t, r.fce_b, r.fce_t, r.F_b, r.F_t);
    s += line;
  }
  return s;
}

// Desired against achieved angle above, the pulse widths below.
std::string figure_script(const std::vector<Row>& rows, const std::string& subject, double rms_deg) {
  std::vector<std::vector<double>> cols(5);
  for (const Row& r : rows) {
    cols[0].push_back(r.t);
    cols[1].push_back(r.theta_d / deg);
    cols[2].push_back(r.theta / deg);
    cols[3].push_back(r.pw_b);
    cols[4].push_back(r.pw_t);
  }
  char title[256];
  std::snprintf(title, sizeof title,
                "60-deg minimum-jerk flexion in 1 s, PID + inverse-model feedforward at 1 kHz: RMS error %.4f deg", rms_deg);
  std::string s = armfit::gnuplot_datablock("d", cols);
  s += "set multiplot layout 2,1 title " + armfit::gnuplot_quote(std::string(title) + "\nsubject " + subject +
                                                                  ", upper arm hanging") +
       " font ',13'\n";
  s += "set grid\nset xrange [0:2]\nset key top right\nset lmargin 12\n";
  s += "set ylabel 'elbow angle [deg]'\nset format x ''\nunset xlabel\n";
  s += "plot $d using 1:2 with lines lw 4 lc rgb '#b0b0b0' title 'desired', "
       "$d using 1:3 with lines lw 1.5 lc rgb '#3b6fb6' title 'achieved'\n";
  s += "set format x '%g'\nset xlabel 'time [s]'\nset ylabel 'pulse width [us]'\nset yrange [0:*]\n";
  s += "plot $d using 1:4 with lines lw 1.5 lc rgb '#c0392b' title 'biceps', "
       "$d using 1:5 with lines lw 1.5 lc rgb '#27864a' title 'triceps'\n";
  s += "unset multiplot\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: track_minimum_jerk SUBJECT.yaml PARAMS.yaml OUT_DIR\n");
    return 2;
  }
  try {
    const armfit::Subject subject = armfit::load_subject(argv[1]).subject;
    const armfit::PassiveParams<double> params = armfit::load_params(argv[2]);
    const std::filesystem::path out_dir = argv[3];
    std::filesystem::create_directories(out_dir);

    // The arm, upper arm hanging (upper_arm_angle 0), stimulation defaults of
    // armfit/activation.hpp.
    armfit::Stepper plant(subject, params, 0.0);
    const double th0 = 120 * deg, th1 = 60 * deg;
    const armfit::DesiredTrajectory desired = armfit::minimum_jerk(th0, th1, 1.0, 0.0);
    examples::TrackingController ctl(plant.model(), plant.muscles(), desired, examples::PidGains::triple_pole(15), h,
                                     0.05);

    // Start at rest on the trajectory with the activations that hold it there.
    armfit::StepperState x;
    x.theta = th0;
    x.activation = ctl.holding_activation(0.0);
    plant.set_state(x);
    ctl.reset(x.activation);
    armfit::ZeroOrderHold zoh(ctl.law(), h);

    std::vector<Row> rows;
    double sq = 0;
    const int n = static_cast<int>(std::lround(t_end / h));
    for (int k = 1; k <= n; ++k) {
      const armfit::StepOutput o = plant.step(h, zoh);
      if (!o.sim.ok()) {
        std::fprintf(stderr, "track_minimum_jerk: solver failed at t = %.3f s: %s\n", o.state.t, o.sim.message.c_str());
        return 3;
      }
      const double theta_d = desired(o.state.t).theta;
      sq += (o.state.theta - theta_d) * (o.state.theta - theta_d);
      rows.push_back({o.state.t, theta_d, o.state.theta, o.state.omega, o.command.value[0], o.command.value[1],
                      o.state.activation[0], o.state.activation[1], o.F_CE[0], o.F_CE[1], o.torques.F1,
                      o.torques.F2});
    }
    const double rms_deg = std::sqrt(sq / n) / deg;
    const double hold_error_deg = std::fabs(rows.back().theta - th1) / deg;

    const std::filesystem::path csv_file = out_dir / "track_minimum_jerk.csv";
    armfit::write_file_atomically(csv_file, csv(rows));
    const std::filesystem::path png = out_dir / "track_minimum_jerk.png";
    try {
      armfit::render_png(figure_script(rows, subject.name, rms_deg), png, 1100, 800);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "track_minimum_jerk: warning: no figure: %s\n", e.what());
    }

    std::printf("%s, upper arm hanging: 60 deg minimum-jerk flexion in 1 s, biceps + triceps stimulation at 1 kHz\n",
                subject.name.c_str());
    std::printf("RMS tracking error %.4f deg over %.1f s (bound %.2f deg); at %.1f s %.4f deg from 60 deg; "
                "%ld of %ld commands saturated -> %s\n",
                rms_deg, t_end, rms_bound_deg, t_end, hold_error_deg, ctl.saturated_commands(), zoh.samples(),
                csv_file.string().c_str());
    if (!(rms_deg <= rms_bound_deg) || !(hold_error_deg <= hold_bound_deg)) {
      std::fprintf(stderr, "track_minimum_jerk: tracking failed: RMS %.4f deg (bound %.2f), hold error %.4f deg (bound %.2f)\n",
                   rms_deg, rms_bound_deg, hold_error_deg, hold_bound_deg);
      return 4;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "track_minimum_jerk: %s\n", e.what());
    return 1;
  }
}
