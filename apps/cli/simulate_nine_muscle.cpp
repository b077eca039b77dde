// armfit_cli simulate --model nine-muscle: one free fall of the nine-muscle model
// (Wojnicz & Wittbrodt, Part II) for an experiment and load, or an upper-arm posture phi and
// abduction beta, as CSV or OpenSim storage.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "armfit/model.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "nine_muscle/muscle_data.hpp"
#include "nine_muscle/muscle_set.hpp"
#include "nine_muscle/nine_params_file.hpp"
#include "nine_muscle/nine_trajectory.hpp"
#include "nine_muscle/simulator.hpp"
#include "simulate/simulator.hpp"

namespace armfit_cli {

int run_nine_muscle_simulate_command(const SimulateCommandOptions& o) {
  namespace nm = armfit::nine_muscle;
  const bool by_experiment = o.experiment_option && o.experiment_option->count() > 0;
  if (by_experiment && o.phi) throw UsageError("give --experiment or --phi, not both");
  if (!by_experiment && !o.phi) throw UsageError("--experiment or --phi is required");
  if (!o.sign.empty()) throw UsageError("--sign: only for --model two-muscle (the nine-muscle model has no such choice)");
  armfit::Experiment experiment = armfit::Experiment::flexion_horizontal;
  if (by_experiment) {
    const auto e = armfit::experiment_from_number(o.experiment);
    if (!e)
      throw armfit::InputError("--experiment", 0, "",
                               fmt::format("unknown experiment {} (expected 1, 2 or 3)", o.experiment));
    experiment = *e;
  }
  if (o.phi && (!std::isfinite(*o.phi) || std::fabs(*o.phi) > M_PI))
    throw armfit::InputError("--phi", 0, "", fmt::format("{:g} is not a posture angle in rad within [-pi, pi]", *o.phi));
  if (!std::isfinite(o.beta) || std::fabs(o.beta) > M_PI / 2)
    throw armfit::InputError("--beta", 0, "", fmt::format("{:g} is not an abduction in rad within [-pi/2, pi/2]", o.beta));
  check_simulate_options(o);

  armfit::LoadedSubject loaded = armfit::load_subject(o.subject);
  for (const auto& w : loaded.warnings) fmt::print(stderr, "warning: {}\n", w);
  const nm::MuscleData data = nm::read_muscle_data(o.muscle_data.empty() ? nm::default_muscle_data_path() : o.muscle_data);
  const nm::NinePassiveParams params = o.params.empty() ? nm::NinePassiveParams{} : nm::load_nine_params(o.params, data);
  nm::NineMuscleModel model = nm::make_nine_muscle_model(data, loaded.subject, experiment, o.load, params, o.beta);
  if (o.phi) model.gravity = nm::gravity_in_humerus_frame(*o.phi, o.beta, loaded.subject.gravity);
  const double theta0 =
      o.theta0.value_or(by_experiment ? armfit::nominal_theta0(experiment, loaded.subject.limits.theta_lim1) : M_PI / 2);

  const nm::Start start = nm::relaxed_start(model, M_PI - theta0);
  nm::SimulationResult r;
  try {
    r = nm::simulate(model, start, armfit::uniform_grid(o.duration, o.rate));
  } catch (const nm::SimulationError& e) {
    throw SimulationFailed(fmt::format("simulation failed: {}", e.what()));
  }
  const std::string ext = std::filesystem::path(o.out).extension().string();
  const bool sto = ext == ".sto" || ext == ".mot";
  if (sto && (o.coordinate.empty() || o.coordinate.find_first_of(" \t\r\n") != std::string::npos))
    throw armfit::InputError("--coordinate", 0, "", "a coordinate name is one word without spaces");
  write_output("--out", [&] {
    armfit::write_file_atomically(o.out, sto ? nm::format_nine_simulation_sto(model, start.l0, r, o.coordinate)
                                             : nm::format_nine_simulation_csv(model, start.l0, r));
  });
  const std::string posture =
      by_experiment ? fmt::format("experiment {}", o.experiment) : fmt::format("phi = {:.4f} rad", *o.phi);
  fmt::print("{}: nine-muscle model, {}, beta = {:g} rad, {} kg, J = {:.4g} kg m^2, theta0 = {:.4f} rad, {} samples, "
             "{} steps, {} slack/taut switches -> {}\n",
             loaded.subject.name, posture, o.beta, o.load, model.J_y, theta0, r.t.size(), r.steps, r.switches, o.out);
  return exit_ok;
}

}  // namespace armfit_cli
