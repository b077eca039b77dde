// Free fall of a fitted subject: loads a subject file and a parameters file (e.g. the
// params.yaml a fit wrote), releases the forearm in each of the three experiments with no
// hand load, and writes each trajectory (t, theta, omega, muscle forces, torque terms) as CSV.
//
//   free_fall data/P1.yaml data/P1.table3.yaml out_dir
//
// It prints where each fall settles, which a controller designer compares with the
// recordings before trusting the model.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>

#include <armfit/armfit.hpp>
#include <armfit/engine/io/subject_file.hpp>
#include <armfit/engine/report/trajectory_csv.hpp>
#include <armfit/engine/simulate/simulator.hpp>
#include <armfit/version.hpp>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: free_fall SUBJECT.yaml PARAMS.yaml OUT_DIR\n");
    return 2;
  }
  try {
    const armfit::LoadedSubject loaded = armfit::load_subject(argv[1]);
    const armfit::PassiveParams<double> params = armfit::load_params(argv[2]);
    const std::filesystem::path out_dir = argv[3];
    std::filesystem::create_directories(out_dir);
    std::printf("armfit %s: free fall of %s\n", armfit::version_string, loaded.subject.name.c_str());

    armfit::Simulator sim;
    for (const armfit::Experiment e : {armfit::Experiment::extension_vertical, armfit::Experiment::flexion_horizontal,
                                       armfit::Experiment::extension_leaned}) {
      const armfit::ArmModel<double> model = armfit::make_model(loaded.subject, params, e, 0.0);
      const double theta0 = armfit::nominal_theta0(e, loaded.subject.limits.theta_lim1);
      armfit::Trajectory traj;
      const armfit::SimResult r = sim.simulate(model, theta0, armfit::uniform_grid(2.0, 200), traj);
      if (!r.ok()) {
        std::fprintf(stderr, "free_fall: experiment %d: %s: %s\n", armfit::number(e),
                     armfit::to_string(r.status), r.message.c_str());
        return 3;
      }
      const std::filesystem::path csv = out_dir / ("free_fall_exp" + std::to_string(armfit::number(e)) + ".csv");
      std::ofstream(csv) << armfit::format_simulation_csv(model, traj);
      std::printf("  experiment %d: released at %.3f rad, at 2 s %.3f rad (%.1f deg), %ld steps, %ld events -> %s\n",
                  armfit::number(e), theta0, traj.theta.back(), traj.theta.back() * 180 / M_PI, r.steps,
                  r.events, csv.string().c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "free_fall: %s\n", e.what());
    return 1;
  }
}
