// Vicon Nexus CSV: the Trajectories section in, and out. One pass over the text with
// string_views and std::from_chars; the only allocations while reading data lines are the
// growth of the result vectors (reserved up front) and of one reused vector of cells.
#include "recordings/vicon_csv.hpp"

#include "io/text_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace armfit {

namespace fs = std::filesystem;

namespace csv_detail {

std::string read_text_file(const fs::path& file) {
  std::string text = armfit::read_text_file(file, max_recording_file_bytes, "a recording");
  if (text.empty()) throw InputError(file.string(), 0, "", "file is empty");
  return text;
}

std::string_view checked_text(std::string_view text, const std::string& file) {
  const std::size_t n = text.size();
  text = checked_utf8_text(text, file);
  if (text.find_first_not_of(" \t,\r\n") == std::string_view::npos) {
    throw InputError(file, 0, "", n == 0 ? "file is empty" : "file is empty (only blank lines)");
  }
  return text;
}

bool next_line(std::string_view text, std::size_t& pos, std::string_view& line) {
  if (pos >= text.size()) return false;
  const char* b = text.data() + pos;
  const std::size_t rest = text.size() - pos;
  const void* nl = std::memchr(b, '\n', rest);
  std::size_t len = nl != nullptr ? static_cast<std::size_t>(static_cast<const char*>(nl) - b) : rest;
  std::size_t skip = nl != nullptr ? 1 : 0;
  if (const void* cr = std::memchr(b, '\r', len); cr != nullptr) {
    const auto at = static_cast<std::size_t>(static_cast<const char*>(cr) - b);
    if (at + 1 == len && nl != nullptr) {  // CRLF
      len = at;
      skip = 2;
    } else {  // a lone CR ends the line
      len = at;
      skip = 1;
    }
  }
  line = std::string_view(b, len);
  pos += len + skip;
  return true;
}

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

bool is_blank(std::string_view line) {
  for (const char c : line) {
    if (c != ',' && c != ' ' && c != '\t') return false;
  }
  return true;
}

std::string quote(std::string_view s) {
  constexpr std::size_t max_len = 40;
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size() && i < max_len; ++i) {
    const char c = s[i];
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  if (s.size() > max_len) out += "...";
  return out + "\"";
}

Number parse_number(std::string_view cell, double& value) {
  const char* b = cell.data();
  const char* e = b + cell.size();
  if (b != e && *b == '+') {
    ++b;
    if (b == e || *b == '+' || *b == '-') return Number::not_a_number;
  }
  if (b == e) return Number::not_a_number;
  const auto r = std::from_chars(b, e, value);
  if (r.ptr != e) return Number::not_a_number;
  if (r.ec == std::errc::result_out_of_range) return Number::out_of_range;
  if (r.ec != std::errc()) return Number::not_a_number;
  if (!std::isfinite(value)) return Number::not_finite;
  return Number::ok;
}

}  // namespace csv_detail

namespace {

using csv_detail::is_blank;
using csv_detail::next_line;
using csv_detail::Number;
using csv_detail::quote;
using csv_detail::trim;

constexpr double max_coordinate_m = 100;  // beyond this a coordinate is a unit or data error
constexpr const char* axis_name[3] = {"X", "Y", "Z"};

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

/// The cells of a line, trimmed, into a reused vector (no allocation once it is big enough).
void split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(trim(line.substr(start)));
      return;
    }
    cells.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

/// Drops trailing empty cells (the padding of a header line).
void drop_trailing_empty(std::vector<std::string_view>& cells) {
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
}

/// A header line without its padding, for messages and section names.
std::string_view unpadded(std::string_view line) {
  std::size_t e = line.size();
  while (e > 0 && (line[e - 1] == ',' || line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
  return trim(line.substr(0, e));
}

class Parser : csv_detail::LineCursor {
 public:
  Parser(std::string_view text, const std::string& file) : LineCursor(text, file) {}

  MarkerData parse() {
    std::vector<std::string> others;  // names of the other sections, for the message
    int trajectories_line = 0;
    int unseparated = 0;  // a "Trajectories" line inside another section
    MarkerData m;
    std::string_view line;
    while (next(line)) {
      if (is_blank(line)) continue;
      const std::string_view name = unpadded(line);
      if (iequals(name, "Trajectories")) {
        if (trajectories_line != 0) {
          fail(line_no_, "", fmt::format("a second Trajectories section (the first starts on line {})",
                                         trajectories_line));
        }
        trajectories_line = line_no_;
        m = trajectories();
        continue;
      }
      others.push_back(name.find(',') == std::string_view::npos && name.size() <= 40 ? std::string(name)
                                                                                      : quote(name));
      while (next(line) && !is_blank(line)) {
        if (unseparated == 0 && iequals(unpadded(line), "Trajectories")) unseparated = line_no_;
      }
    }
    if (trajectories_line == 0) {
      std::string found = others.empty() ? "none" : "";
      for (std::size_t i = 0; i < others.size() && i < 10; ++i) found += (i ? ", " : "") + others[i];
      if (others.size() > 10) found += ", ...";
      std::string reason = fmt::format("no Trajectories section (sections found: {})", found);
      if (unseparated != 0) {
        reason += fmt::format("; line {} reads \"Trajectories\" but a section must start after a blank line",
                              unseparated);
      }
      fail(0, "", reason);
    }
    return m;
  }

 private:
  /// The next line of the Trajectories header; `what` names it for the message when the
  /// section ends first.
  std::string_view header_line(const char* what) {
    std::string_view line;
    if (!next(line)) {
      fail(line_no_, "", fmt::format("truncated: the Trajectories header ends before the {} line (end of file)", what));
    }
    if (is_blank(line)) {
      fail(line_no_, "", fmt::format("truncated: the Trajectories header ends before the {} line (blank line)", what));
    }
    return line;
  }

  /// Reads the section after its name line, up to and including the blank line that ends it.
  MarkerData trajectories() {
    MarkerData m;
    m.file = file_;
    std::vector<std::string_view> cells;

    // Frame rate.
    std::string_view line = header_line("frame rate");
    split(line, cells);
    drop_trailing_empty(cells);
    {
      const std::string_view cell = cells.empty() ? std::string_view() : cells[0];
      double rate = 0;
      if (csv_detail::parse_number(cell, rate) != Number::ok || !(rate > 0)) {
        fail(line_no_, "frame rate", fmt::format("expected a positive number of frames per second, got {}", quote(cell)));
      }
      if (cells.size() > 1) {
        fail(line_no_, "frame rate", fmt::format("expected only the rate on its line, got {}", quote(unpadded(line))));
      }
      if (!(rate >= csv_detail::min_rate_hz && rate <= csv_detail::max_rate_hz)) {
        fail(line_no_, "frame rate",
             fmt::format("{} frames per second is outside {} to {} (a frame rate typed wrong?)", quote(cell),
                         csv_detail::min_rate_hz, csv_detail::max_rate_hz));
      }
      m.rate_hz = rate;
    }

    // Marker names, each over the X column of its triple.
    line = header_line("marker names");
    split(line, cells);
    drop_trailing_empty(cells);
    if (!cells.empty() && iequals(cells[0], "Frame")) {
      fail(line_no_, "marker names", "expected the marker names line (,,Subject:Marker,,,...), got the column line");
    }
    for (std::size_t j = 0; j < 2 && j < cells.size(); ++j) {
      if (!cells[j].empty()) {
        fail(line_no_, "marker names",
             fmt::format("column {} (under {}) must be empty, got {}", j + 1, j == 0 ? "Frame" : "Sub Frame",
                         quote(cells[j])));
      }
    }
    std::vector<std::size_t> name_column;
    for (std::size_t j = 2; j < cells.size(); ++j) {
      const std::string_view cell = cells[j];
      if (cell.empty()) continue;
      if ((j - 2) % 3 != 0) {
        fail(line_no_, "marker names",
             fmt::format("{} in column {} is not on the X column of an X,Y,Z triple (columns 3, 6, 9, ...)",
                         quote(cell), j + 1));
      }
      const std::size_t k = (j - 2) / 3;
      if (k != m.names.size()) {
        fail(line_no_, "marker names",
             fmt::format("columns {}-{} have no marker name (a name belongs over every X,Y,Z triple)",
                         3 * m.names.size() + 3, 3 * m.names.size() + 5));
      }
      const std::size_t colon = cell.rfind(':');
      const std::string_view prefix = colon == std::string_view::npos ? std::string_view() : trim(cell.substr(0, colon));
      const std::string_view name = colon == std::string_view::npos ? cell : trim(cell.substr(colon + 1));
      if (name.empty()) {
        fail(line_no_, "marker names", fmt::format("{} in column {} has no marker name after the prefix", quote(cell), j + 1));
      }
      for (std::size_t i = 0; i < m.names.size(); ++i) {
        if (m.names[i] == name) {
          fail(line_no_, "marker names",
               fmt::format("duplicated marker name {} (columns {} and {})", quote(name), name_column[i] + 1, j + 1));
        }
      }
      if (m.names.empty()) m.subject_prefix = std::string(prefix);
      m.names.emplace_back(name);
      name_column.push_back(j);
    }
    const std::size_t n = m.names.size();
    if (n == 0) fail(line_no_, "marker names", "no marker names");

    // Column line.
    line = header_line("column");
    split(line, cells);
    drop_trailing_empty(cells);
    if (cells.size() < 2 || !iequals(cells[0], "Frame") || !iequals(cells[1], "Sub Frame")) {
      fail(line_no_, "", fmt::format("expected the column line to start \"Frame,Sub Frame\", got {}", quote(unpadded(line))));
    }
    for (std::size_t j = 2; j < cells.size(); ++j) {
      const char* want = axis_name[(j - 2) % 3];
      if (!iequals(cells[j], want)) {
        fail(line_no_, "column line", fmt::format("column {}: expected {}, got {}", j + 1, want, quote(cells[j])));
      }
    }
    if (cells.size() - 2 != 3 * n) {
      fail(line_no_, "column line",
           fmt::format("{} X,Y,Z columns for {} marker names (expected {})", cells.size() - 2, n, 3 * n));
    }
    const std::size_t ncols = 2 + 3 * n;

    // Units, per column.
    line = header_line("units");
    const int units_line = line_no_;
    split(line, cells);
    drop_trailing_empty(cells);
    if (!cells.empty() && !cells[0].empty()) {
      fail(line_no_, "", fmt::format("expected the units line (,,mm,mm,mm,...), got {}", quote(unpadded(line))));
    }
    if (cells.size() > 1 && !cells[1].empty()) {
      fail(line_no_, "", fmt::format("column 2 of the units line (under Sub Frame) must be empty, got {}", quote(cells[1])));
    }
    std::vector<double> divisor(3 * n);  // file unit -> m
    for (std::size_t c = 0; c < 3 * n; ++c) {
      const std::string_view unit = 2 + c < cells.size() ? cells[2 + c] : std::string_view();
      if (unit == "mm") {
        divisor[c] = 1000;
      } else if (unit == "cm") {
        divisor[c] = 100;
      } else if (unit == "m") {
        divisor[c] = 1;
      } else {
        fail(line_no_, field(m, c),
             unit.empty() ? std::string("no unit (expected mm, cm or m)")
                          : fmt::format("unknown unit {} (expected mm, cm or m)", quote(unit)));
      }
    }
    if (cells.size() > ncols) {
      fail(line_no_, "", fmt::format("unit {} in column {} is beyond the {} columns of the header",
                                     quote(cells[ncols]), ncols + 1, ncols));
    }

    // Data lines, up to a blank line or the end of the file.
    {
      std::size_t q = pos_, count = 0;
      std::string_view l;
      while (next_line(text_, q, l) && !is_blank(l)) ++count;
      m.frame.reserve(count);
      m.line.reserve(count);
      m.xyz.assign(n, {});
      for (auto& v : m.xyz) v.reserve(count);
    }
    cells.reserve(ncols + 8);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    while (next(line) && !is_blank(line)) {
      split(line, cells);
      const int ln = line_no_;
      if (const std::string_view first = cells[0];
          !first.empty() && std::all_of(cells.begin() + 1, cells.end(), [](std::string_view c) { return c.empty(); })) {
        long f = 0;
        const auto r = std::from_chars(first.data(), first.data() + first.size(), f);
        if (r.ec != std::errc() || r.ptr != first.data() + first.size()) {
          fail(ln, "Frame", fmt::format("expected a whole frame number, got {} (is the blank line before a new "
                                        "section missing?)", quote(first)));
        }
      }
      if (cells.size() < ncols) {
        std::size_t q = pos_;
        std::string_view l;
        const bool last = !next_line(text_, q, l) || is_blank(l);
        fail(ln, "", last ? fmt::format("truncated: {} of {} cells", cells.size(), ncols)
                          : fmt::format("too few cells: {} of {} (a gap is written as empty cells, not left out)",
                                        cells.size(), ncols));
      }
      for (std::size_t j = ncols; j < cells.size(); ++j) {
        if (!cells[j].empty()) {
          fail(ln, "", fmt::format("too many cells: cell {} is {}, beyond the {} columns of the header", j + 1,
                                   quote(cells[j]), ncols));
        }
      }

      long frame = 0;
      {
        const std::string_view cell = cells[0];
        const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), frame);
        if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size()) {
          fail(ln, "Frame", fmt::format("expected a whole frame number, got {}", quote(cell)));
        }
        if (!m.frame.empty()) {
          const long prev = m.frame.back();
          if (frame == prev) fail(ln, "Frame", fmt::format("frame {} given twice (first on line {})", frame, m.line.back()));
          if (frame < prev) fail(ln, "Frame", fmt::format("frame {} after frame {} (frames must increase)", frame, prev));
        }
      }
      if (!cells[1].empty()) {
        double sub = 0;
        if (csv_detail::parse_number(cells[1], sub) != Number::ok || sub != 0) {
          fail(ln, "Sub Frame", fmt::format("expected 0 or nothing (sub-frames are not supported), got {}", quote(cells[1])));
        }
      }

      for (std::size_t k = 0; k < n; ++k) {
        const std::string_view* c = &cells[2 + 3 * k];
        const int empty = int(c[0].empty()) + int(c[1].empty()) + int(c[2].empty());
        if (empty == 3) {
          m.xyz[k].push_back({nan, nan, nan});
          continue;
        }
        if (empty != 0) fail(ln, m.names[k], partial_gap(c));
        Point3 p;
        for (std::size_t d = 0; d < 3; ++d) {
          double v = 0;
          switch (csv_detail::parse_number(c[d], v)) {
            case Number::ok: break;
            case Number::not_a_number:
              fail(ln, field(m, 3 * k + d), fmt::format("expected a number, got {}", quote(c[d])));
            case Number::not_finite:
              fail(ln, field(m, 3 * k + d), fmt::format("expected a finite number, got {}", quote(c[d])));
            case Number::out_of_range:
              fail(ln, field(m, 3 * k + d), fmt::format("number {} is out of range", quote(c[d])));
          }
          v /= divisor[3 * k + d];
          if (!(std::abs(v) <= max_coordinate_m)) {
            fail(ln, field(m, 3 * k + d),
                 fmt::format("{} is not a plausible position (more than {} m from the origin; wrong unit?)",
                             quote(c[d]), max_coordinate_m));
          }
          p[d] = v;
        }
        m.xyz[k].push_back(p);
      }
      m.frame.push_back(frame);
      m.line.push_back(ln);
    }
    if (m.frame.empty()) fail(units_line, "", "the Trajectories section has no data lines after the units line");
    return m;
  }

  /// "ElbIn Y" for column c of the X,Y,Z columns.
  static std::string field(const MarkerData& m, std::size_t c) {
    return m.names[c / 3] + " " + axis_name[c % 3];
  }

  static std::string partial_gap(const std::string_view* c) {
    std::string empty, given;
    for (std::size_t d = 0; d < 3; ++d) {
      std::string& s = c[d].empty() ? empty : given;
      if (!s.empty()) s += " and ";
      s += axis_name[d];
    }
    return fmt::format("{} empty but {} given (a gap leaves all of X, Y, Z empty)", empty, given);
  }
};

}  // namespace

MarkerData read_vicon_csv(const fs::path& file) {
  const std::string text = csv_detail::read_text_file(file);
  return parse_vicon_csv(text, file.string());
}

MarkerData parse_vicon_csv(std::string_view text, const std::string& file) {
  return Parser(csv_detail::checked_text(text, file), file).parse();
}

std::string format_vicon_csv(const MarkerData& m) {
  const auto invalid = [](const std::string& what) { throw std::invalid_argument("format_vicon_csv: " + what); };
  if (const std::string why = unwritable_reason(m, ",:"); !why.empty()) invalid(why);
  if (!std::isfinite(m.rate_hz) || !(m.rate_hz > 0)) invalid(fmt::format("frame rate {} is not a positive number", m.rate_hz));
  const std::size_t n = m.names.size(), frames = m.frame.size();

  fmt::memory_buffer out;
  out.reserve(64 + frames * (12 + n * 3 * 12));
  const auto put = std::back_inserter(out);
  fmt::format_to(put, "Trajectories\r\n{}\r\n,,", m.rate_hz);
  for (const std::string& name : m.names) {
    if (!m.subject_prefix.empty()) fmt::format_to(put, "{}:", m.subject_prefix);
    fmt::format_to(put, "{},,,", name);
  }
  out.resize(out.size() - 1);  // 2 + 3n cells
  fmt::format_to(put, "\r\nFrame,Sub Frame");
  for (std::size_t k = 0; k < n; ++k) fmt::format_to(put, ",X,Y,Z");
  fmt::format_to(put, "\r\n,");
  for (std::size_t k = 0; k < n; ++k) fmt::format_to(put, ",mm,mm,mm");
  fmt::format_to(put, "\r\n");
  for (std::size_t f = 0; f < frames; ++f) {
    fmt::format_to(put, "{},0", m.frame[f]);
    for (std::size_t k = 0; k < n; ++k) {
      const Point3& p = m.xyz[k][f];
      const int nans = int(std::isnan(p[0])) + int(std::isnan(p[1])) + int(std::isnan(p[2]));
      if (nans == 3) {
        fmt::format_to(put, ",,,");
        continue;
      }
      for (const double v : p) {  // finite, within 100 m: unwritable_reason
        // v in units of 0.1 um, written as mm with 4 decimals (exact integer arithmetic:
        // {:.4f} on v * 1000 gives the same digits but is several times slower).
        const long long q = std::llround(v * 1e7);
        const unsigned long long a = static_cast<unsigned long long>(q < 0 ? -q : q);
        out.push_back(',');
        if (q < 0) out.push_back('-');
        const fmt::format_int whole(a / 10000);
        out.append(whole.data(), whole.data() + whole.size());
        const auto frac = static_cast<unsigned>(a % 10000);
        const char digits[5] = {'.', static_cast<char>('0' + frac / 1000), static_cast<char>('0' + frac / 100 % 10),
                                static_cast<char>('0' + frac / 10 % 10), static_cast<char>('0' + frac % 10)};
        out.append(digits, digits + 5);
      }
    }
    fmt::format_to(put, "\r\n");
  }
  return fmt::to_string(out);
}

}  // namespace armfit
