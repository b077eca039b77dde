// An outside program linking armfit::engine: loads a subject, simulates experiment 2 and
// checks the forearm falls from the extension limit towards the hanging position.
#include <cstdio>

#include <armfit/engine/io/subject_file.hpp>
#include <armfit/engine/simulate/simulator.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const armfit::LoadedSubject s = armfit::load_subject(argv[1]);
  const armfit::PassiveParams<double> p{0.221, 207, 0.0395, 126, 1.99, 0.0361, 0.006};
  const auto model = armfit::make_model(s.subject, p, armfit::Experiment::flexion_horizontal, 1.0);
  armfit::Simulator sim;
  armfit::Trajectory traj;
  const auto r = sim.simulate(model, s.subject.limits.theta_lim1, armfit::uniform_grid(0.5, 200), traj);
  std::printf("consumer: %s, theta(0.5 s) = %.4f rad, %ld steps\n", armfit::to_string(r.status),
              traj.theta.back(), r.steps);
  return r.ok() && traj.theta.back() < s.subject.limits.theta_lim1 - 0.5 ? 0 : 1;
}
