// The recordings figure of one configuration, like the journal's Figs. 6-9: every trial's
// elbow angle after release, the average with its trial-to-trial spread, and the trials left
// out drawn differently and labelled with their reason.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace armfit {

struct TrialCurve {
  std::string label;                 ///< e.g. the file name
  std::vector<double> t, theta;      ///< time after release [s], angle [rad]
  bool used = true;
  std::string reason;                ///< why it was left out (shown in the legend)
};

struct ConfigurationFigure {
  std::string title;
  std::vector<TrialCurve> trials;
  std::vector<double> t, mean, sd;   ///< the average of the used trials [s, rad, rad]
};

/// Draws the figure to `png` (angles in degrees). Throws std::runtime_error if gnuplot fails.
void plot_configuration(const ConfigurationFigure& fig, const std::filesystem::path& png);

}  // namespace armfit
