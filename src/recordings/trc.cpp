// TRC marker files in and out. One pass over the text with string_views and std::from_chars,
// like the Vicon reader (vicon_csv.cpp), whose text helpers (csv_detail) it shares.
#include "recordings/trc.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "recordings/vicon_csv.hpp"  // csv_detail

namespace armfit {

namespace fs = std::filesystem;

namespace {

using csv_detail::next_line;
using csv_detail::Number;
using csv_detail::quote;
using csv_detail::trim;

constexpr double max_coordinate_m = 100;  // beyond this a coordinate is a unit or data error
constexpr const char* axis_name[3] = {"X", "Y", "Z"};
// Time may disagree with Frame# / DataRate by rounding (3 decimals at 60 Hz is 3 % of a
// frame); a quarter of a frame is far beyond rounding and far below a wrong DataRate.
constexpr double time_tolerance_frames = 0.25;
// The eight keys OpenSim writes and requires, in its order (written by format_trc).
constexpr const char* header_keys[8] = {"DataRate", "CameraRate", "NumFrames", "NumMarkers",
                                        "Units", "OrigDataRate", "OrigDataStartFrame", "OrigNumFrames"};

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool is_blank(std::string_view line) { return trim(line).empty(); }

/// The cells of a line split at tabs, each trimmed of spaces, into a reused vector.
void split_tabs(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    if (tab == std::string_view::npos) {
      cells.push_back(trim(line.substr(start)));
      return;
    }
    cells.push_back(trim(line.substr(start, tab - start)));
    start = tab + 1;
  }
}

/// The words of a header line: split at tabs and spaces, empty ones dropped.
void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > b) words.push_back(line.substr(b, i - b));
  }
}

/// A header line for a message: its words joined by single spaces (no tabs), quoted.
std::string shown(std::string_view line) {
  std::vector<std::string_view> words;
  split_words(line, words);
  std::string s;
  for (const std::string_view w : words) {
    if (!s.empty()) s += ' ';
    s.append(w.data(), w.size());
    if (s.size() > 60) break;  // quote cuts it anyway
  }
  return quote(s);
}

bool whole_number(std::string_view cell, long& value) {
  const char* b = cell.data();
  const char* e = b + cell.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, value);
  return r.ec == std::errc() && r.ptr == e;
}

class Parser : csv_detail::LineCursor {
 public:
  Parser(std::string_view text, const std::string& file) : LineCursor(text, file) {}

  MarkerData parse() {
    MarkerData m;
    m.file = file_;
    std::vector<std::string_view> cells;

    // Line 1: PathFileType 4 (X/Y/Z) name.
    std::string_view line = header_line("PathFileType");
    split_words(line, cells);
    if (cells.empty() || cells[0] != "PathFileType") {
      fail(line_no_, "", fmt::format("expected a TRC file, starting \"PathFileType 4 (X/Y/Z) ...\", got {}", shown(line)));
    }
    if (cells.size() < 2 || cells[1] != "4") {
      fail(line_no_, "PathFileType",
           fmt::format("expected version 4 (\"PathFileType 4 (X/Y/Z) ...\"), got {}",
                       quote(cells.size() < 2 ? std::string_view() : cells[1])));
    }

    // Lines 2 and 3: keys and their values.
    line = header_line("header keys");
    const int keys_line = line_no_;
    std::vector<std::string_view> keys;
    split_words(line, keys);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (keys[j] == keys[i]) fail(keys_line, "", fmt::format("header key {} given twice", quote(keys[i])));
      }
    }
    line = header_line("header values");
    split_words(line, cells);
    if (cells.size() != keys.size()) {
      fail(line_no_, "", fmt::format("{} header values for the {} keys of line {}", cells.size(), keys.size(), keys_line));
    }
    const auto value_of = [&](const char* key) -> std::string_view {
      for (std::size_t i = 0; i < keys.size(); ++i) {
        if (keys[i] == key) return cells[i];
      }
      fail(keys_line, "",
           fmt::format("no {} key in the header line (expected the keys DataRate CameraRate NumFrames NumMarkers "
                       "Units OrigDataRate OrigDataStartFrame OrigNumFrames), got {}",
                       key, shown(line_text(keys_line))));
    };
    {
      const std::string_view cell = value_of("DataRate");
      double rate = 0;
      if (csv_detail::parse_number(cell, rate) != Number::ok || !(rate > 0)) {
        fail(line_no_, "DataRate", fmt::format("expected a positive number of frames per second, got {}", quote(cell)));
      }
      if (!(rate >= csv_detail::min_rate_hz && rate <= csv_detail::max_rate_hz)) {
        fail(line_no_, "DataRate",
             fmt::format("{} frames per second is outside {} to {} (a frame rate typed wrong?)", quote(cell),
                         csv_detail::min_rate_hz, csv_detail::max_rate_hz));
      }
      m.rate_hz = rate;
    }
    long declared_markers = 0;
    {
      const std::string_view cell = value_of("NumMarkers");
      if (!whole_number(cell, declared_markers) || declared_markers < 1) {
        fail(line_no_, "NumMarkers", fmt::format("expected a whole number of markers (at least 1), got {}", quote(cell)));
      }
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] != "NumFrames") continue;  // optional, not trusted (the data lines win), but a number
      long frames = 0;
      if (!whole_number(cells[i], frames) || frames < 0) {
        fail(line_no_, "NumFrames", fmt::format("expected a whole number of frames, got {}", quote(cells[i])));
      }
    }
    double divisor = 0;  // file unit -> m
    {
      const std::string_view unit = value_of("Units");
      if (iequals(unit, "mm")) {
        divisor = 1000;
      } else if (iequals(unit, "cm")) {
        divisor = 100;
      } else if (iequals(unit, "m")) {
        divisor = 1;
      } else {
        fail(line_no_, "Units", fmt::format("unknown unit {} (expected mm, cm or m)", quote(unit)));
      }
    }

    // Line 4: Frame#, Time and the marker names.
    line = header_line("marker names");
    split_tabs(line, cells);
    std::vector<std::string_view> labels;
    for (const std::string_view c : cells) {
      if (!c.empty()) labels.push_back(c);
    }
    if (labels.size() < 2 || !iequals(labels[0], "Frame#") || !iequals(labels[1], "Time")) {
      fail(line_no_, "marker names",
           fmt::format("expected the names line to start \"Frame#<tab>Time\", got {}", shown(line)));
    }
    for (std::size_t j = 2; j < labels.size(); ++j) {
      const std::string_view cell = labels[j];
      const std::size_t colon = cell.rfind(':');
      const std::string_view prefix = colon == std::string_view::npos ? std::string_view() : trim(cell.substr(0, colon));
      const std::string_view name = colon == std::string_view::npos ? cell : trim(cell.substr(colon + 1));
      if (name.empty()) {
        fail(line_no_, "marker names", fmt::format("{} (marker {}) has no marker name after the prefix", quote(cell), j - 1));
      }
      for (std::size_t i = 0; i < m.names.size(); ++i) {
        if (m.names[i] == name) {
          fail(line_no_, "marker names",
               fmt::format("duplicated marker name {} (markers {} and {})", quote(name), i + 1, j - 1));
        }
      }
      if (m.names.empty()) m.subject_prefix = std::string(prefix);
      m.names.emplace_back(name);
    }
    const std::size_t n = m.names.size();
    if (n == 0) fail(line_no_, "marker names", "no marker names after Frame# and Time");
    if (static_cast<std::size_t>(declared_markers) != n) {
      fail(line_no_, "marker names",
           fmt::format("{} marker names, but the header says NumMarkers {}", n, declared_markers));
    }

    // Line 5: X1 Y1 Z1 X2 ... (or X Y Z X ...).
    line = header_line("coordinate labels");
    split_words(line, cells);
    for (std::size_t c = 0; c < cells.size() && c < 3 * n; ++c) {
      const std::string_view want = axis_name[c % 3];
      const std::string numbered = fmt::format("{}{}", want, c / 3 + 1);
      if (cells[c] != want && cells[c] != numbered) {
        fail(line_no_, "coordinate labels",
             fmt::format("label {} is {}, expected {} (for marker {})", c + 1, quote(cells[c]), numbered, m.names[c / 3]));
      }
    }
    if (cells.size() != 3 * n) {
      fail(line_no_, "coordinate labels",
           fmt::format("{} coordinate labels for {} markers (expected {}: X1 Y1 Z1 ... Z{})", cells.size(), n, 3 * n, n));
    }
    const int header_end = line_no_;
    const std::size_t ncols = 2 + 3 * n;

    // Blank lines, then the data lines up to a blank line or the end of the file.
    std::size_t data_start = pos_;
    int data_line0 = line_no_;
    while (next(line) && is_blank(line)) {
      data_start = pos_;
      data_line0 = line_no_;
    }
    pos_ = data_start;
    line_no_ = data_line0;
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
    double t0 = 0, t_prev = 0;
    while (next(line) && !is_blank(line)) {
      split_tabs(line, cells);
      const int ln = line_no_;
      while (cells.size() > ncols && cells.back().empty()) cells.pop_back();  // trailing tabs
      if (cells.size() > ncols) {
        fail(ln, "", fmt::format("too many cells: cell {} is {}, beyond the {} columns of the header", ncols + 1,
                                 quote(cells[ncols]), ncols));
      }
      if (cells.size() < ncols) {
        // Markers missing at the end of a line whose trailing tabs were dropped are gaps; a
        // partial X, Y, Z triple, or a short last line without its line end, is a cut.
        const bool unterminated = line.data() + line.size() == text_.data() + text_.size();
        if (unterminated) fail(ln, "", fmt::format("truncated: {} of {} cells (the file ends inside this line)", cells.size(), ncols));
        if (cells.size() < 2 || (cells.size() - 2) % 3 != 0) {
          const bool spaces = std::any_of(cells.begin(), cells.end(),
                                          [](std::string_view c) { return c.find(' ') != std::string_view::npos; });
          fail(ln, "", fmt::format("too few cells: {} of {} ({})", cells.size(), ncols,
                                   spaces ? "cells are separated by tabs, not spaces"
                                          : "a marker's X, Y and Z are left out together or not at all"));
        }
        cells.resize(ncols);
      }

      long frame = 0;
      {
        const std::string_view cell = cells[0];
        if (!whole_number(cell, frame)) {
          fail(ln, "Frame#", fmt::format("expected a whole frame number, got {}{}", quote(cell), tab_hint(cell)));
        }
        if (!m.frame.empty()) {
          const long prev = m.frame.back();
          if (frame == prev) fail(ln, "Frame#", fmt::format("frame {} given twice (first on line {})", frame, m.line.back()));
          if (frame < prev) fail(ln, "Frame#", fmt::format("frame {} after frame {} (frames must increase)", frame, prev));
        }
      }
      {
        const std::string_view cell = cells[1];
        double t = 0;
        switch (csv_detail::parse_number(cell, t)) {
          case Number::ok: break;
          case Number::not_a_number:
            fail(ln, "Time", cell.empty() ? std::string("missing value")
                                          : fmt::format("expected a number, got {}{}", quote(cell), tab_hint(cell)));
          case Number::not_finite: fail(ln, "Time", fmt::format("expected a finite number, got {}", quote(cell)));
          case Number::out_of_range: fail(ln, "Time", fmt::format("number {} is out of range", quote(cell)));
        }
        if (m.frame.empty()) {
          t0 = t;
        } else {
          if (t == t_prev) fail(ln, "Time", fmt::format("Time {} given twice (first on line {})", t, m.line.back()));
          if (t < t_prev) fail(ln, "Time", fmt::format("Time {} after Time {} (times must increase)", t, t_prev));
          // In double: frame numbers far apart would overflow a long difference.
          const double frames_elapsed = static_cast<double>(frame) - static_cast<double>(m.frame[0]);
          const double expected = frames_elapsed / m.rate_hz;
          if (!(std::abs((t - t0) - expected) <= time_tolerance_frames / m.rate_hz)) {
            fail(ln, "Time",
                 fmt::format("Time {} is {:.9g} s after the first frame, but frame {} at DataRate {} Hz is {:.9g} s "
                             "after frame {} (DataRate wrong?)",
                             cell, t - t0, frame, m.rate_hz, expected, m.frame[0]));
          }
        }
        t_prev = t;
      }

      for (std::size_t k = 0; k < n; ++k) {
        const std::string_view* c = &cells[2 + 3 * k];
        const auto missing = [](std::string_view s) { return s.empty() || iequals(s, "nan"); };
        const int absent = int(missing(c[0])) + int(missing(c[1])) + int(missing(c[2]));
        if (absent == 3) {
          m.xyz[k].push_back({nan, nan, nan});
          continue;
        }
        if (absent != 0) fail(ln, m.names[k], partial_gap(c));
        Point3 p;
        for (std::size_t d = 0; d < 3; ++d) {
          const std::string f = m.names[k] + " " + axis_name[d];
          double v = 0;
          switch (csv_detail::parse_number(c[d], v)) {
            case Number::ok: break;
            case Number::not_a_number:
              fail(ln, f, fmt::format("expected a number, got {}{}", quote(c[d]), tab_hint(c[d])));
            case Number::not_finite: fail(ln, f, fmt::format("expected a finite number, got {}", quote(c[d])));
            case Number::out_of_range: fail(ln, f, fmt::format("number {} is out of range", quote(c[d])));
          }
          v /= divisor;
          if (!(std::abs(v) <= max_coordinate_m)) {
            fail(ln, f,
                 fmt::format("{} is not a plausible position (more than {} m from the origin; wrong Units?)", quote(c[d]),
                             max_coordinate_m));
          }
          p[d] = v;
        }
        m.xyz[k].push_back(p);
      }
      m.frame.push_back(frame);
      m.line.push_back(ln);
    }
    if (m.frame.empty()) fail(header_end, "", "no data lines after the header");
    // A blank line ends the data (as in OpenSim); anything after it would be dropped unseen.
    while (next(line)) {
      if (!is_blank(line)) {
        fail(line_no_, "",
             fmt::format("more data after the blank line that ends the data on line {} (a blank line ends the data)",
                         m.line.back() + 1));
      }
    }
    return m;
  }

 private:
  /// The next header line; `what` names it for the message when the file ends first or the
  /// line is blank.
  std::string_view header_line(const char* what) {
    std::string_view line;
    if (!next(line)) fail(line_no_, "", fmt::format("truncated: the header ends before the {} line (end of file)", what));
    if (is_blank(line)) fail(line_no_, "", fmt::format("expected the {} line of the TRC header, got a blank line", what));
    return line;
  }

  /// The text of 1-based line `n` (a header line, for messages).
  std::string_view line_text(int n) const {
    std::size_t q = 0;
    std::string_view l;
    for (int i = 0; i < n && next_line(text_, q, l); ++i) {
    }
    return l;
  }

  static const char* tab_hint(std::string_view cell) {
    return cell.find(' ') != std::string_view::npos ? " (cells are separated by tabs)" : "";
  }

  static std::string partial_gap(const std::string_view* c) {
    std::string empty, given;
    for (std::size_t d = 0; d < 3; ++d) {
      const bool missing = c[d].empty() || iequals(c[d], "nan");
      std::string& s = missing ? empty : given;
      if (!s.empty()) s += " and ";
      s += axis_name[d];
    }
    return fmt::format("{} empty or NaN but {} given (a gap leaves all of X, Y, Z empty)", empty, given);
  }

};

/// Why a name (or, with `prefix`, a subject prefix) cannot be written, or nothing. A prefix
/// may hold ':' ("a:b:Name" reads back as prefix "a:b", name "Name"); a name may not.
const char* bad_name(const std::string& s, bool prefix) {
  if (s.empty()) return prefix ? nullptr : "is empty";
  for (const char c : s) {
    if (c == ':' && !prefix) return "holds ':'";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
  }
  if (trim(s) != s) return "starts or ends with a space";
  return nullptr;
}

}  // namespace

MarkerData read_trc(const fs::path& file) {
  const std::string text = csv_detail::read_text_file(file);
  return parse_trc(text, file.string());
}

MarkerData parse_trc(std::string_view text, const std::string& file) {
  return Parser(csv_detail::checked_text(text, file), file).parse();
}

std::string format_trc(const MarkerData& m) {
  const auto invalid = [](const std::string& what) { throw std::invalid_argument("format_trc: " + what); };
  if (const std::string why = unwritable_reason(m, ":"); !why.empty()) invalid(why);
  if (!(m.rate_hz >= csv_detail::min_rate_hz && m.rate_hz <= csv_detail::max_rate_hz)) {
    invalid(fmt::format("frame rate {} is outside {} to {} Hz", m.rate_hz, csv_detail::min_rate_hz, csv_detail::max_rate_hz));
  }
  const std::size_t n = m.names.size(), frames = m.frame.size();

  // The file name OpenSim puts on line 1; only for display.
  std::string name = fs::path(m.file).filename().string();
  if (name.empty() || bad_name(name, false) != nullptr) name = "markers.trc";

  fmt::memory_buffer out;
  out.reserve(256 + frames * (24 + n * 3 * 24));
  const auto put = std::back_inserter(out);
  fmt::format_to(put, "PathFileType\t4\t(X/Y/Z)\t{}\n", name);
  for (const char* key : header_keys) fmt::format_to(put, "{}\t", key);
  out.resize(out.size() - 1);
  // DataRate CameraRate NumFrames NumMarkers Units OrigDataRate OrigDataStartFrame OrigNumFrames
  fmt::format_to(put, "\n{}\t{}\t{}\t{}\tm\t{}\t{}\t{}\n", m.rate_hz, m.rate_hz, frames, n, m.rate_hz, m.frame[0], frames);
  fmt::format_to(put, "Frame#\tTime\t");
  for (const std::string& marker : m.names) {
    if (!m.subject_prefix.empty()) fmt::format_to(put, "{}:", m.subject_prefix);
    fmt::format_to(put, "{}\t\t\t", marker);
  }
  fmt::format_to(put, "\n\t\t");
  for (std::size_t k = 1; k <= n; ++k) fmt::format_to(put, "X{}\tY{}\tZ{}\t", k, k, k);
  fmt::format_to(put, "\n\n");
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = (static_cast<double>(m.frame[f]) - static_cast<double>(m.frame[0])) / m.rate_hz;
    fmt::format_to(put, "{}\t{}\t", m.frame[f], t);
    for (std::size_t k = 0; k < n; ++k) {
      const Point3& p = m.xyz[k][f];
      const int nans = int(std::isnan(p[0])) + int(std::isnan(p[1])) + int(std::isnan(p[2]));
      if (nans == 3) {
        fmt::format_to(put, "\t\t\t");  // each cell followed by a tab: OpenSim's tokenizer keeps all three
        continue;
      }
      for (const double v : p) {  // finite, within 100 m: unwritable_reason
        fmt::format_to(put, "{}\t", v);  // shortest form that reads back to the same double
      }
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace armfit
