#include "nine_muscle/nine_trajectory.hpp"

#include <fmt/format.h>

#include <cmath>

#include "recordings/opensim_storage.hpp"

namespace armfit::nine_muscle {

std::vector<std::string> nine_simulation_columns(const NineMuscleModel& m) {
  std::vector<std::string> c{"t", "theta", "omega", "alpha_flexion"};
  for (const MuscleSpec& mu : m.muscles) c.push_back("F_" + mu.name);
  for (const char* n : {"tau_muscles", "tau_insertion", "tau_gravity", "tau_ligament", "tau_ligament_damping",
                        "tau_damping"}) c.push_back(n);
  return c;
}

std::vector<std::vector<double>> nine_simulation_values(const NineMuscleModel& m, const std::vector<double>& l0,
                                                        const SimulationResult& r) {
  const std::size_t n = m.muscles.size();
  std::vector<std::vector<double>> c(4 + n + 6);
  std::vector<double> dy(static_cast<std::size_t>(m.state_size()));
  std::vector<char> taut(n, 0);
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    const std::vector<double>& y = r.y[k];
    for (std::size_t i = 0; i < n; ++i) taut[i] = k < r.taut.size() && i < r.taut[k].size() ? r.taut[k][i] : 0;
    const Torques<double> tq = rhs(m, l0.data(), taut.data(), y.data(), Inputs<double>{}, dy.data());
    const double t = k < r.t.size() ? r.t[k] : std::nan("");
    const double row0[4] = {t, M_PI - y[0], -y[1], y[0]};
    for (int j = 0; j < 4; ++j) c[static_cast<std::size_t>(j)].push_back(row0[j]);
    for (std::size_t i = 0; i < n; ++i) {
      const PathState<double> ps = path_state(m.muscles[i].path, m.k, y[0]);
      const double f0 = tendon_force(m.muscles[i].chain, y.data() + 2 + chain_states * i, ps.l - l0[i], ps.dl * y[1]);
      c[4 + i].push_back(taut[i] ? f0 : 0.0);
    }
    const double torques[6] = {tq.muscles, tq.insertion, tq.gravity, tq.ligament, tq.ligament_damping, tq.damping};
    for (std::size_t j = 0; j < 6; ++j) c[4 + n + j].push_back(torques[j]);
  }
  return c;
}

std::string format_nine_simulation_csv(const NineMuscleModel& m, const std::vector<double>& l0,
                                       const SimulationResult& r) {
  const auto names = nine_simulation_columns(m);
  const auto c = nine_simulation_values(m, l0, r);
  std::string out = fmt::format("{}\n", fmt::join(names, ","));
  const std::size_t rows = c.empty() ? 0 : c[0].size();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < c.size(); ++k) out += fmt::format(k == 0 ? "{}" : ",{}", c[k][i]);
    out += '\n';
  }
  return out;
}

std::string format_nine_simulation_sto(const NineMuscleModel& m, const std::vector<double>& l0,
                                       const SimulationResult& r, const std::string& coordinate) {
  std::vector<std::string> labels = nine_simulation_columns(m);
  labels[0] = "time";
  labels[1] = coordinate;
  const auto c = nine_simulation_values(m, l0, r);
  std::vector<std::vector<double>> columns(c.size());
  const std::size_t rows = c.empty() ? 0 : c[0].size();
  for (std::size_t i = 0; i < rows; ++i) {
    bool finite = true;
    for (const auto& col : c) finite = finite && std::isfinite(col[i]);
    if (!finite || (!columns[0].empty() && !(c[0][i] > columns[0].back()))) continue;
    for (std::size_t k = 0; k < c.size(); ++k) columns[k].push_back(c[k][i]);
  }
  return format_storage(labels, columns, "armfit nine-muscle simulation", false);
}

}  // namespace armfit::nine_muscle
