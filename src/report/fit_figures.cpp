#include "report/fit_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "report/gnuplot.hpp"

namespace armfit {

namespace {

// Colours: the measured data in blue (as the journal's Figs. 6-9), the simulation black
// dashed, the second simulation orange; held-out panels on grey.
constexpr const char* kBandColour = "#9ecae1";
constexpr const char* kMeanColour = "#2166ac";
constexpr const char* kSimColour = "#000000";
constexpr const char* kAltColour = "#e66101";
constexpr const char* kHeldOutBackground = "#e4e4e4";
constexpr const char* kHeldOutTitle = "#6e6e6e";
constexpr const char* kFailedCell = "#b0b0b0";

std::vector<double> degrees(const std::vector<double>& rad) {
  std::vector<double> d(rad.size());
  for (std::size_t i = 0; i < rad.size(); ++i) d[i] = rad[i] * 180.0 / M_PI;
  return d;
}

std::string format_mae(double mae) {
  if (!std::isfinite(mae)) return "n/a";
  if (mae != 0.0 && std::fabs(mae) < 1e-3) return fmt::format("{:.2e} rad", mae);
  return fmt::format("{:.4f} rad", mae);
}

std::string configuration_name(const FitPanel& p) {
  return fmt::format("exp {}, {:g} kg", p.experiment, p.load_kg);
}

// Screen coordinates from pixels (y counted from the top).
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

void validate_panel(const FitPanel& p, std::size_t k) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(
        fmt::format("plot_fit: panel {} ({}): {}", k, configuration_name(p), what));
  };
  if (p.t.empty()) fail("no samples (t is empty)");
  auto check = [&](const std::vector<double>& v, const char* name, bool may_be_empty) {
    if (v.size() == p.t.size() || (may_be_empty && v.empty())) return;
    fail(fmt::format("{} has {} samples, t has {}", name, v.size(), p.t.size()));
  };
  check(p.mean, "mean", false);
  check(p.sd, "sd", false);
  check(p.simulated, "simulated", true);
  check(p.simulated_alt, "simulated_alt", true);
}

struct Layout {
  int rows = 0, cols = 0;
  std::vector<std::pair<int, int>> cell;  // (row, column) of each panel
  bool by_configuration = false;          // rows = experiments
};

Layout fit_layout(const std::vector<FitPanel>& panels) {
  Layout l;
  std::set<int> experiments;
  std::set<double> loads;
  std::set<std::pair<int, double>> configurations;
  for (const FitPanel& p : panels) {
    experiments.insert(p.experiment);
    loads.insert(p.load_kg);
    configurations.insert({p.experiment, p.load_kg});
  }
  if (configurations.size() == panels.size()) {
    l.by_configuration = true;
    l.rows = static_cast<int>(experiments.size());
    l.cols = static_cast<int>(loads.size());
    for (const FitPanel& p : panels)
      l.cell.emplace_back(
          static_cast<int>(std::distance(experiments.begin(), experiments.find(p.experiment))),
          static_cast<int>(std::distance(loads.begin(), loads.find(p.load_kg))));
  } else {  // the same configuration twice (e.g. two days): the given order, three to a row
    const int n = static_cast<int>(panels.size());
    l.cols = std::min(3, n);
    l.rows = (n + l.cols - 1) / l.cols;
    for (int k = 0; k < n; ++k) l.cell.emplace_back(k / l.cols, k % l.cols);
  }
  return l;
}

void extend(double& lo, double& hi, const std::vector<double>& v) {
  for (double x : v)
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
}

}  // namespace

void plot_fit(const FitFigure& fig, const std::filesystem::path& png) {
  if (fig.panels.empty()) throw std::invalid_argument("plot_fit: no panels for " + png.string());
  for (std::size_t k = 0; k < fig.panels.size(); ++k) validate_panel(fig.panels[k], k);

  const Layout layout = fit_layout(fig.panels);
  bool any_alt = false, any_held_out = false, any_sim = false;
  double t_lo = HUGE_VAL, t_hi = -HUGE_VAL;
  // The y range [deg] of each panel: its row's (rows of one experiment share it) or, in the
  // fallback layout, its own.
  std::vector<double> y_lo(fig.panels.size(), HUGE_VAL), y_hi(fig.panels.size(), -HUGE_VAL);
  std::string script;
  for (std::size_t k = 0; k < fig.panels.size(); ++k) {
    const FitPanel& p = fig.panels[k];
    any_alt = any_alt || !p.simulated_alt.empty();
    any_sim = any_sim || !p.simulated.empty();
    any_held_out = any_held_out || p.held_out;
    extend(t_lo, t_hi, p.t);
    std::vector<double> lo(p.t.size()), hi(p.t.size());
    for (std::size_t i = 0; i < p.t.size(); ++i) {
      lo[i] = p.mean[i] - p.sd[i];
      hi[i] = p.mean[i] + p.sd[i];
    }
    const std::vector<double> mean = degrees(p.mean), dlo = degrees(lo), dhi = degrees(hi),
                              sim = degrees(p.simulated), alt = degrees(p.simulated_alt);
    for (const auto* v : {&mean, &dlo, &dhi, &sim, &alt}) extend(y_lo[k], y_hi[k], *v);
    script += gnuplot_datablock(fmt::format("p{}", k), {p.t, mean, dlo, dhi, sim, alt});
  }
  if (layout.by_configuration) {
    std::vector<double> row_lo(layout.rows, HUGE_VAL), row_hi(layout.rows, -HUGE_VAL);
    for (std::size_t k = 0; k < fig.panels.size(); ++k) {
      const int r = layout.cell[k].first;
      row_lo[r] = std::min(row_lo[r], y_lo[k]);
      row_hi[r] = std::max(row_hi[r], y_hi[k]);
    }
    for (std::size_t k = 0; k < fig.panels.size(); ++k) {
      y_lo[k] = row_lo[layout.cell[k].first];
      y_hi[k] = row_hi[layout.cell[k].first];
    }
  }
  for (std::size_t k = 0; k < fig.panels.size(); ++k) {
    if (!(y_hi[k] >= y_lo[k])) {  // nothing finite to draw
      y_lo[k] = 0.0;
      y_hi[k] = 180.0;
    } else if (!(y_hi[k] > y_lo[k])) {
      y_lo[k] -= 1.0;
      y_hi[k] += 1.0;
    }
  }
  if (!(t_hi >= t_lo)) {
    t_lo = 0.0;
    t_hi = 1.0;
  } else if (!(t_hi > t_lo)) {
    t_lo -= 0.5;
    t_hi += 0.5;
  }

  // Pixels: a title band, the panel grid, the common x label and the legend below it.
  // A panel cell: its title (one or two lines) above the plot area, tic labels below it.
  const double title_px = any_alt ? 48 : 32, tics_px = 28, gap_px = 14;
  const double cell_w = 475, cell_h = title_px + 250 + tics_px + gap_px;
  const double min_width = 900, top = 50;
  const double width = std::max(min_width, 70 + layout.cols * cell_w + 25);
  // The legend below the x label: about 330 px an entry, as many rows as needed.
  const int entries = 2 + int(any_sim) + int(any_alt) + int(any_held_out);
  const int per_row = std::max(1, static_cast<int>((width - 40) / 330));
  const int legend_rows = (entries + per_row - 1) / per_row;
  const double bottom = 52 + 21.0 * legend_rows + 14;
  const double left = width - 25 - layout.cols * cell_w -
                      std::max(0.0, (min_width - 95 - layout.cols * cell_w) / 2);
  const Screen s{static_cast<int>(width), static_cast<int>(top + layout.rows * cell_h + bottom)};
  const double grid_bottom = top + layout.rows * cell_h - gap_px;

  script +=
      "set style fill transparent solid 0.55 noborder\n"
      "set grid back lt 1 lc rgb '#e2e2e2' lw 1\n"
      "set tics out nomirror font ',10'\nset border 3 lw 1\n"
      "set format x '%g'\nset format y '%g'\nunset key\n"
      "set multiplot\n";
  script += fmt::format("set xrange [{:.9g}:{:.9g}]\n", t_lo, t_hi);
  const std::string sim_dash = "dt (7,4)", alt_dash = "dt (2,3)";

  std::vector<std::vector<bool>> used(layout.rows, std::vector<bool>(layout.cols, false));
  for (std::size_t k = 0; k < fig.panels.size(); ++k) {
    const FitPanel& p = fig.panels[k];
    used[layout.cell[k].first][layout.cell[k].second] = true;
    const double x0 = left + layout.cell[k].second * cell_w;
    const double y0 = top + layout.cell[k].first * cell_h;
    script += margins(s, x0 + 48, x0 + cell_w - 14, y0 + title_px, y0 + cell_h - tics_px - gap_px);

    std::string title = fmt::format("{}: MAE {} ({})", configuration_name(p), format_mae(p.mae),
                                    p.held_out ? "held out" : "fitted");
    if (any_alt)
      title += p.simulated_alt.empty()
                   ? "\n "
                   : fmt::format("\n{}: MAE {}", fig.label_alt, format_mae(p.mae_alt));
    script += fmt::format("set title {} noenhanced font ',11' tc rgb '{}' offset 0,-0.5\n",
                          gnuplot_quote(title), p.held_out ? kHeldOutTitle : "#000000");
    if (p.held_out)
      script += fmt::format(
          "set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '{}' "
          "fs solid 1.0 noborder\n",
          kHeldOutBackground);
    else
      script += "unset object 1\n";

    const double pad = 0.06 * (y_hi[k] - y_lo[k]);
    script += fmt::format("set yrange [{:.9g}:{:.9g}]\n", y_lo[k] - pad, y_hi[k] + pad);

    const std::string d = fmt::format("$p{}", k);
    std::string plot = fmt::format(
        "plot {0} using 1:3:4 with filledcurves fc rgb '{1}' notitle, "
        "{0} using 1:2 with lines lw 2 lc rgb '{2}' notitle",
        d, kBandColour, kMeanColour);
    if (!p.simulated_alt.empty())
      plot += fmt::format(", {} using 1:6 with lines lw 2.2 {} lc rgb '{}' notitle", d, alt_dash,
                          kAltColour);
    if (!p.simulated.empty())
      plot += fmt::format(", {} using 1:5 with lines lw 2 {} lc rgb '{}' notitle", d, sim_dash,
                          kSimColour);
    script += plot + "\n";
  }

  // A last, invisible plot over the whole width: the figure title, the shared axis labels,
  // the empty cells' names and the one legend (its entries drawn from NaN: no points).
  script += margins(s, 10, s.width - 10, grid_bottom + 40, s.height - 5);
  script +=
      "unset title\nunset object 1\nunset grid\nunset border\nunset tics\n"
      "unset xlabel\nunset ylabel\nset xrange [0:1]\nset yrange [0:1]\n";
  script += fmt::format("set label 1 {} at screen 0.5,{:.5f} center front font ',15' noenhanced\n",
                        gnuplot_quote(fig.title), s.y(22));
  script += fmt::format(
      "set label 2 'time after release [s]' at screen {:.5f},{:.5f} center font ',12'\n",
      s.x(left + layout.cols * cell_w / 2), s.y(grid_bottom + 20));
  script += fmt::format(
      "set label 3 'elbow angle [deg]' at screen {:.5f},{:.5f} center rotate by 90 font ',12'\n",
      s.x(left - 52), s.y(top + (grid_bottom - top) / 2));
  if (layout.by_configuration) {
    std::set<int> experiments;
    std::set<double> loads;
    for (const FitPanel& p : fig.panels) {
      experiments.insert(p.experiment);
      loads.insert(p.load_kg);
    }
    int r = 0, label = 4;
    for (int e : experiments) {
      int c = 0;
      for (double load : loads) {
        if (!used[r][c])
          script += fmt::format(
              "set label {} 'exp {}, {:g} kg: not recorded' at screen {:.5f},{:.5f} center "
              "font ',11' tc rgb '#a0a0a0'\n",
              label++, e, load, s.x(left + (c + 0.5) * cell_w), s.y(top + (r + 0.5) * cell_h));
        ++c;
      }
      ++r;
    }
  }
  script += fmt::format(
      "set key at screen 0.5,{:.5f} center top horizontal reverse Left noenhanced "
      "font ',11' samplen 4 width 1 spacing 1.3 box lc rgb '#b0b0b0'\n",
      s.y(grid_bottom + 38));
  std::string legend = fmt::format(
      "plot NaN with filledcurves fc rgb '{}' title 'measured ±1 SD (trials)'", kBandColour);
  legend += fmt::format(", NaN with lines lw 2 lc rgb '{}' title 'measured mean'", kMeanColour);
  if (any_sim)
    legend += fmt::format(", NaN with lines lw 2 {} lc rgb '{}' title {}", sim_dash, kSimColour,
                          gnuplot_quote(fig.label));
  if (any_alt)
    legend += fmt::format(", NaN with lines lw 2.2 {} lc rgb '{}' title {}", alt_dash, kAltColour,
                          gnuplot_quote(fig.label_alt));
  if (any_held_out)
    legend += fmt::format(
        ", NaN with boxes fs solid 1.0 border lc rgb '#a0a0a0' fc rgb '{}' "
        "title 'held out (not used in the fit)'",
        kHeldOutBackground);
  script += legend + "\n";
  script += "unset multiplot\n";
  render_png(script, png, s.width, s.height);
}

// ---------------------------------------------------------------------------------------------
// MAE surfaces

namespace {

void validate_surface(const MaeSurface& m, std::size_t k) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(
        fmt::format("plot_mae_surfaces: pair {} ({} vs {}): {}", k, m.x_name, m.y_name, what));
  };
  if (m.xs.empty()) fail("xs is empty");
  if (m.ys.empty()) fail("ys is empty");
  for (const auto* g : {&m.xs, &m.ys}) {
    const char* name = g == &m.xs ? "xs" : "ys";
    for (std::size_t i = 0; i < g->size(); ++i) {
      if (!std::isfinite((*g)[i])) fail(fmt::format("{}[{}] is not finite", name, i));
      if (i > 0 && !((*g)[i] > (*g)[i - 1]))
        fail(fmt::format("{} is not strictly increasing at {}", name, i));
    }
  }
  if (m.values.size() != m.ys.size())
    fail(fmt::format("values has {} rows, ys has {} values", m.values.size(), m.ys.size()));
  for (std::size_t iy = 0; iy < m.values.size(); ++iy)
    if (m.values[iy].size() != m.xs.size())
      fail(
          fmt::format("values[{}] has {} values, xs has {}", iy, m.values[iy].size(), m.xs.size()));
}

// A geometric grid spanning more than a decade is drawn on a log axis.
bool log_grid(const std::vector<double>& g) {
  if (g.size() < 3 || g.front() <= 0.0 || g.back() / g.front() < 10.0) return false;
  const double r = g[1] / g[0];
  for (std::size_t i = 2; i < g.size(); ++i)
    if (std::fabs(g[i] / g[i - 1] / r - 1.0) > 0.02) return false;
  return true;
}

// Cell edges: halfway between neighbours (geometric mean on a log axis), the ends as far out
// as their neighbour's half cell.
std::vector<double> cell_edges(const std::vector<double>& g, bool log_axis) {
  const std::size_t n = g.size();
  std::vector<double> e(n + 1);
  if (n == 1) {
    const double h = g[0] != 0.0 ? 0.05 * std::fabs(g[0]) : 0.5;
    e[0] = g[0] - h;
    e[1] = g[0] + h;
    return e;
  }
  for (std::size_t i = 1; i < n; ++i)
    e[i] = log_axis ? std::sqrt(g[i - 1] * g[i]) : 0.5 * (g[i - 1] + g[i]);
  if (log_axis) {
    e[0] = g[0] * g[0] / e[1];
    e[n] = g[n - 1] * g[n - 1] / e[n - 1];
  } else {
    e[0] = g[0] - (e[1] - g[0]);
    e[n] = g[n - 1] + (g[n - 1] - e[n - 1]);
  }
  return e;
}

// About four round tics (1, 2, 2.5 or 5 times a power of ten) over [lo, hi].
std::string linear_tics(const char* axis, double lo, double hi) {
  const double raw = (hi - lo) / 4.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  const double first = std::ceil(lo / step - 1e-9) * step;
  return fmt::format("unset logscale {0}\nset format {0} '%g'\nset {0}tics {1:.9g},{2:.9g}\n", axis,
                     first, step);
}

// A log axis: tics at powers of ten (every one up to four decades, then every second, ...),
// labelled 10^k.
std::string log_tics(const char* axis, double lo, double hi) {
  const double decades = std::log10(hi / lo);
  const double every = std::max(1.0, std::ceil(decades / 4.0));
  if (decades < 1.0)
    return fmt::format("set logscale {0}\nset format {0} '%g'\nset {0}tics autofreq\n", axis);
  return fmt::format("set logscale {0}\nset format {0} '10^{{%T}}'\nset {0}tics {1:g}\n", axis,
                     std::pow(10.0, every));
}

std::string log_cbtics(double lo, double hi) {
  // Round values (mantissas fewer the more decades the scale spans).
  const double decades = std::log10(hi / lo);
  const std::vector<double> mantissas = decades > 3.0   ? std::vector<double>{1}
                                        : decades > 1.2 ? std::vector<double>{1, 2, 5}
                                        : decades > 0.6
                                            ? std::vector<double>{1, 2, 3, 5}
                                            : std::vector<double>{1, 1.5, 2, 3, 4, 5, 6, 7, 8};
  std::vector<double> tics;
  for (int e = static_cast<int>(std::floor(std::log10(lo)));
       e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
    for (double m : mantissas) {
      const double v = m * std::pow(10.0, e);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) tics.push_back(v);
    }
  // The ends of the scale too, unless a round tic is close.
  for (double end : {lo, hi}) {
    bool close = false;
    for (double v : tics) close = close || (std::max(v, end) / std::min(v, end) < 1.3);
    if (!close) tics.push_back(end);
  }
  std::sort(tics.begin(), tics.end());
  std::string s = "set cbtics (";
  for (std::size_t i = 0; i < tics.size(); ++i)
    s += fmt::format("{}'{:.3g}' {:.9g}", i ? ", " : "", tics[i], tics[i]);
  return s + ")\n";
}

}  // namespace

void plot_mae_surfaces(const std::string& title, const std::vector<MaeSurface>& surfaces,
                       const std::filesystem::path& png) {
  if (surfaces.empty())
    throw std::invalid_argument("plot_mae_surfaces: no surfaces for " + png.string());
  for (std::size_t k = 0; k < surfaces.size(); ++k) validate_surface(surfaces[k], k);

  // One colour scale for all pairs.
  double vmin = HUGE_VAL, vmax = -HUGE_VAL, vmin_pos = HUGE_VAL;
  bool any_failed = false;
  for (const MaeSurface& m : surfaces) {
    if (std::isfinite(m.mae_opt)) {
      vmin = std::min(vmin, m.mae_opt);
      vmax = std::max(vmax, m.mae_opt);
      if (m.mae_opt > 0) vmin_pos = std::min(vmin_pos, m.mae_opt);
    }
    for (const auto& row : m.values)
      for (double v : row) {
        if (!std::isfinite(v)) {
          any_failed = true;
          continue;
        }
        vmin = std::min(vmin, v);
        vmax = std::max(vmax, v);
        if (v > 0) vmin_pos = std::min(vmin_pos, v);
      }
  }
  const bool any_value = vmax >= vmin;
  const bool log_cb = any_value && vmin_pos < HUGE_VAL && vmax / vmin_pos >= 3.0;
  double cb_lo = log_cb ? vmin_pos : (any_value ? vmin : 0.0);
  double cb_hi = any_value ? vmax : 1.0;
  if (!(cb_hi > cb_lo)) {
    const double h = cb_lo != 0.0 ? 0.05 * std::fabs(cb_lo) : 0.5;
    cb_lo -= h;
    cb_hi += h;
  }

  // Grid of panels, about 4:3.
  const int n = static_cast<int>(surfaces.size());
  int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(n * 4.0 / 3.0))));
  cols = std::min(cols, n);
  const int rows = (n + cols - 1) / cols;
  const double cell_w = 335, cell_h = 335, bar = 150, bottom = 10;
  const double min_width = 640;
  const double grid_w = cols * cell_w + bar;
  const double width = std::max(min_width, 12 + grid_w);
  const double left = (width - grid_w) / 2;

  // A note under the title, one line or, on a narrow figure, one line per item.
  std::vector<std::string> items = {
      log_cb ? "log colour scale, shared by all pairs" : "colour scale shared by all pairs",
      "white point: optimum"};
  if (any_failed) items.push_back("grey cells: simulation failed");
  std::string note;
  for (const std::string& item : items) note += (note.empty() ? "" : "; ") + item;
  int note_lines = 1;
  if (static_cast<double>(note.size()) * 6.8 > width - 30) {
    note.clear();
    for (const std::string& item : items) note += (note.empty() ? "" : "\n") + item;
    note_lines = static_cast<int>(items.size());
  }
  const double top = 60 + 16.0 * (note_lines - 1);
  const Screen s{static_cast<int>(width), static_cast<int>(top + rows * cell_h + bottom)};

  std::string script;
  script +=
      "set palette defined (0 '#440154', 0.15 '#482878', 0.3 '#3e4989', 0.45 '#31688e', "
      "0.6 '#26828e', 0.72 '#35b779', 0.86 '#90d743', 1 '#fde725')\n"
      "set style fill solid 1.0 noborder\n"
      "set tics out nomirror font ',9' front\nset border lw 1 front\n"
      "set format cb '%g'\nunset key\n";
  script += fmt::format("set cbrange [{:.9g}:{:.9g}]\n", cb_lo, cb_hi);
  script += log_cb ? "set logscale cb\n" + log_cbtics(cb_lo, cb_hi)
                   : std::string("unset logscale cb\nset cbtics autofreq\n");
  script += "set multiplot\n";
  script += fmt::format("set label 1 {} at screen 0.5,{:.5f} center front font ',16' noenhanced\n",
                        gnuplot_quote(title), s.y(26));
  script += fmt::format(
      "set label 2 {} at screen 0.5,{:.5f} center front font ',11' tc rgb '#505050' noenhanced\n",
      gnuplot_quote(note), s.y(48));

  for (int k = 0; k < n; ++k) {
    const MaeSurface& m = surfaces[k];
    const bool log_x = log_grid(m.xs), log_y = log_grid(m.ys);
    const std::vector<double> ex = cell_edges(m.xs, log_x), ey = cell_edges(m.ys, log_y);
    std::vector<std::vector<double>> cells(7), failed(6);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    int n_failed = 0;
    for (std::size_t iy = 0; iy < m.ys.size(); ++iy)
      for (std::size_t ix = 0; ix < m.xs.size(); ++ix) {
        const double v = m.values[iy][ix];
        const double row[6] = {m.xs[ix], m.ys[iy], ex[ix], ex[ix + 1], ey[iy], ey[iy + 1]};
        auto& dst = std::isfinite(v) ? cells : failed;
        for (int c = 0; c < 6; ++c) dst[c].push_back(row[c]);
        if (std::isfinite(v)) {
          cells[6].push_back(log_cb ? std::max(v, cb_lo) : v);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        } else {
          ++n_failed;
        }
      }
    const std::string dc = fmt::format("c{}", k), df = fmt::format("f{}", k),
                      dopt = fmt::format("o{}", k);
    script += gnuplot_datablock(dc, cells);
    script += gnuplot_datablock(df, failed);
    script += gnuplot_datablock(dopt, {{m.x_opt}, {m.y_opt}});

    const double x0 = left + (k % cols) * cell_w, y0 = top + (k / cols) * cell_h;
    script += margins(s, x0 + 78, x0 + cell_w - 18, y0 + 30, y0 + cell_h - 52);
    std::string sub =
        std::isfinite(m.mae_opt) ? fmt::format("optimum {:.3g}", m.mae_opt) : std::string();
    if (lo <= hi)
      sub += fmt::format("{}grid {:.3g} to {:.3g} rad", sub.empty() ? "" : ", ", lo, hi);
    else
      sub += fmt::format("{}no result", sub.empty() ? "" : ", ");
    if (n_failed) sub += fmt::format(", {} failed", n_failed);
    script += fmt::format("set title {} noenhanced font ',10' tc rgb '#303030' offset 0,-0.6\n",
                          gnuplot_quote(sub));
    script +=
        fmt::format("set xlabel {} noenhanced font ',11' offset 0,0.3\n", gnuplot_quote(m.x_name));
    script +=
        fmt::format("set ylabel {} noenhanced font ',11' offset 0,0\n", gnuplot_quote(m.y_name));
    script += fmt::format("set xrange [{:.9g}:{:.9g}]\nset yrange [{:.9g}:{:.9g}]\n", ex.front(),
                          ex.back(), ey.front(), ey.back());
    script +=
        log_x ? log_tics("x", ex.front(), ex.back()) : linear_tics("x", ex.front(), ex.back());
    script +=
        log_y ? log_tics("y", ey.front(), ey.back()) : linear_tics("y", ey.front(), ey.back());
    if (k == n - 1)
      script += fmt::format(
          "set colorbox user origin screen {:.5f},{:.5f} size screen {:.5f},{:.5f} front\n"
          "set cblabel 'MAE [rad]' font ',12' offset 0.5,0\nset cbtics font ',10'\n",
          s.x(left + cols * cell_w + 25), s.y(top + rows * cell_h - 60), s.x(28) - s.x(0),
          s.y(top + 60) - s.y(top + rows * cell_h - 60));
    else
      script += "unset colorbox\n";

    std::string plot = fmt::format(
        "plot ${} using 1:2:3:4:5:6:7 with boxxyerror lc palette lw 0.5 fs solid 1.0 border", dc);
    if (n_failed)
      plot += fmt::format(
          ", ${} using 1:2:3:4:5:6 with boxxyerror lc rgb '{}' lw 0.5 fs solid 1.0 border", df,
          kFailedCell);
    plot += fmt::format(
        ", ${0} using 1:2 with points pt 7 ps 1.7 lc rgb 'black'"
        ", ${0} using 1:2 with points pt 7 ps 1.0 lc rgb 'white'",
        dopt);
    script += plot + "\n";
    if (k == 0) script += "unset label\n";
  }
  script += "unset multiplot\n";
  render_png(script, png, s.width, s.height);
}

}  // namespace armfit
