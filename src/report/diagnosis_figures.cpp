#include "report/diagnosis_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <set>
#include <utility>

#include "report/diagnosis_report.hpp"
#include "report/fit_figures.hpp"
#include "report/gnuplot.hpp"

namespace armfit {

namespace {

// What "before" is: the fitted model, refitted to each trial's rest angle when the diagnosis
// did so (Diagnosis::base_refitted).
std::string base_model_label(const Diagnosis& d) {
  return d.base_refitted ? "fitted model, refitted trial by trial" : "fitted model";
}

// Colours: before in blue (the measured colour of fit.png), after in red, the noise band
// light blue-grey, mismatch windows orange; held-out panels on grey as in fit.png.
constexpr const char* kBeforeColour = "#2166ac";
constexpr const char* kAfterColour = "#d7301f";
constexpr const char* kBandColour = "#b7cde3";
constexpr const char* kWindowColour = "#fdb863";
constexpr const char* kHeldOutBackground = "#e4e4e4";
constexpr const char* kHeldOutTitle = "#6e6e6e";
constexpr const char* kLoadColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#a6761d"};
constexpr double kDeg = 180.0 / M_PI;

struct Screen {
  int width, height;
  double x(double px) const { return px / width; }
  double y(double px_from_top) const { return 1.0 - px_from_top / height; }
};

std::string margins(const Screen& s, double left, double right, double top, double bottom) {
  return fmt::format(
      "set lmargin at screen {:.5f}\nset rmargin at screen {:.5f}\n"
      "set tmargin at screen {:.5f}\nset bmargin at screen {:.5f}\n",
      s.x(left), s.x(right), s.y(top), s.y(bottom));
}

std::vector<double> scaled(const std::vector<double>& v, double f) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * f;
  return out;
}

void extend(double& lo, double& hi, const std::vector<double>& v) {
  for (double x : v)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
}

// [lo, hi] made drawable: a default when nothing is finite, widened when empty.
void drawable(double& lo, double& hi, double fallback_lo, double fallback_hi) {
  if (!(hi >= lo)) {
    lo = fallback_lo;
    hi = fallback_hi;
  } else if (!(hi > lo)) {
    const double h = lo != 0.0 ? 0.1 * std::fabs(lo) : 1.0;
    lo -= h;
    hi += h;
  }
}

std::string load_colour(const std::set<double>& loads, double load) {
  const auto i = static_cast<std::size_t>(std::distance(loads.begin(), loads.find(load)));
  return kLoadColours[i % std::size(kLoadColours)];
}

template <class T>
const T* find_config(const std::vector<T>& v, Experiment e, double load_kg) {
  for (const T& r : v)
    if (r.experiment == e && r.load_kg == load_kg) return &r;
  return nullptr;
}

bool differs(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i] && !(std::isnan(a[i]) && std::isnan(b[i]))) return true;
  return false;
}

// The "after" curves are drawn only when a term was accepted and they differ from "before".
bool residuals_after_shown(const Diagnosis& d) {
  if (d.effects.empty() || d.residuals_after.empty()) return false;
  for (const ConfigurationResidual& b : d.residuals_before) {
    const ConfigurationResidual* a = find_config(d.residuals_after, b.experiment, b.load_kg);
    if (a && differs(a->residual, b.residual)) return true;
  }
  return false;
}

bool moment_after_shown(const Diagnosis& d) {
  if (d.effects.empty() || d.moment_after.empty()) return false;
  for (const MomentDeviation& b : d.moment_before) {
    const MomentDeviation* a = find_config(d.moment_after, b.experiment, b.load_kg);
    if (a && differs(a->dM, b.dM)) return true;
  }
  return false;
}

std::string held_out_background(bool held_out) {
  return held_out ? fmt::format("set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '{}' "
                                "fs solid 1.0 noborder\n",
                                kHeldOutBackground)
                  : std::string();
}

// A figure that says there is nothing to draw.
void plot_nothing(const std::string& title, const std::string& message, const std::filesystem::path& png) {
  std::string script =
      "unset border\nunset tics\nunset key\nset xrange [0:1]\nset yrange [0:1]\n";
  script += fmt::format("set label 1 {} at screen 0.5,0.85 center font ',15' noenhanced\n",
                        gnuplot_quote(title));
  script += fmt::format("set label 2 {} at screen 0.5,0.5 center font ',12' tc rgb '#606060' noenhanced\n",
                        gnuplot_quote(message));
  script += "plot NaN notitle\n";
  render_png(script, png, 1100, 300);
}

std::string mrad_text(double rad) { return std::isfinite(rad) ? fmt::format("{:.2f}", rad * 1e3) : "n/a"; }

std::string ratio_text(const ConfigurationResidual& r) {
  return r.n_eff > 0 && std::isfinite(r.chi2) ? fmt::format("{:.3g}", r.chi2 / r.n_eff) : "n/a";
}

// Rows = experiments, columns = loads (both sorted) of a set of configurations.
struct Grid {
  std::vector<Experiment> experiments;
  std::vector<double> loads;
  int row(Experiment e) const {
    return static_cast<int>(std::find(experiments.begin(), experiments.end(), e) - experiments.begin());
  }
  int col(double l) const {
    return static_cast<int>(std::find(loads.begin(), loads.end(), l) - loads.begin());
  }
};

template <class T>
Grid grid_of(const std::vector<T>& configs) {
  std::set<int> e;
  std::set<double> l;
  for (const T& c : configs) {
    e.insert(number(c.experiment));
    l.insert(c.load_kg);
  }
  Grid g;
  for (int n : e) g.experiments.push_back(static_cast<Experiment>(n));
  g.loads.assign(l.begin(), l.end());
  return g;
}

// A robust range: the 1st to 99th percentile of the finite values, widened by a quarter of
// that span but never beyond the extremes (a spike at the release does not flatten the rest).
void robust_extend(double& lo, double& hi, const std::vector<double>& v) {
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  if (f.empty()) return;
  std::sort(f.begin(), f.end());
  const auto at = [&](double q) { return f[static_cast<std::size_t>(q * static_cast<double>(f.size() - 1))]; };
  const double q_lo = at(0.01), q_hi = at(0.99), pad = 0.25 * (q_hi - q_lo);
  lo = std::min(lo, std::max(f.front(), q_lo - pad));
  hi = std::max(hi, std::min(f.back(), q_hi + pad));
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void plot_diagnosis_residuals(const Diagnosis& d, const std::string& subject,
                              const std::filesystem::path& png) {
  const std::string title = fmt::format("{}: residual (measured - simulated) per configuration{}",
                                        subject, d.interrupted ? " (interrupted)" : "");
  if (d.residuals_before.empty()) {
    plot_nothing(title, "no residuals: the diagnosis stopped before computing them", png);
    return;
  }
  const std::vector<ConfigurationResidual>& before = d.residuals_before;
  const bool after = residuals_after_shown(d);
  const Grid grid = grid_of(before);
  const int rows = static_cast<int>(grid.experiments.size()), cols = static_cast<int>(grid.loads.size());

  std::string script;
  // Per row of experiments: the residual range [mrad] and the time range (experiment 1 may
  // have a shorter window than the others).
  std::vector<double> row_lo(rows, HUGE_VAL), row_hi(rows, -HUGE_VAL);
  std::vector<double> t_lo(rows, HUGE_VAL), t_hi(rows, -HUGE_VAL);
  bool any_held_out = false, any_band = false;
  for (std::size_t k = 0; k < before.size(); ++k) {
    const ConfigurationResidual& b = before[k];
    const ConfigurationResidual* a = after ? find_config(d.residuals_after, b.experiment, b.load_kg) : nullptr;
    std::vector<double> band_lo(b.t.size(), std::nan("")), band_hi(b.t.size(), std::nan(""));
    for (std::size_t i = 0; i < b.t.size() && i < b.noise.size(); ++i) {
      band_lo[i] = -2e3 * b.noise[i];
      band_hi[i] = 2e3 * b.noise[i];
    }
    any_band = any_band || !b.noise.empty();
    any_held_out = any_held_out || b.held_out;
    const std::vector<double> res = scaled(b.residual, 1e3),
                              res_after = a ? scaled(a->residual, 1e3) : std::vector<double>();
    const int r = grid.row(b.experiment);
    for (const std::vector<double>* v : std::initializer_list<const std::vector<double>*>{&res, &res_after, &band_lo, &band_hi})
      extend(row_lo[r], row_hi[r], *v);
    extend(t_lo[r], t_hi[r], b.t);
    script += gnuplot_datablock(fmt::format("r{}", k), {b.t, res, band_lo, band_hi, res_after});
  }
  for (int r = 0; r < rows; ++r) {
    drawable(t_lo[r], t_hi[r], 0.0, 1.0);
    row_lo[r] = std::min(row_lo[r], 0.0);
    row_hi[r] = std::max(row_hi[r], 0.0);
    drawable(row_lo[r], row_hi[r], -1.0, 1.0);
  }
  bool any_window = false;
  for (const Mismatch& m : d.mismatches) any_window = any_window || find_config(before, m.experiment, m.load_kg);

  const double title_px = 40, tics_px = 28, gap_px = 16;
  const double cell_w = 475, cell_h = title_px + 240 + tics_px + gap_px;
  const double min_width = 900, top = 50;
  const double width = std::max(min_width, 80 + cols * cell_w + 25);
  const int entries = 2 + int(after) + int(any_band) + int(any_window) + int(any_held_out);
  const int per_row = std::max(1, static_cast<int>((width - 40) / 300));
  const int legend_rows = (entries + per_row - 1) / per_row;
  const double bottom = 52 + 21.0 * legend_rows + 14;
  const double left = (width - cols * cell_w) / 2 + 25;
  const Screen s{static_cast<int>(width), static_cast<int>(top + rows * cell_h + bottom)};
  const double grid_bottom = top + rows * cell_h - gap_px;

  script +=
      "set style fill transparent solid 0.6 noborder\n"
      "set grid back lt 1 lc rgb '#e2e2e2' lw 1\n"
      "set tics out nomirror font ',10'\nset border 3 lw 1\n"
      "set format x '%g'\nset format y '%g'\nunset key\nset multiplot\n";

  std::vector<std::vector<bool>> used(rows, std::vector<bool>(cols, false));
  for (std::size_t k = 0; k < before.size(); ++k) {
    const ConfigurationResidual& b = before[k];
    const ConfigurationResidual* a = after ? find_config(d.residuals_after, b.experiment, b.load_kg) : nullptr;
    const int r = grid.row(b.experiment), c = grid.col(b.load_kg);
    used[r][c] = true;
    const double x0 = left + c * cell_w, y0 = top + r * cell_h;
    script += margins(s, x0 + 48, x0 + cell_w - 14, y0 + title_px, y0 + cell_h - tics_px - gap_px);
    std::string t1 = fmt::format("{} ({})", configuration_label(b.experiment, b.load_kg),
                                 b.held_out ? "held out" : "fitted");
    std::string t2 = a ? fmt::format("MAE {} -> {} mrad, chi2/n_eff {} -> {}", mrad_text(b.mae),
                                     mrad_text(a->mae), ratio_text(b), ratio_text(*a))
                       : fmt::format("MAE {} mrad, chi2/n_eff {}, p {:.2g}", mrad_text(b.mae),
                                     ratio_text(b), b.p_value);
    script += fmt::format("set title {} noenhanced font ',11' tc rgb '{}' offset 0,-0.5\n",
                          gnuplot_quote(t1 + "\n" + t2), b.held_out ? kHeldOutTitle : "#000000");
    script += "unset object\n" + held_out_background(b.held_out);
    int obj = 2;
    for (const Mismatch& m : d.mismatches)
      if (m.experiment == b.experiment && m.load_kg == b.load_kg)
        script += fmt::format(
            "set object {} rectangle from first {:.9g}, graph 0 to first {:.9g}, graph 1 behind "
            "fc rgb '{}' fs transparent solid 0.45 noborder\n",
            obj++, m.t_start, m.t_end, kWindowColour);
    const double pad = 0.06 * (row_hi[r] - row_lo[r]);
    script += fmt::format("set xrange [{:.9g}:{:.9g}]\nset yrange [{:.9g}:{:.9g}]\n", t_lo[r], t_hi[r],
                          row_lo[r] - pad, row_hi[r] + pad);
    const std::string data = fmt::format("$r{}", k);
    std::string plot = fmt::format("plot {0} using 1:3:4 with filledcurves fc rgb '{1}' notitle, "
                                   "0 with lines lw 1 lc rgb '#707070' notitle, "
                                   "{0} using 1:2 with lines lw 1.8 lc rgb '{2}' notitle",
                                   data, kBandColour, kBeforeColour);
    if (a) plot += fmt::format(", {} using 1:5 with lines lw 1.8 lc rgb '{}' notitle", data, kAfterColour);
    script += plot + "\n";
  }

  // The shared labels, the empty cells and the legend in a last, invisible plot.
  script += margins(s, 10, s.width - 10, grid_bottom + 40, s.height - 5);
  script +=
      "unset title\nunset object\nunset grid\nunset border\nunset tics\n"
      "set xrange [0:1]\nset yrange [0:1]\n";
  script += fmt::format("set label 1 {} at screen 0.5,{:.5f} center front font ',15' noenhanced\n",
                        gnuplot_quote(title), s.y(22));
  script += fmt::format("set label 2 'time after release [s]' at screen {:.5f},{:.5f} center font ',12'\n",
                        s.x(left + cols * cell_w / 2), s.y(grid_bottom + 20));
  script += fmt::format(
      "set label 3 'residual, measured - simulated [mrad]' at screen {:.5f},{:.5f} center rotate by 90 "
      "font ',12'\n",
      s.x(left - 40), s.y(top + (grid_bottom - top) / 2));
  int label = 4;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (!used[r][c])
        script += fmt::format(
            "set label {} {} at screen {:.5f},{:.5f} center font ',11' tc rgb '#a0a0a0'\n",
            label++, gnuplot_quote(configuration_label(grid.experiments[r], grid.loads[c]) + ": not recorded"), s.x(left + (c + 0.5) * cell_w),
            s.y(top + (r + 0.5) * cell_h));
  script += fmt::format(
      "set key at screen 0.5,{:.5f} center top horizontal reverse Left noenhanced "
      "font ',11' samplen 3 width 1 spacing 1.3 maxcols {} box lc rgb '#b0b0b0'\n",
      s.y(grid_bottom + 38), per_row);
  std::string legend = fmt::format("plot NaN with lines lw 1.8 lc rgb '{}' title '{}'", kBeforeColour,
                                   after ? fmt::format("before ({})", base_model_label(d)) : base_model_label(d));
  if (after)
    legend += fmt::format(", NaN with lines lw 1.8 lc rgb '{}' title 'after (with the accepted terms)'",
                          kAfterColour);
  legend += ", NaN with lines lw 1 lc rgb '#707070' title 'zero'";
  if (any_band)
    legend += fmt::format(", NaN with filledcurves fc rgb '{}' title '+-2 SD of the trials'' mean'", kBandColour);
  if (any_window)
    legend += fmt::format(", NaN with boxes fs transparent solid 0.45 noborder fc rgb '{}' title 'mismatch window'",
                          kWindowColour);
  if (any_held_out)
    legend += fmt::format(", NaN with boxes fs solid 1.0 border lc rgb '#a0a0a0' fc rgb '{}' "
                          "title 'held out (not fitted)'",
                          kHeldOutBackground);
  script += legend + "\nunset multiplot\n";
  render_png(script, png, s.width, s.height);
}

// ---------------------------------------------------------------------------------------------

void plot_diagnosis_moment(const Diagnosis& d, const std::string& subject,
                           const std::filesystem::path& png) {
  const bool after = moment_after_shown(d);
  const std::string title =
      fmt::format("{}: moment deviation dM = J theta'' - model torques, {}{}", subject,
                  after ? "before and after the accepted terms" : "with the fitted model",
                  d.interrupted ? " (interrupted)" : "");
  if (d.moment_before.empty()) {
    plot_nothing(title, "no moment deviation: the diagnosis stopped before computing it", png);
    return;
  }
  const std::vector<MomentDeviation>& before = d.moment_before;
  const Grid grid = grid_of(before);
  const std::set<double> loads(grid.loads.begin(), grid.loads.end());
  const int rows = static_cast<int>(grid.experiments.size());

  // Per row: the dM range; per row and column: the x range (angle [deg], velocity [deg/s]).
  std::vector<double> y_lo(rows, HUGE_VAL), y_hi(rows, -HUGE_VAL);
  std::vector<std::array<double, 4>> x_range(rows, {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL});
  std::vector<bool> row_held_out(rows, false);
  std::string script;
  bool any_noise = false;
  for (std::size_t k = 0; k < before.size(); ++k) {
    const MomentDeviation& b = before[k];
    const MomentDeviation* a = after ? find_config(d.moment_after, b.experiment, b.load_kg) : nullptr;
    const int r = grid.row(b.experiment);
    row_held_out[r] = row_held_out[r] || b.held_out;
    const std::vector<double> theta = scaled(b.theta, kDeg), omega = scaled(b.omega, kDeg);
    // Error bars (+-2 SD) on about 25 samples of each curve.
    const std::size_t n = b.dM.size(), step = std::max<std::size_t>(1, n / 25);
    std::vector<double> bars(n, std::nan(""));
    for (std::size_t i = step / 2; i < n && i < b.dM_noise.size(); i += step) bars[i] = 2.0 * b.dM_noise[i];
    any_noise = any_noise || !b.dM_noise.empty();
    robust_extend(y_lo[r], y_hi[r], b.dM);
    if (a) robust_extend(y_lo[r], y_hi[r], a->dM);
    extend(x_range[r][0], x_range[r][1], theta);
    extend(x_range[r][2], x_range[r][3], omega);
    std::vector<double> a_theta, a_omega, a_dM;
    if (a) {
      a_theta = scaled(a->theta, kDeg);
      a_omega = scaled(a->omega, kDeg);
      a_dM = a->dM;
      extend(x_range[r][0], x_range[r][1], a_theta);
      extend(x_range[r][2], x_range[r][3], a_omega);
    }
    script += gnuplot_datablock(fmt::format("m{}", k), {theta, omega, b.dM, bars});
    if (a) script += gnuplot_datablock(fmt::format("a{}", k), {a_theta, a_omega, a_dM});
  }
  for (int r = 0; r < rows; ++r) {
    drawable(y_lo[r], y_hi[r], -1.0, 1.0);
    drawable(x_range[r][0], x_range[r][1], 0.0, 180.0);
    drawable(x_range[r][2], x_range[r][3], -100.0, 100.0);
  }

  const double title_px = 32, xlabel_px = 48, gap_px = 14;
  const double cell_w = 560, cell_h = title_px + 250 + xlabel_px + gap_px;
  const double top = 50, left = 40;
  const double width = left + 2 * cell_w + 20;
  const int entries = static_cast<int>(loads.size()) + int(after) * 2 + int(any_noise);
  const int per_row = std::max(1, static_cast<int>((width - 40) / 300));
  const int legend_rows = (entries + per_row - 1) / per_row;
  const double bottom = 24 + 21.0 * legend_rows + 14;
  const Screen s{static_cast<int>(width), static_cast<int>(top + rows * cell_h + bottom)};
  const double grid_bottom = top + rows * cell_h - gap_px;

  script +=
      "set grid back lt 1 lc rgb '#e2e2e2' lw 1\n"
      "set tics out nomirror font ',10'\nset border 3 lw 1\n"
      "set format x '%g'\nset format y '%g'\nunset key\nset multiplot\n";
  const std::string after_dash = "dt (8,5)";
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < 2; ++c) {
      const double x0 = left + c * cell_w, y0 = top + r * cell_h;
      script += margins(s, x0 + 60, x0 + cell_w - 16, y0 + title_px, y0 + cell_h - xlabel_px - gap_px);
      const std::string what = c == 0 ? "over the elbow angle" : "over the angular velocity";
      script += fmt::format("set title {} noenhanced font ',11' tc rgb '{}' offset 0,-0.5\n",
                            gnuplot_quote(fmt::format("exp {}{}: dM {}", number(grid.experiments[r]),
                                                      row_held_out[r] ? " (held out)" : "", what)),
                            row_held_out[r] ? kHeldOutTitle : "#000000");
      script += fmt::format("set xlabel '{}' font ',11' offset 0,0.4\n",
                            c == 0 ? "elbow angle [deg]" : "angular velocity [deg/s]");
      script += "set ylabel 'dM [N m]' font ',11' offset 1,0\n";
      script += "unset object\n" + held_out_background(row_held_out[r]);
      const double px = 0.03 * (x_range[r][2 * c + 1] - x_range[r][2 * c]);
      const double py = 0.06 * (y_hi[r] - y_lo[r]);
      script += fmt::format("set xrange [{:.9g}:{:.9g}]\nset yrange [{:.9g}:{:.9g}]\n",
                            x_range[r][2 * c] - px, x_range[r][2 * c + 1] + px, y_lo[r] - py, y_hi[r] + py);
      std::string plot = "plot 0 with lines lw 1 lc rgb '#707070' notitle";
      for (std::size_t k = 0; k < before.size(); ++k) {
        if (grid.row(before[k].experiment) != r) continue;
        const std::string colour = load_colour(loads, before[k].load_kg);
        const int xcol = c + 1;
        // Faint error bars: the colour with alpha ('#AARRGGBB', AA = transparency).
        plot += fmt::format(", $m{0} using {1}:($3-$4):(0):(2*$4) with vectors nohead lw 1 lc rgb '#80{2}' notitle",
                            k, xcol, colour.substr(1));
        plot += fmt::format(", $m{} using {}:3 with lines lw 1.3 lc rgb '{}' notitle", k, xcol, colour);
        if (after && find_config(d.moment_after, before[k].experiment, before[k].load_kg))
          plot += fmt::format(", $a{} using {}:3 with lines lw 1.3 {} lc rgb '{}' notitle", k, xcol,
                              after_dash, colour);
      }
      script += plot + "\n";
    }
  }

  script += margins(s, 10, s.width - 10, grid_bottom + 10, s.height - 5);
  script +=
      "unset title\nunset object\nunset grid\nunset border\nunset tics\nunset xlabel\nunset ylabel\n"
      "set xrange [0:1]\nset yrange [0:1]\n";
  script += fmt::format("set label 1 {} at screen 0.5,{:.5f} center front font ',15' noenhanced\n",
                        gnuplot_quote(title), s.y(22));
  script += fmt::format(
      "set key at screen 0.5,{:.5f} center top horizontal reverse Left noenhanced "
      "font ',11' samplen 3 width 1 spacing 1.3 maxcols {} box lc rgb '#b0b0b0'\n",
      s.y(grid_bottom + 8), per_row);
  std::string legend = "plot ";
  bool first = true;
  for (double l : loads) {
    legend += fmt::format("{}NaN with lines lw 1.3 lc rgb '{}' title '{:g} kg{}'", first ? "" : ", ",
                          load_colour(loads, l), l, after ? ", before" : "");
    first = false;
  }
  if (after)
    legend += fmt::format(", NaN with lines lw 1.3 {} lc rgb '#404040' title 'after (dashed, colour of the load)'",
                          after_dash);
  if (any_noise)
    legend += ", NaN with lines lw 1 lc rgb '#80404040' title '+-2 SD from the trials'' scatter (bars)'";
  script += legend + "\nunset multiplot\n";
  render_png(script, png, s.width, s.height);
}

// ---------------------------------------------------------------------------------------------

void plot_diagnosis_fit(const Diagnosis& d, const std::string& subject, const std::filesystem::path& png) {
  const bool after = residuals_after_shown(d);
  FitFigure fig;
  fig.title = fmt::format("{}: measured (mean +- SD of the trials) and simulated, {}{}", subject,
                          after ? "with the accepted terms and before" : "the fitted model (no term accepted)",
                          d.interrupted ? " (interrupted)" : "");
  fig.label = after ? std::string("simulated with the accepted terms") : fmt::format("simulated ({})", base_model_label(d));
  // Also each panel's subtitle: short.
  fig.label_alt = d.base_refitted ? "simulated before (refitted)" : "simulated before (fitted model)";
  for (std::size_t k = 0; k < d.residuals_before.size(); ++k) {
    const ConfigurationResidual& b = d.residuals_before[k];
    if (b.t.empty()) continue;
    FitPanel p;
    p.experiment = number(b.experiment);
    p.load_kg = b.load_kg;
    p.held_out = b.held_out;
    p.t = b.t;
    p.mean = b.measured;
    p.mean.resize(p.t.size(), std::nan(""));
    // The trials' SD from the noise of their mean.
    const double root_n = std::sqrt(static_cast<double>(std::max<std::size_t>(1, b.n_trials)));
    p.sd = scaled(b.noise, root_n);
    p.sd.resize(p.t.size(), std::nan(""));
    std::vector<double> sim_before = k < d.simulated_before.size() ? d.simulated_before[k] : b.simulated;
    if (sim_before.size() != p.t.size()) sim_before = b.simulated;
    if (sim_before.size() != p.t.size()) sim_before.clear();
    const ConfigurationResidual* a = after ? find_config(d.residuals_after, b.experiment, b.load_kg) : nullptr;
    if (a) {
      std::vector<double> sim_after = k < d.simulated_after.size() ? d.simulated_after[k] : a->simulated;
      if (sim_after.size() != p.t.size()) sim_after = a->simulated;
      if (sim_after.size() != p.t.size()) sim_after.clear();
      p.simulated = sim_after;
      p.mae = a->mae;
      p.simulated_alt = sim_before;
      p.mae_alt = b.mae;
    } else {
      p.simulated = sim_before;
      p.mae = b.mae;
    }
    fig.panels.push_back(std::move(p));
  }
  if (fig.panels.empty()) {
    plot_nothing(fig.title, "no configurations: the diagnosis stopped before simulating them", png);
    return;
  }
  plot_fit(fig, png);
}

void write_diagnosis_figures(const std::filesystem::path& dir, const Diagnosis& d,
                             const std::string& subject) {
  plot_diagnosis_residuals(d, subject, dir / diagnosis_figure_names[0]);
  plot_diagnosis_moment(d, subject, dir / diagnosis_figure_names[1]);
  plot_diagnosis_fit(d, subject, dir / diagnosis_figure_names[2]);
}

}  // namespace armfit
