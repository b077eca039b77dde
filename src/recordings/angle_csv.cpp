// Plain t,theta CSV recordings.
#include "recordings/angle_csv.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "recordings/vicon_csv.hpp"  // csv_detail

namespace armfit {
namespace {

using csv_detail::is_blank;
using csv_detail::Number;
using csv_detail::quote;

constexpr double spacing_tolerance = 1e-6;  // relative to the median step
constexpr double two_pi = 6.283185307179586;

/// The cells of a line, trimmed, without trailing empty cells.
void split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(csv_detail::trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
}

std::string unpadded(std::string_view line) {
  std::size_t e = line.size();
  while (e > 0 && (line[e - 1] == ',' || line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
  return quote(csv_detail::trim(line.substr(0, e)));
}

}  // namespace

double uniform_grid_rate(const std::vector<double>& t, const std::vector<int>& line, const std::string& file,
                         const std::string& field, double time_rounding_s) {
  const std::size_t n = t.size();
  if (n < 2 || line.size() != n) {
    throw std::invalid_argument(fmt::format("uniform_grid_rate: {} times and {} lines (at least 2 of each needed)", n,
                                            line.size()));
  }
  const auto fail = [&](int ln, std::string reason) { throw InputError(file, ln, field, std::move(reason)); };
  std::vector<double> steps(n - 1);
  for (std::size_t i = 1; i < n; ++i) steps[i - 1] = t[i] - t[i - 1];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double step = sorted[sorted.size() / 2];
  // A step of m > 1 spacings is a hole (rows deleted): kept, and reported by the trial's
  // quality control when it lies inside the analysis window, like deleted Vicon rows.
  double spacings = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double m = std::max(1.0, std::round(steps[i] / step));
    // A hole longer than a million samples is no hole in one recording (and would make the
    // grid of the trial unbounded).
    if (!(m <= 1e6)) {
      fail(line[i + 1], fmt::format("{} = {} jumps {:.9g} s after the previous sample, more than a million times the "
                                    "usual step of {:.9g} s: not one recording",
                                    field, t[i + 1], steps[i], step));
    }
    spacings += m;
    if (std::abs(steps[i] - m * step) > std::max(spacing_tolerance * m * step, time_rounding_s)) {
      fail(line[i + 1], fmt::format("non-uniform spacing: {} = {} is {:.9g} s after the previous sample, the usual step "
                                    "is {:.9g} s",
                                    field, t[i + 1], steps[i], step));
    }
  }
  const double rate = spacings / (t.back() - t.front());
  if (!(rate >= csv_detail::min_rate_hz && rate <= csv_detail::max_rate_hz)) {
    fail(line[1], fmt::format("samples {:.9g} s apart are a rate of {:.9g} Hz, outside {} to {} Hz (is {} in seconds?)",
                              step, rate, csv_detail::min_rate_hz, csv_detail::max_rate_hz, field));
  }
  return rate;
}

AngleRecording read_angle_csv(const std::filesystem::path& file) {
  const std::string text = csv_detail::read_text_file(file);
  return parse_angle_csv(text, file.string());
}

AngleRecording parse_angle_csv(std::string_view raw, const std::string& file) {
  const std::string_view text = csv_detail::checked_text(raw, file);
  const auto fail = [&file](int line, std::string field, std::string reason) {
    throw InputError(file, line, std::move(field), std::move(reason));
  };
  AngleRecording rec;
  rec.file = file;
  std::vector<std::string_view> cells;
  std::size_t pos = 0;
  int ln = 0;
  std::string_view line;

  // Header, after blank lines and '#' comments.
  int header_line = 0;
  while (csv_detail::next_line(text, pos, line)) {
    ++ln;
    if (is_blank(line)) continue;
    const std::string_view t = csv_detail::trim(line);
    if (t[0] == '#') continue;
    split(line, cells);
    if (cells.size() == 2 && cells[0] == "t" && cells[1] == "theta") {
      header_line = ln;
      break;
    }
    double v = 0;
    if (!cells.empty() && csv_detail::parse_number(cells[0], v) != Number::not_a_number) {
      fail(ln, "", fmt::format("missing header: expected \"t,theta\" before the first sample, got {}", unpadded(line)));
    }
    fail(ln, "", fmt::format("expected the header \"t,theta\", got {}", unpadded(line)));
  }
  if (header_line == 0) fail(0, "", "no header line \"t,theta\" (only comments)");

  const auto number = [&](std::string_view cell, const char* field) {
    double v = 0;
    switch (csv_detail::parse_number(cell, v)) {
      case Number::ok: break;
      case Number::not_a_number:
        fail(ln, field, cell.empty() ? std::string("missing value") : fmt::format("expected a number, got {}", quote(cell)));
        break;
      case Number::not_finite: fail(ln, field, fmt::format("expected a finite number, got {}", quote(cell))); break;
      case Number::out_of_range: fail(ln, field, fmt::format("number {} is out of range", quote(cell))); break;
    }
    return v;
  };

  while (csv_detail::next_line(text, pos, line)) {
    ++ln;
    if (is_blank(line)) continue;
    if (csv_detail::trim(line)[0] == '#') fail(ln, "", "a '#' comment line is allowed only before the header");
    split(line, cells);
    if (cells.size() < 2) fail(ln, "", fmt::format("too few cells: {} of 2 (t,theta)", cells.size()));
    if (cells.size() > 2) fail(ln, "", fmt::format("too many cells: {} (expected 2: t,theta)", cells.size()));
    const double t = number(cells[0], "t");
    const double theta = number(cells[1], "theta");
    if (!rec.t.empty()) {
      const double prev = rec.t.back();
      if (t == prev) fail(ln, "t", fmt::format("t = {} given twice (first on line {})", t, rec.line.back()));
      if (t < prev) fail(ln, "t", fmt::format("t = {} after t = {} (t must increase)", t, prev));
    }
    if (!(std::abs(theta) <= two_pi)) {
      fail(ln, "theta", fmt::format("{} is not an elbow angle in radians (|theta| > 2 pi; degrees?)", quote(cells[1])));
    }
    rec.t.push_back(t);
    rec.theta.push_back(theta);
    rec.line.push_back(ln);
  }

  const std::size_t n = rec.t.size();
  if (n == 0) fail(header_line, "", "no samples after the header (at least 2 are needed)");
  if (n == 1) fail(rec.line[0], "", "only 1 sample (at least 2 are needed)");

  rec.rate_hz = uniform_grid_rate(rec.t, rec.line, file, "t");
  if (rec.t.back() < 0) {
    fail(rec.line.back(), "t", fmt::format("no sample at or after t = 0 (the release); the last is t = {}", rec.t.back()));
  }
  return rec;
}

}  // namespace armfit
