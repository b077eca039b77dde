// Figures of the nine-muscle model (Wojnicz & Wittbrodt, Part II), drawn through gnuplot
// (render_png) from plain data:
//  - plot_moment_arms: each muscle's moment arm r_i = -dl_i/dalpha against the flexion angle;
//  - plot_tendon_forces: the tendon forces f0_i of one free fall, with its elbow angle;
//  - plot_moment_deviations: Delta M(t) (eq. 11) of the recordings under the fitted passive
//    model, one panel per configuration.
// The fitted model against the measured averages is plot_fit (report/fit_figures.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace armfit {

struct MomentArmFigure {
  std::string title;
  std::vector<double> alpha_deg;           ///< flexion angles [deg], increasing, not empty
  std::vector<std::string> names;          ///< one per muscle
  std::vector<std::vector<double>> r_mm;   ///< r_mm[i][k]: muscle i at alpha_deg[k] [mm] (flexor > 0)
  std::vector<bool> flexor;                ///< per muscle: drawn solid (flexor) or dashed (extensor)
  double data_lo_deg = 0, data_hi_deg = 130;  ///< the data's angle range; outside it the curves are grey
};

/// Draws the moment arms [mm] against alpha [deg]: one colour per muscle, flexors solid,
/// extensors dashed; outside [data_lo_deg, data_hi_deg] the curves are grey on a grey band.
/// Throws std::invalid_argument for inconsistent sizes, std::runtime_error if gnuplot fails.
void plot_moment_arms(const MomentArmFigure& fig, const std::filesystem::path& png);

struct TendonForceFigure {
  std::string title;
  std::vector<double> t;                    ///< time after release [s], not empty
  std::vector<std::string> names;           ///< one per muscle
  std::vector<std::vector<double>> force_N; ///< force_N[i][k]: tendon force of muscle i at t[k] [N]
  std::vector<bool> flexor;                 ///< per muscle: solid (flexor) or dashed (extensor)
  std::vector<double> theta_deg;            ///< elbow angle (journal theta) at t[k] [deg]
};

/// Two panels: the tendon forces [N] over time, and the elbow angle [deg] below.
void plot_tendon_forces(const TendonForceFigure& fig, const std::filesystem::path& png);

struct MomentDeviationPanel {
  int experiment = 0;
  double load_kg = 0;
  bool held_out = false;
  std::vector<double> t;          ///< [s]
  std::vector<double> measured;   ///< Delta M of the measured mean [N m], as long as t
  std::vector<double> simulated;  ///< Delta M of the fitted model's own trajectory [N m] (a check: ~0), or empty
};

/// One panel per configuration (rows = experiments, columns = loads): Delta M(t) [N m] of the
/// measured mean and of the simulated trajectory.
void plot_moment_deviations(const std::string& title, const std::vector<MomentDeviationPanel>& panels,
                            const std::filesystem::path& png);

}  // namespace armfit
