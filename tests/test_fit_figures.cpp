#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/fit_figures.hpp"

using namespace armfit;
namespace fs = std::filesystem;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    // ARMFIT_KEEP_FIGURES=1 keeps the PNGs for looking at them.
    const char* keep = std::getenv("ARMFIT_KEEP_FIGURES");
    if (!(keep && *keep == '1')) {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  }
};

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string head(8, '\0');
  in.read(&head[0], 8);
  return in.gcount() == 8 && head == std::string("\x89PNG\r\n\x1a\n", 8) && fs::file_size(p) > 1000;
}

// Only the figure itself is left in the folder (no temporary script, log or PNG).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// The message of the std::invalid_argument that f throws ("" if it throws none).
template <class F>
std::string invalid_argument_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A damped cosine released from theta0 towards theta_eq [rad].
std::vector<double> swing(const std::vector<double>& t, double theta0, double theta_eq,
                          double omega, double tau, double phase = 0.0) {
  std::vector<double> v(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    v[i] = theta_eq + (theta0 - theta_eq) * std::exp(-t[i] / tau) * std::cos(omega * t[i] + phase);
  return v;
}

FitPanel fake_panel(int experiment, double load, bool held_out, bool with_alt) {
  FitPanel p;
  p.experiment = experiment;
  p.load_kg = load;
  p.held_out = held_out;
  const double duration = experiment == 1 ? 1.0 : 2.0;
  for (double t = 0; t <= duration + 1e-9; t += 0.01) p.t.push_back(t);
  const double deg = M_PI / 180.0;
  const double theta0 = (experiment == 1 ? 60 : experiment == 2 ? 40 : 35) * deg;
  const double eq = (experiment == 1 ? 145 : experiment == 2 ? 95 : 125) * deg;
  const double omega = 2 * M_PI * (1.4 - 0.2 * load);
  const double tau = 0.45 + 0.1 * load;
  p.mean = swing(p.t, theta0, eq, omega, tau);
  p.sd.resize(p.t.size());
  for (std::size_t i = 0; i < p.t.size(); ++i) p.sd[i] = (1.5 + 3.0 * p.t[i] / duration) * deg;
  p.simulated = swing(p.t, theta0, eq + 2 * deg, omega * 1.03, tau * 0.95);
  if (with_alt) p.simulated_alt = swing(p.t, theta0, eq - 6 * deg, omega * 0.9, tau * 1.3);
  double e = 0, ea = 0;
  for (std::size_t i = 0; i < p.t.size(); ++i) {
    e += std::fabs(p.simulated[i] - p.mean[i]);
    if (with_alt) ea += std::fabs(p.simulated_alt[i] - p.mean[i]);
  }
  p.mae = e / static_cast<double>(p.t.size());
  p.mae_alt = with_alt ? ea / static_cast<double>(p.t.size()) : kNaN;
  return p;
}

FitFigure fake_fit(bool with_alt) {
  FitFigure fig;
  fig.title = "P1: measured and simulated elbow angle (fitted to experiments 2 and 3)";
  fig.label = with_alt ? "simulated, after" : "simulated (Table 3 values)";
  fig.label_alt = "simulated, before";
  for (int e = 1; e <= 3; ++e)
    for (int load = 0; load <= 2; ++load) {
      if (e == 1 && load == 2) continue;  // a configuration not recorded
      fig.panels.push_back(fake_panel(e, load, e == 1, with_alt && load != 1));
    }
  return fig;
}

struct Param {
  const char* name;
  double opt, half_width;
};

// 7 parameters -> 21 pairs of 15 x 15 around the optimum: a quadratic bowl whose pair
// (b_arm, k_lim) has a long shallow valley along b_arm + k_lim, the others round-ish.
std::vector<MaeSurface> fake_surfaces() {
  const std::vector<Param> params = {
      {"b_arm [Nms/rad]", 0.42, 0.3}, {"k_m1 [N/m]", 207, 150},   {"k_m2 [N/m]", 126, 100},
      {"b_m1 [Ns/m]", 0.31, 0.25},    {"b_m2 [Ns/m]", 0.55, 0.4}, {"k_lim [Nm/rad]", 0.036, 0.03},
      {"b_lim [Nms/rad]", 0.2, 0.18}};
  const double mae_opt = 0.0213;
  std::vector<MaeSurface> out;
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = i + 1; j < params.size(); ++j) {
      MaeSurface m;
      m.x_name = params[i].name;
      m.y_name = params[j].name;
      m.x_opt = params[i].opt;
      m.y_opt = params[j].opt;
      m.mae_opt = mae_opt;
      for (int k = 0; k < 15; ++k) {
        m.xs.push_back(params[i].opt + params[i].half_width * (k - 7) / 7.0);
        m.ys.push_back(params[j].opt + params[j].half_width * (k - 7) / 7.0);
      }
      const bool valley = i == 0 && j == 5;
      for (int iy = 0; iy < 15; ++iy) {
        std::vector<double> row;
        for (int ix = 0; ix < 15; ++ix) {
          const double u = (ix - 7) / 7.0, v = (iy - 7) / 7.0;
          double q;
          if (valley) {
            const double a = (u + v) / std::sqrt(2.0), b = (u - v) / std::sqrt(2.0);
            q = 0.01 * a * a + 2.0 * b * b;
          } else {
            q = (0.3 + 0.1 * static_cast<double>(i)) * u * u +
                (0.4 + 0.08 * static_cast<double>(j)) * v * v + 0.05 * u * v;
          }
          row.push_back(mae_opt * (1.0 + 6.0 * q));
        }
        m.values.push_back(row);
      }
      if (i == 1 && j == 2) {  // a few failed simulations in one corner
        m.values[0][0] = m.values[0][1] = m.values[1][0] = kNaN;
      }
      out.push_back(m);
    }
  return out;
}

}  // namespace

TEST_CASE("fit figures: plot_fit writes a PNG and no temporary file", "[report]") {
  TempDir dir("armfit_fit_figures_fit");
  const fs::path png = dir.path / "fit.png";
  REQUIRE_NOTHROW(plot_fit(fake_fit(false), png));
  CHECK(is_png(png));
  CHECK(names_in(dir.path) == std::vector<std::string>{"fit.png"});
}

TEST_CASE("fit figures: plot_fit with a second simulated curve on some panels", "[report]") {
  TempDir dir("armfit_fit_figures_alt");
  const fs::path png = dir.path / "fit_alt.png";
  FitFigure fig = fake_fit(true);
  REQUIRE(fig.panels[1].simulated_alt.empty());  // load 1 kg: no second curve
  REQUIRE_FALSE(fig.panels[0].simulated_alt.empty());
  REQUIRE_NOTHROW(plot_fit(fig, png));
  CHECK(is_png(png));
  CHECK(names_in(dir.path) == std::vector<std::string>{"fit_alt.png"});
}

TEST_CASE("fit figures: plot_fit with repeated configurations, no simulation, NaN MAE",
          "[report]") {
  TempDir dir("armfit_fit_figures_repeat");
  const fs::path png = dir.path / "repeat.png";
  FitFigure fig;
  fig.title = "two days";
  fig.panels = {fake_panel(1, 0, false, false), fake_panel(1, 0, true, false)};
  fig.panels[1].simulated.clear();
  fig.panels[1].mae = kNaN;
  REQUIRE_NOTHROW(plot_fit(fig, png));
  CHECK(is_png(png));
  CHECK(names_in(dir.path) == std::vector<std::string>{"repeat.png"});
}

TEST_CASE("fit figures: plot_fit with one panel of NaN samples", "[report]") {
  TempDir dir("armfit_fit_figures_nan");
  const fs::path png = dir.path / "nan.png";
  FitFigure fig;
  fig.title = "one configuration, a failed simulation";
  fig.label = "after";
  fig.label_alt = "before";
  fig.panels = {fake_panel(3, 0.5, true, true)};
  FitPanel& p = fig.panels[0];
  for (std::size_t i = 40; i < 60; ++i) p.mean[i] = p.sd[i] = kNaN;  // a gap in the recording
  for (double& v : p.simulated) v = kNaN;                            // the simulation failed
  p.mae = kNaN;
  REQUIRE_NOTHROW(plot_fit(fig, png));
  CHECK(is_png(png));

  FitFigure empty = fig;  // nothing finite at all
  for (auto* v : {&empty.panels[0].mean, &empty.panels[0].sd, &empty.panels[0].simulated_alt})
    for (double& x : *v) x = kNaN;
  REQUIRE_NOTHROW(plot_fit(empty, dir.path / "empty.png"));
  CHECK(is_png(dir.path / "empty.png"));
  CHECK(names_in(dir.path).size() == 2);
}

TEST_CASE("fit figures: plot_fit rejects bad input naming the panel", "[report]") {
  TempDir dir("armfit_fit_figures_bad");
  const fs::path png = dir.path / "bad.png";
  FitFigure fig = fake_fit(false);
  fig.panels[3].sd.pop_back();  // exp 2, 1 kg
  {
    const std::string msg = invalid_argument_of([&] { plot_fit(fig, png); });
    INFO(msg);
    CHECK(msg.find("panel 3 (exp 2, 1 kg)") != std::string::npos);
    CHECK(msg.find("sd") != std::string::npos);
  }
  fig = fake_fit(false);
  fig.panels[4].simulated_alt = {0.1, 0.2};
  {
    const std::string msg = invalid_argument_of([&] { plot_fit(fig, png); });
    INFO(msg);
    CHECK(msg.find("panel 4 (exp 2, 2 kg)") != std::string::npos);
    CHECK(msg.find("simulated_alt") != std::string::npos);
  }
  fig.panels.clear();
  CHECK_THROWS_AS(plot_fit(fig, png), std::invalid_argument);
  CHECK(names_in(dir.path).empty());
}

TEST_CASE("fit figures: plot_mae_surfaces writes a PNG with NaN cells and no temporary file",
          "[report]") {
  TempDir dir("armfit_fit_figures_mae");
  const fs::path png = dir.path / "mae.png";
  const std::vector<MaeSurface> surfaces = fake_surfaces();
  REQUIRE(surfaces.size() == 21);
  REQUIRE(std::isnan(surfaces[6].values[0][0]));
  REQUIRE_NOTHROW(plot_mae_surfaces("P1: MAE around the optimum", surfaces, png));
  CHECK(is_png(png));
  CHECK(names_in(dir.path) == std::vector<std::string>{"mae.png"});
}

TEST_CASE("fit figures: plot_mae_surfaces with a log grid, a single pair and all-NaN cells",
          "[report]") {
  TempDir dir("armfit_fit_figures_mae_edge");
  MaeSurface m;
  m.x_name = "k_lim [Nm/rad]";
  m.y_name = "b_lim [Nms/rad]";
  for (int k = 0; k < 9; ++k) m.xs.push_back(1e-6 * std::pow(10.0, k * 0.75));  // geometric
  m.ys = {0.1, 0.2, 0.3};
  m.x_opt = 1e-3;
  m.y_opt = 0.2;
  m.mae_opt = 0.03;
  for (double y : m.ys) {
    std::vector<double> row;
    for (double x : m.xs)
      row.push_back(0.03 + 0.01 * std::pow(std::log10(x) + 3, 2) + (y - 0.2) * (y - 0.2));
    m.values.push_back(row);
  }
  m.values[2][8] = kNaN;
  REQUIRE_NOTHROW(plot_mae_surfaces("one pair", {m}, dir.path / "one.png"));
  CHECK(is_png(dir.path / "one.png"));

  MaeSurface failed = m;
  for (auto& row : failed.values)
    for (double& v : row) v = kNaN;
  failed.mae_opt = kNaN;
  REQUIRE_NOTHROW(plot_mae_surfaces("all failed", {failed}, dir.path / "failed.png"));
  CHECK(is_png(dir.path / "failed.png"));
  CHECK(names_in(dir.path).size() == 2);
}

TEST_CASE("fit figures: plot_mae_surfaces rejects bad input naming the pair", "[report]") {
  TempDir dir("armfit_fit_figures_mae_bad");
  const fs::path png = dir.path / "bad.png";
  std::vector<MaeSurface> surfaces = fake_surfaces();
  surfaces[2].values[4].pop_back();  // b_arm vs b_m1
  {
    const std::string msg = invalid_argument_of([&] { plot_mae_surfaces("bad", surfaces, png); });
    INFO(msg);
    CHECK(msg.find("pair 2 (b_arm [Nms/rad] vs b_m1 [Ns/m])") != std::string::npos);
    CHECK(msg.find("values[4]") != std::string::npos);
  }
  surfaces = fake_surfaces();
  surfaces[5].values.pop_back();
  {
    const std::string msg = invalid_argument_of([&] { plot_mae_surfaces("bad", surfaces, png); });
    INFO(msg);
    CHECK(msg.find("pair 5") != std::string::npos);
    CHECK(msg.find("rows") != std::string::npos);
  }
  surfaces = fake_surfaces();
  std::swap(surfaces[0].xs[3], surfaces[0].xs[4]);
  {
    const std::string msg = invalid_argument_of([&] { plot_mae_surfaces("bad", surfaces, png); });
    INFO(msg);
    CHECK(msg.find("pair 0") != std::string::npos);
    CHECK(msg.find("increasing") != std::string::npos);
  }
  CHECK_THROWS_AS(plot_mae_surfaces("none", {}, png), std::invalid_argument);
  CHECK(names_in(dir.path).empty());
}
