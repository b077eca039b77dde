// armfit_cli simulate: one free-fall experiment from a parameters file, as CSV.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "armfit/model.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "io/yaml_document.hpp"
#include "report/trajectory_csv.hpp"
#include "simulate/simulator.hpp"

namespace armfit_cli {

void add_simulate_options(CLI::App& app, SimulateCommandOptions& o) {
  app.add_option("--subject", o.subject, "Subject file (YAML, e.g. data/P1.yaml)")->required();
  app.add_option("--model", o.model,
                 "two-muscle: the journal's model (default); nine-muscle: the nine-muscle model of Wojnicz & "
                 "Wittbrodt, Part II")
      ->check(CLI::IsMember({"two-muscle", "nine-muscle"}));
  app.add_option("--params", o.params,
                 "Passive parameters file (YAML, e.g. data/P1.table3.yaml); required for the two-muscle model; "
                 "nine-muscle: a fit's params.yaml (default: the muscle data file's defaults)");
  o.experiment_option = app.add_option("--experiment", o.experiment,
                                       "1: upper arm vertical, 2: horizontal (flexion), 3: leaned 45 deg "
                                       "(required, except with --model nine-muscle --phi)");
  app.add_option("--load", o.load, "Hand load [kg], 0-10")->default_val(0.0);
  app.add_option("--out", o.out,
                 "Output file: CSV, or an OpenSim storage when it ends in .sto or .mot (time, the elbow angle as "
                 "--coordinate, the other columns after it)")
      ->required();
  app.add_option("--coordinate", o.coordinate,
                 "STO output: the name of the elbow coordinate in the OpenSim model that is to show the motion")
      ->default_val("elbow_flex");
  app.add_option("--theta0", o.theta0,
                 "Initial elbow angle [rad], 0-pi (pi: straight arm; default: 90 deg for "
                 "experiment 1, theta_lim1 for 2, 45 deg for 3)");
  app.add_option("--duration", o.duration, "Simulated time after release [s]")->default_val(2.0);
  app.add_option("--rate", o.rate, "Output sample rate [Hz]")->default_val(200.0);
  app.add_option("--sign", o.sign,
                 "Muscle torque sign: consistent (virtual work, default) or as_printed "
                 "(eqs. 2, 10, 11 as printed); overrides the subject file");
  app.add_option("--muscle-data", o.muscle_data,
                 "--model nine-muscle: the muscle data file (default: the shipped data/elbow-nine-muscles.yaml)");
  app.add_option("--phi", o.phi,
                 "--model nine-muscle: upper-arm posture angle [rad] instead of --experiment (0 hanging as "
                 "experiment 1, pi/2 horizontal as 2, pi/4 as 3)");
  app.add_option("--beta", o.beta,
                 "--model nine-muscle: abduction of the upper arm out of the plane of motion [rad] (default 0)")
      ->default_val(0.0);
}

namespace {

// An elbow angle [rad] lies in [0, pi] (pi: the straight arm). A number above pi but not
// above 180 is most likely degrees typed by habit: the message gives it in radians.
void check_theta0(double theta0) {
  if (!std::isfinite(theta0)) throw armfit::InputError("--theta0", 0, "", "initial angle must be finite");
  if (theta0 >= 0 && theta0 <= M_PI) return;
  std::string reason = fmt::format("{:g} is not a plausible elbow angle (in rad, within [0, pi] = [0, {:.4f}]; pi "
                                   "is the straight arm)",
                                   theta0, M_PI);
  if (theta0 > M_PI && theta0 <= 180)
    reason += fmt::format("; if {:g} is in degrees, give --theta0 {:.4f}", theta0, theta0 * M_PI / 180);
  throw armfit::InputError("--theta0", 0, "", reason);
}

// A nine-muscle parameters file (fit --model nine-muscle's params.yaml) given to the
// two-muscle model: say which model it is for, not that its keys are unknown.
void refuse_nine_muscle_params(const std::string& file) {
  YAML::Node root;
  try {
    root = armfit::read_yaml_map_file(file);
  } catch (const armfit::InputError&) {
    return;  // load_model_params reports it
  }
  const YAML::Node model = root["model"];
  if (model.IsDefined() && model.IsScalar() && model.Scalar() == "nine-muscle")
    throw armfit::InputError(file, armfit::line_of(model), "model",
                             "a nine-muscle parameters file: give --model nine-muscle to simulate it");
}

}  // namespace

void check_simulate_options(const SimulateCommandOptions& o) {
  if (!(o.load >= 0) || !std::isfinite(o.load))
    throw armfit::InputError("--load", 0, "", "hand load must be a finite number of kg >= 0");
  if (o.load > armfit::max_hand_load_kg)  // the limit of the subject files' loads too
    throw armfit::InputError("--load", 0, "",
                             fmt::format("{:g} is not a plausible value (a hand load in kg, at most {:g}; g or lb "
                                         "instead of kg?)",
                                         o.load, armfit::max_hand_load_kg));
  if (o.theta0) check_theta0(*o.theta0);
  if (!(o.duration > 0) || !std::isfinite(o.duration))
    throw armfit::InputError("--duration", 0, "", "duration must be a positive number of seconds");
  if (!(o.rate > 0) || !std::isfinite(o.rate))
    throw armfit::InputError("--rate", 0, "", "rate must be a positive number of Hz");
  if (o.duration * o.rate > 1e7)
    throw armfit::InputError("--duration", 0, "",
                             fmt::format("{:g} s at {:g} Hz is {:.3g} samples; at most 1e7 are written", o.duration,
                                         o.rate, o.duration * o.rate));
}

int run_simulate_command(const SimulateCommandOptions& o) {
  if (o.model == "nine-muscle") return run_nine_muscle_simulate_command(o);
  if (!o.muscle_data.empty() || o.phi || o.beta != 0)
    throw UsageError("--muscle-data, --phi and --beta: only for --model nine-muscle");
  if (o.params.empty()) throw UsageError("--params is required (the two-muscle model's parameters file)");
  if (o.experiment_option && o.experiment_option->count() == 0) throw UsageError("--experiment is required");
  const auto experiment = armfit::experiment_from_number(o.experiment);
  if (!experiment)
    throw armfit::InputError("--experiment", 0, "",
                             fmt::format("unknown experiment {} (expected 1, 2 or 3)", o.experiment));
  check_simulate_options(o);

  armfit::LoadedSubject loaded = armfit::load_subject(o.subject);
  for (const auto& w : loaded.warnings) fmt::print(stderr, "warning: {}\n", w);
  if (!o.sign.empty()) {
    try {
      loaded.subject.sign = armfit::parse_muscle_torque_sign(o.sign);
    } catch (const std::invalid_argument& e) {
      throw armfit::InputError("--sign", 0, "", e.what());
    }
  }
  refuse_nine_muscle_params(o.params);
  const armfit::ModelParams params = armfit::load_model_params(o.params);  // a final model's terms too
  const armfit::ArmModel<double> model =
      armfit::make_model(loaded.subject, params.passive, *experiment, o.load, params.effects);
  const double theta0 =
      o.theta0.value_or(armfit::nominal_theta0(*experiment, loaded.subject.limits.theta_lim1));

  armfit::Simulator sim;
  armfit::Trajectory traj;
  const armfit::SimResult r = sim.simulate(model, theta0, armfit::uniform_grid(o.duration, o.rate), traj);
  if (!r.ok()) {
    throw SimulationFailed(fmt::format("simulation failed ({}): {}", armfit::to_string(r.status), r.message));
  }
  const std::string ext = std::filesystem::path(o.out).extension().string();
  const bool sto = ext == ".sto" || ext == ".mot";
  if (sto && (o.coordinate.empty() || o.coordinate.find_first_of(" \t\r\n") != std::string::npos))
    throw armfit::InputError("--coordinate", 0, "", "a coordinate name is one word without spaces");
  write_output("--out", [&] {
    armfit::write_file_atomically(o.out, sto ? armfit::format_simulation_sto(model, traj, o.coordinate)
                                             : armfit::format_simulation_csv(model, traj));
  });
  fmt::print("{}: experiment {}, {} kg, J = {:.4g} kg m^2, theta0 = {:.4f} rad, {} samples, "
             "{} steps, {} switching events -> {}\n",
             loaded.subject.name, o.experiment, o.load, model.J, theta0, traj.t.size(), r.steps,
             r.events, o.out);
  return exit_ok;
}

}  // namespace armfit_cli
