#include "report/nine_muscle_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include "report/gnuplot.hpp"

namespace armfit {

namespace {

// Nine distinguishable colours (ColorBrewer Set1 and Dark2).
constexpr const char* kMuscleColours[] = {"#e41a1c", "#377eb8", "#4daf4a", "#984ea3", "#ff7f00",
                                          "#a65628", "#f781bf", "#1b9e77", "#666666"};
constexpr const char* kOutsideColour = "#b4b4b4";
constexpr const char* kOutsideBand = "#ececec";
constexpr const char* kMeasuredColour = "#2166ac";
constexpr const char* kHeldOutBackground = "#e4e4e4";

std::string colour(std::size_t i) { return kMuscleColours[i % std::size(kMuscleColours)]; }

std::string dash(bool flexor) { return flexor ? "dt 1" : "dt (8,4)"; }

void check_rows(const std::vector<std::vector<double>>& rows, std::size_t n, std::size_t len, const char* what) {
  if (rows.size() != n) throw std::invalid_argument(fmt::format("{}: {} rows for {} muscles", what, rows.size(), n));
  for (const auto& r : rows)
    if (r.size() != len) throw std::invalid_argument(fmt::format("{}: a row of {} samples, expected {}", what, r.size(), len));
}

}  // namespace

void plot_moment_arms(const MomentArmFigure& fig, const std::filesystem::path& png) {
  const std::size_t n = fig.names.size(), len = fig.alpha_deg.size();
  if (n == 0 || len == 0) throw std::invalid_argument("plot_moment_arms: no muscle or no angle");
  check_rows(fig.r_mm, n, len, "plot_moment_arms");
  if (fig.flexor.size() != n) throw std::invalid_argument("plot_moment_arms: flexor mask of the wrong size");
  std::string script;
  double lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // inside the data's range in colour, outside in grey (the border sample in both, so the line is whole)
    std::vector<double> in(len, std::nan("")), out(len, std::nan(""));
    for (std::size_t k = 0; k < len; ++k) {
      const double a = fig.alpha_deg[k], r = fig.r_mm[i][k];
      const bool inside = a >= fig.data_lo_deg - 1e-9 && a <= fig.data_hi_deg + 1e-9;
      const bool border = std::fabs(a - fig.data_lo_deg) < 1e-9 || std::fabs(a - fig.data_hi_deg) < 1e-9;
      if (inside) in[k] = r;
      if (!inside || border) out[k] = r;
      if (std::isfinite(r)) lo = std::min(lo, r), hi = std::max(hi, r);
    }
    script += gnuplot_datablock(fmt::format("m{}", i), {fig.alpha_deg, in, out});
  }
  const double a_lo = fig.alpha_deg.front(), a_hi = fig.alpha_deg.back();
  const double pad = 0.06 * (hi - lo + 1);
  script += fmt::format("set xrange [{:g}:{:g}]\nset yrange [{:g}:{:g}]\n", a_lo, a_hi, lo - pad, hi + pad);
  script += "set title " + gnuplot_quote(fig.title) + " noenhanced font ',14'\n";
  script +=
      "set xlabel 'flexion angle alpha [deg] (0 = full extension; journal theta = 180 deg - alpha)' font ',12'\n"
      "set ylabel 'moment arm r = -dl/dalpha [mm] (> 0 flexes)' font ',12'\n"
      "set grid back lc rgb '#e2e2e2'\nset tics out nomirror font ',11'\nset border 3\n"
      "set key outside right top vertical noenhanced font ',11' spacing 1.3\n"
      "set xtics 15\n";
  int obj = 1;
  if (fig.data_hi_deg < a_hi)
    script += fmt::format("set object {} rectangle from {:g},graph 0 to {:g},graph 1 behind fc rgb '{}' fs solid 1.0 "
                          "noborder\n",
                          obj++, fig.data_hi_deg, a_hi, kOutsideBand);
  if (fig.data_lo_deg > a_lo)
    script += fmt::format("set object {} rectangle from {:g},graph 0 to {:g},graph 1 behind fc rgb '{}' fs solid 1.0 "
                          "noborder\n",
                          obj++, a_lo, fig.data_lo_deg, kOutsideBand);
  if (fig.data_hi_deg < a_hi)
    script += fmt::format("set label 1 \"outside the data\\n(> {:g} deg)\" at {:g},graph 0.07 center font ',10' tc rgb "
                          "'#707070'\n",
                          fig.data_hi_deg, 0.5 * (fig.data_hi_deg + a_hi));
  script += "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#808080' lw 1 back\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < n; ++i) {
    // A curve that coincides with an earlier one (muscles sharing the segment that crosses the
    // joint) says so, since it is drawn over it.
    std::string same;
    for (std::size_t j = 0; j < i && same.empty(); ++j) {
      double diff = 0;
      for (std::size_t k = 0; k < len; ++k) diff = std::max(diff, std::fabs(fig.r_mm[i][k] - fig.r_mm[j][k]));
      if (diff < 0.05) same = ", on " + fig.names[j];
    }
    const std::string name = fig.names[i] + (fig.flexor[i] ? " (flexor" : " (extensor") + same + ")";
    plot += fmt::format("$m{0} using 1:2 with lines lw 2.2 {1} lc rgb '{2}' title {3}, "
                        "$m{0} using 1:3 with lines lw 2.2 {1} lc rgb '{4}' notitle{5}",
                        i, dash(fig.flexor[i]), colour(i), gnuplot_quote(name), kOutsideColour, i + 1 < n ? ", " : "\n");
  }
  render_png(script + plot, png, 1200, 700);
}

void plot_tendon_forces(const TendonForceFigure& fig, const std::filesystem::path& png) {
  const std::size_t n = fig.names.size(), len = fig.t.size();
  if (n == 0 || len == 0) throw std::invalid_argument("plot_tendon_forces: no muscle or no sample");
  check_rows(fig.force_N, n, len, "plot_tendon_forces");
  if (fig.flexor.size() != n || fig.theta_deg.size() != len)
    throw std::invalid_argument("plot_tendon_forces: flexor mask or angle of the wrong size");
  std::string script;
  for (std::size_t i = 0; i < n; ++i) script += gnuplot_datablock(fmt::format("f{}", i), {fig.t, fig.force_N[i]});
  script += gnuplot_datablock("th", {fig.t, fig.theta_deg});
  script += fmt::format("set xrange [{:g}:{:g}]\n", fig.t.front(), fig.t.back());
  script +=
      "set grid back lc rgb '#e2e2e2'\nset tics out nomirror font ',11'\nset border 3\n"
      "set multiplot\n"
      "set lmargin at screen 0.08\nset rmargin at screen 0.80\n"
      "set tmargin at screen 0.90\nset bmargin at screen 0.40\n";
  script += "set label 1 " + gnuplot_quote(fig.title) + " at screen 0.44,0.96 center font ',14' noenhanced\n";
  script +=
      "set ylabel 'tendon force f0 [N]' font ',12'\nset format x ''\n"
      "set key at screen 0.99,0.90 top right vertical noenhanced font ',11' spacing 1.3\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < n; ++i) {
    bool slack = true;
    for (double f : fig.force_N[i]) slack = slack && !(f != 0);
    const std::string name =
        fig.names[i] + (fig.flexor[i] ? " (flexor" : " (extensor") + (slack ? ", slack throughout)" : ")");
    plot += fmt::format("$f{} using 1:2 with lines lw 2 {} lc rgb '{}' title {}{}", i, dash(fig.flexor[i]), colour(i),
                        gnuplot_quote(name), i + 1 < n ? ", " : "\n");
  }
  script += plot;
  script +=
      "unset label 1\nunset key\nset format x '%g'\n"
      "set tmargin at screen 0.36\nset bmargin at screen 0.09\n"
      "set xlabel 'time after release [s]' font ',12'\nset ylabel 'elbow angle theta [deg]' font ',12'\n";
  script += fmt::format("plot $th using 1:2 with lines lw 2.5 lc rgb '{}' notitle\nunset multiplot\n", kMeasuredColour);
  render_png(script, png, 1200, 800);
}

void plot_moment_deviations(const std::string& title, const std::vector<MomentDeviationPanel>& panels,
                            const std::filesystem::path& png) {
  if (panels.empty()) throw std::invalid_argument("plot_moment_deviations: no panels for " + png.string());
  std::set<int> experiments;
  std::set<double> loads;
  std::map<int, std::pair<double, double>> range;  // per experiment (a row shares it)
  double t_hi = 0;
  std::string script;
  bool any_sim = false;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const MomentDeviationPanel& p = panels[k];
    if (p.measured.size() != p.t.size() || (!p.simulated.empty() && p.simulated.size() != p.t.size()))
      throw std::invalid_argument(fmt::format("plot_moment_deviations: panel {} has columns of different lengths", k));
    experiments.insert(p.experiment);
    loads.insert(p.load_kg);
    any_sim = any_sim || !p.simulated.empty();
    auto& [lo, hi] = range.try_emplace(p.experiment, HUGE_VAL, -HUGE_VAL).first->second;
    for (const auto* v : {&p.measured, &p.simulated})
      for (double x : *v)
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    if (!p.t.empty()) t_hi = std::max(t_hi, p.t.back());
    std::vector<double> sim = p.simulated;
    if (sim.empty()) sim.assign(p.t.size(), std::nan(""));
    script += gnuplot_datablock(fmt::format("d{}", k), {p.t, p.measured, sim});
  }
  for (auto& [e, r] : range) {
    if (!(r.second >= r.first)) r = {-1, 1};
    if (!(r.second > r.first)) r.first -= 1, r.second += 1;
    const double pad = 0.05 * (r.second - r.first);
    r.first -= pad, r.second += pad;
  }
  const int rows = static_cast<int>(experiments.size()), cols = static_cast<int>(loads.size());
  const int width = std::max(1000, 80 + 420 * cols), height = 140 + 300 * rows;
  const double left = 75.0 / width, right = 1.0 - 20.0 / width, top = 1.0 - 75.0 / height,
               bottom = 70.0 / height;
  const double cw = (right - left) / cols, ch = (top - bottom) / rows;
  script += fmt::format("set xrange [0:{:g}]\n", t_hi > 0 ? t_hi : 1);
  script +=
      "set grid back lc rgb '#e2e2e2'\nset tics out nomirror font ',10'\nset border 3\nunset key\n"
      "set multiplot\n";
  script += "set label 1 " + gnuplot_quote(title) +
            fmt::format(" at screen 0.5,{:.5f} center font ',14' noenhanced\n", 1.0 - 20.0 / height);
  script += fmt::format("set label 2 'time after release [s]' at screen 0.5,{:.5f} center font ',12'\n", 22.0 / height);
  script += fmt::format("set label 3 'Delta M [N m] (> 0: a flexing moment the model lacks)' at screen {:.5f},0.5 "
                        "center rotate by 90 font ',12'\n",
                        18.0 / width);
  // The legend, one line under the title: a short stroke of each line's style and its name.
  const double ly = 1.0 - 46.0 / height;
  script += fmt::format("set arrow 11 from screen 0.20,{0:.5f} to screen 0.24,{0:.5f} nohead lw 2 lc rgb '{1}'\n", ly,
                        kMeasuredColour);
  script += fmt::format("set label 4 'the measured mean (the recordings)' at screen 0.25,{:.5f} left font ',11' noenhanced\n", ly);
  if (any_sim) {
    script += fmt::format("set arrow 12 from screen 0.55,{0:.5f} to screen 0.59,{0:.5f} nohead lw 1.5 dt (7,4) lc rgb "
                          "'black'\n",
                          ly);
    script += "set label 5 " + gnuplot_quote("the fitted model's own trajectory (a check: ~0)") +
              fmt::format(" at screen 0.60,{:.5f} left font ',11' noenhanced\n", ly);
  }
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const MomentDeviationPanel& p = panels[k];
    const int r = static_cast<int>(std::distance(experiments.begin(), experiments.find(p.experiment)));
    const int c = static_cast<int>(std::distance(loads.begin(), loads.find(p.load_kg)));
    const double x0 = left + c * cw, y1 = top - r * ch;
    script += fmt::format(
        "set lmargin at screen {:.5f}\nset rmargin at screen {:.5f}\nset tmargin at screen {:.5f}\n"
        "set bmargin at screen {:.5f}\n",
        x0 + 0.035, x0 + cw - 0.01, y1 - 40.0 / height, y1 - ch + 40.0 / height);
    script += fmt::format("set yrange [{:g}:{:g}]\n", range[p.experiment].first, range[p.experiment].second);
    script += fmt::format("set title {} font ',11' offset 0,-0.6\n",
                          gnuplot_quote(fmt::format("exp {}, {:g} kg{}", p.experiment, p.load_kg,
                                                    p.held_out ? " (held out)" : " (fitted)")));
    script += p.held_out ? fmt::format("set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '{}' fs solid "
                                       "1.0 noborder\n",
                                       kHeldOutBackground)
                         : "unset object 1\n";
    script += fmt::format("plot $d{0} using 1:2 with lines lw 2 lc rgb '{1}', $d{0} using 1:3 with lines lw 1.5 dt "
                          "(7,4) lc rgb 'black'\n",
                          k, kMeasuredColour);
    if (k == 0) script += "unset label\nunset arrow\n";
  }
  script += "unset multiplot\n";
  render_png(script, png, width, height);
}

}  // namespace armfit
