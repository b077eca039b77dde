#include "report/trial_figures.hpp"

#include <fmt/format.h>

#include <cmath>

#include "report/gnuplot.hpp"

namespace armfit {

namespace {
// The legend names a left-out trial's reason by its head ("not relaxed", "missing samples of
// ElbIn in frames 812-815"); the whole reason is in recordings.json.
std::string short_reason(const std::string& reason) {
  std::string head = reason.substr(0, reason.find(':'));
  if (head.size() > 90) head = head.substr(0, 87) + "...";
  return head;
}

std::vector<double> degrees(const std::vector<double>& rad) {
  std::vector<double> d(rad.size());
  for (std::size_t i = 0; i < rad.size(); ++i) d[i] = rad[i] * 180.0 / M_PI;
  return d;
}
}  // namespace

void plot_configuration(const ConfigurationFigure& fig, const std::filesystem::path& png) {
  std::string script;
  std::vector<double> lo(fig.mean.size()), hi(fig.mean.size());
  for (std::size_t i = 0; i < fig.mean.size(); ++i) {
    lo[i] = fig.mean[i] - fig.sd[i];
    hi[i] = fig.mean[i] + fig.sd[i];
  }
  script += gnuplot_datablock("avg", {fig.t, degrees(fig.mean), degrees(lo), degrees(hi)});
  for (std::size_t k = 0; k < fig.trials.size(); ++k)
    script += gnuplot_datablock(fmt::format("tr{}", k), {fig.trials[k].t, degrees(fig.trials[k].theta)});
  script += "set title " + gnuplot_quote(fig.title) + " noenhanced\n";
  script +=
      "set xlabel 'time after release [s]'\nset ylabel 'elbow angle [deg]'\n"
      "set grid\nset key below left vertical maxrows 4 noenhanced font ',9'\n"
      "set style fill transparent solid 0.25 noborder\n";
  std::string plot = "plot $avg using 1:3:4 with filledcurves lc rgb '#e6a000' title 'mean +- 1 SD'";
  bool first_used = true;
  for (std::size_t k = 0; k < fig.trials.size(); ++k) {
    const TrialCurve& tr = fig.trials[k];
    if (tr.used) {
      plot += fmt::format(", $tr{} using 1:2 with lines lw 1 lc rgb '#3b6fb6' title {}", k,
                          gnuplot_quote(first_used ? "used trials" : ""));
      first_used = false;
    } else {
      plot += fmt::format(", $tr{} using 1:2 with lines lw 2 dt 2 lc rgb '#c0392b' title {}", k,
                          gnuplot_quote(tr.label + ": " + short_reason(tr.reason)));
    }
  }
  plot += ", $avg using 1:2 with lines lw 2.5 lc rgb 'black' title 'mean of used trials'\n";
  render_png(script + plot, png, 1200, 650);
}

}  // namespace armfit
