// Plain t,theta CSV recordings.
#include "recordings/angle_csv.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>
#include <cmath>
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

namespace {

struct ColumnName {
  std::string base;            // lower case, unit removed
  std::optional<double> unit;  // seconds or radians per unit, from the name
  bool is_time_unit = false;   // the unit is a time unit
};

std::string lower(std::string_view s) {
  std::string o(s);
  for (char& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

/// "Time (s)" -> {time, 1}, "t_ms" -> {t, 0.001}, "angle_deg" -> {angle, pi/180}.
ColumnName parse_column_name(std::string_view cell) {
  static const std::pair<const char*, double> time_units[] = {{"s", 1.0}, {"sec", 1.0}, {"ms", 1e-3}, {"us", 1e-6}};
  static const std::pair<const char*, double> angle_units[] = {{"rad", 1.0}, {"deg", M_PI / 180}, {"degrees", M_PI / 180}};
  ColumnName c;
  std::string n = lower(csv_detail::trim(cell));
  std::string unit;
  if (!n.empty() && (n.back() == ')' || n.back() == ']')) {
    const char open = n.back() == ')' ? '(' : '[';
    if (const std::size_t o = n.rfind(open); o != std::string::npos) {
      unit = std::string(csv_detail::trim(std::string_view(n).substr(o + 1, n.size() - o - 2)));
      n = std::string(csv_detail::trim(std::string_view(n).substr(0, o)));
    }
  } else if (const std::size_t u = n.rfind('_'); u != std::string::npos) {
    const std::string tail = n.substr(u + 1);
    for (const auto& [name, f] : time_units)
      if (tail == name) unit = tail;
    for (const auto& [name, f] : angle_units)
      if (tail == name) unit = tail;
    if (!unit.empty()) n = n.substr(0, u);
  }
  c.base = n;
  for (const auto& [name, f] : time_units)
    if (unit == name) c.unit = f, c.is_time_unit = true;
  for (const auto& [name, f] : angle_units)
    if (unit == name) c.unit = f;
  return c;
}

bool is_time_name(const std::string& b) { return b == "t" || b == "time" || b == "timestamp"; }
bool is_angle_name(const std::string& b) {
  return b == "theta" || b == "angle" || b == "elbow" || b == "elbow_angle" || b == "elbow_flex" ||
         b == "elbow_flexion" || b == "flexion";
}

std::string list_cells(const std::vector<std::string_view>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size() && i < 12; ++i) out += (i ? ", " : "") + quote(cells[i]);
  if (cells.size() > 12) out += fmt::format(" and {} more", cells.size() - 12);
  return out;
}

/// The header's time and angle columns (index, unit) for `columns`, or why not.
struct HeaderChoice {
  std::size_t time = 0, angle = 0;
  double time_unit = 1, angle_unit = 1;
  std::string error;  // empty: found
};

HeaderChoice choose_columns(const std::vector<std::string_view>& cells, const AngleColumns& columns) {
  HeaderChoice h;
  const auto pick = [&](const std::string& named, bool time) -> std::optional<std::size_t> {
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (!named.empty()) {
        if (csv_detail::trim(cells[i]) == named) found.push_back(i);
        continue;
      }
      const ColumnName c = parse_column_name(cells[i]);
      if (time ? is_time_name(c.base) && (!c.unit || c.is_time_unit)
               : is_angle_name(c.base) && (!c.unit || !c.is_time_unit))
        found.push_back(i);
    }
    const char* what = time ? "time" : "angle";
    if (found.size() == 1) return found[0];
    if (found.empty()) {
      h.error = named.empty()
                    ? fmt::format("no {} column among {} (name it in the subject file: columns: {{time: NAME, "
                                  "angle: NAME}})",
                                  what, list_cells(cells))
                    : fmt::format("no column {} (the subject file's columns.{}) among {}", quote(named), what,
                                  list_cells(cells));
    } else {
      std::vector<std::string_view> c;
      for (std::size_t i : found) c.push_back(cells[i]);
      h.error = fmt::format("{} columns could be the {}: {} (name one in the subject file: columns: {{{}: NAME}})",
                            found.size(), what, list_cells(c), what);
    }
    return std::nullopt;
  };
  const auto t = pick(columns.time, true);
  if (!t) return h;
  const auto a = pick(columns.angle, false);
  if (!a) return h;
  if (*t == *a) {
    h.error = fmt::format("the time and the angle are the same column {}", quote(cells[*t]));
    return h;
  }
  h.time = *t;
  h.angle = *a;
  const ColumnName tc = parse_column_name(cells[*t]), ac = parse_column_name(cells[*a]);
  h.time_unit = columns.time_unit_s ? *columns.time_unit_s : tc.is_time_unit && tc.unit ? *tc.unit : 1.0;
  h.angle_unit = columns.angle_unit_rad ? *columns.angle_unit_rad : !ac.is_time_unit && ac.unit ? *ac.unit : 1.0;
  return h;
}

/// The header line of an angle CSV (after comments and blank lines), split; false: none.
bool header_cells(std::string_view text, std::size_t& pos, int& ln, std::string_view& line,
                  std::vector<std::string_view>& cells) {
  while (csv_detail::next_line(text, pos, line)) {
    ++ln;
    if (is_blank(line)) continue;
    if (csv_detail::trim(line)[0] == '#') continue;
    split(line, cells);
    return true;
  }
  return false;
}

}  // namespace

bool looks_like_angle_csv(std::string_view text, const AngleColumns& columns) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t pos = 0;
  int ln = 0;
  std::string_view line;
  std::vector<std::string_view> cells;
  if (!header_cells(text, pos, ln, line, cells) || cells.size() < 2) return false;
  return choose_columns(cells, columns).error.empty();
}

AngleRecording read_angle_csv(const std::filesystem::path& file, const AngleColumns& columns) {
  const std::string text = csv_detail::read_text_file(file);
  return parse_angle_csv(text, file.string(), columns);
}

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

AngleRecording parse_angle_csv(std::string_view raw, const std::string& file, const AngleColumns& columns) {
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
  if (!header_cells(text, pos, ln, line, cells)) fail(0, "", "no header line \"t,theta\" (only comments)");
  const int header_line = ln;
  {
    double v = 0;
    if (!cells.empty() && csv_detail::parse_number(cells[0], v) != Number::not_a_number) {
      fail(ln, "", fmt::format("missing header: expected a header naming the time and angle columns (e.g. \"t,theta\") "
                               "before the first sample, got {}",
                               unpadded(line)));
    }
  }
  const bool legacy = columns.empty() && cells.size() == 2 && cells[0] == "t" && cells[1] == "theta";
  const HeaderChoice h = legacy ? HeaderChoice{} : choose_columns(cells, columns);
  if (!legacy && !h.error.empty()) fail(ln, "", h.error);
  const std::size_t ti = legacy ? 0 : h.time, ai = legacy ? 1 : h.angle;
  const std::size_t width = cells.size();
  rec.release_at_zero = legacy;
  rec.time_column = std::string(cells[ti]);
  rec.angle_column = std::string(cells[ai]);
  rec.time_unit_s = legacy ? 1.0 : h.time_unit;
  rec.angle_unit_rad = legacy ? 1.0 : h.angle_unit;
  const std::string tf = rec.time_column, af = rec.angle_column;
  const std::string header_form = legacy ? "t,theta" : fmt::format("the header's {} columns", width);

  const auto number = [&](std::string_view cell, const std::string& field) {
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

  double prev_raw = 0;
  while (csv_detail::next_line(text, pos, line)) {
    ++ln;
    if (is_blank(line)) continue;
    if (csv_detail::trim(line)[0] == '#') fail(ln, "", "a '#' comment line is allowed only before the header");
    split(line, cells);
    if (cells.size() < width && cells.size() <= std::max(ti, ai))
      fail(ln, "", fmt::format("too few cells: {} of {} ({})", cells.size(), width, header_form));
    if (cells.size() > width) fail(ln, "", fmt::format("too many cells: {} (expected {}: {})", cells.size(), width, header_form));
    const double t_raw = number(cells[ti], tf);
    const double t = t_raw * rec.time_unit_s;
    const double theta = number(cells[ai], af) * rec.angle_unit_rad;
    if (!rec.t.empty()) {
      if (t == rec.t.back()) fail(ln, tf, fmt::format("{} = {} given twice (first on line {})", tf, t_raw, rec.line.back()));
      if (t < rec.t.back()) fail(ln, tf, fmt::format("{} = {} after {} = {} ({} must increase)", tf, t_raw, tf, prev_raw, tf));
    }
    prev_raw = t_raw;
    if (!(std::abs(theta) <= two_pi)) {
      fail(ln, af,
           rec.angle_unit_rad == 1.0
               ? fmt::format("{} is not an elbow angle in radians (|{}| > 2 pi; degrees? then name the column {}_deg "
                             "or set columns.angle_unit: deg in the subject file)",
                             quote(cells[ai]), af, af)
               : fmt::format("{} is more than a full turn: not an elbow angle", quote(cells[ai])));
    }
    rec.t.push_back(t);
    rec.theta.push_back(theta);
    rec.line.push_back(ln);
  }

  const std::size_t n = rec.t.size();
  if (n == 0) fail(header_line, "", "no samples after the header (at least 2 are needed)");
  if (n == 1) fail(rec.line[0], "", "only 1 sample (at least 2 are needed)");
  if (legacy && rec.t.back() < 0) {
    fail(rec.line.back(), "t", fmt::format("no sample at or after t = 0 (the release); the last is t = {}", rec.t.back()));
  }
  rec.rate_hz = uniform_grid_rate(rec.t, rec.line, file, tf);
  return rec;
}

}  // namespace armfit
