// Figures of a fit, drawn through gnuplot (render_png):
//  - plot_fit: measured against simulated elbow-angle trajectories, one panel per
//    configuration, laid out like the journal's Figs. 6-9 (rows = experiments, columns = hand
//    loads);
//  - plot_mae_surfaces: the MAE over pairs of parameters around the optimum (journal sec. 7.4),
//    one heat map per pair.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace armfit {

/// One configuration (experiment, hand load) of plot_fit. Angles in rad (drawn in degrees),
/// time after release in s.
struct FitPanel {
  int experiment = 0;                 ///< 1, 2 or 3
  double load_kg = 0.0;               ///< hand load [kg]
  std::vector<double> t;              ///< time after release [s]; must not be empty
  std::vector<double> mean, sd;       ///< measured mean and its +-1 SD [rad]; as long as t
  std::vector<double> simulated;      ///< simulated angle [rad]; as long as t, or empty (none)
  std::vector<double> simulated_alt;  ///< second simulated curve [rad]; as long as t, or empty
  double mae = 0.0;                   ///< MAE of `simulated` [rad] (NaN: shown as "n/a")
  double mae_alt = 0.0;               ///< MAE of `simulated_alt` [rad]; shown only with the curve
  bool held_out = false;              ///< true: not used in the fit (panel greyed, "(held out)")
};

struct FitFigure {
  std::string title;                          ///< figure title
  std::string label = "simulated";            ///< legend label of `simulated`
  std::string label_alt = "simulated (alt)";  ///< legend label of `simulated_alt`
  std::vector<FitPanel> panels;
};

/// Draws `fig` to `png`. Layout: when every (experiment, load) is unique, rows are the
/// experiments and columns the loads present (sorted), a missing configuration leaving its
/// panel empty; otherwise the panels in the given order, three to a row. Panels of one row of
/// experiments share the y range, all panels the time range. Each panel is titled
/// "exp 2, 1 kg: MAE 0.0123 rad (fitted)" or "... (held out)"; held-out panels have a grey
/// background and title. One legend below the panels.
/// Throws std::invalid_argument (naming the panel) for no panels, an empty t or vectors of
/// different lengths; std::runtime_error if gnuplot fails.
void plot_fit(const FitFigure& fig, const std::filesystem::path& png);

/// The MAE over a grid of two parameters, the others held at the optimum.
struct MaeSurface {
  std::string x_name, y_name;               ///< axis labels: parameter name and unit, "k_m1 [N/m]"
  std::vector<double> xs, ys;               ///< grid values, each strictly increasing, not empty
  std::vector<std::vector<double>> values;  ///< values[iy][ix] = MAE [rad] at (xs[ix], ys[iy]);
                                            ///< NaN = the simulation failed
  double x_opt = 0.0, y_opt = 0.0;          ///< the optimum (marked with a point)
  double mae_opt = 0.0;                     ///< the MAE there [rad]
};

/// Draws one heat map per surface in a grid of panels (about 4:3, e.g. 6 x 4 for 21 pairs),
/// every sample a cell (the cell edges halfway between grid values; a geometric grid spanning
/// more than a decade is drawn on a log axis). All panels share one colour scale (log when
/// the values span a factor 3 or more, else linear) and one colour bar "MAE [rad]", so the
/// steepness of the pairs can be compared; failed (NaN) cells are grey. The optimum is a
/// white point with a black rim.
/// Throws std::invalid_argument (naming the pair) for no surfaces, an empty or non-increasing
/// grid or a values grid of the wrong shape; std::runtime_error if gnuplot fails.
void plot_mae_surfaces(const std::string& title, const std::vector<MaeSurface>& surfaces,
                       const std::filesystem::path& png);

}  // namespace armfit
