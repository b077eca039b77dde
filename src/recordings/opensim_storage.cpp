// OpenSim Storage (.mot/.sto) files in and out, and the elbow angle taken from one.
#include "recordings/opensim_storage.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "recordings/vicon_csv.hpp"  // csv_detail

namespace armfit {

namespace fs = std::filesystem;

namespace {

using csv_detail::next_line;
using csv_detail::Number;
using csv_detail::quote;
using csv_detail::trim;

constexpr double two_pi = 6.283185307179586;
// Times rounded to 8 decimals (OpenSim's Storage writes fixed 8-decimal times): a step is
// off its true value by up to 1e-8 s, and the median step it is compared with by as much
// again; allowed on top of the grid's 1e-6 relative (at 120 Hz, 1e-8 s is 1.2e-6 of a step).
constexpr double time_rounding_s = 2e-8;
constexpr double radians_per_degree = 3.14159265358979323846 / 180;

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool is_blank(std::string_view line) { return trim(line).empty(); }

bool ends_with(std::string_view s, std::string_view end) {
  return s.size() >= end.size() && s.substr(s.size() - end.size()) == end;
}

/// Cells at tabs (each trimmed of spaces) or, with `tabs` false, at runs of spaces.
void split(std::string_view line, bool tabs, std::vector<std::string_view>& cells) {
  cells.clear();
  if (tabs) {
    std::size_t start = 0;
    while (true) {
      const std::size_t tab = line.find('\t', start);
      cells.push_back(trim(line.substr(start, tab == std::string_view::npos ? tab : tab - start)));
      if (tab == std::string_view::npos) return;
      start = tab + 1;
    }
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > b) cells.push_back(line.substr(b, i - b));
  }
}

bool whole_number(std::string_view cell, long& value) {
  const char* b = cell.data();
  const char* e = b + cell.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, value);
  return r.ec == std::errc() && r.ptr == e;
}

/// "a, b, c, ..." of at most 20 labels, for messages.
std::string label_list(const std::vector<std::string>& labels) {
  std::string s;
  for (std::size_t i = 0; i < labels.size() && i < 20; ++i) s += (i ? ", " : "") + labels[i];
  if (labels.size() > 20) s += fmt::format(", ... ({} in all)", labels.size());
  return s;
}

class Parser : csv_detail::LineCursor {
 public:
  Parser(std::string_view text, const std::string& file) : LineCursor(text, file) {}

  StorageTable parse() {
    StorageTable s;
    s.file = file_;
    std::string_view line;

    // Header, up to endheader.
    bool first = true;
    int labels_like = 0;  // a line that reads like the column labels, for the message
    std::optional<std::pair<long, int>> n_rows, n_columns;  // value, line
    int in_degrees_line = 0;
    bool ended = false;
    while (next(line)) {
      const std::string_view t = trim(line);
      if (t.empty()) continue;
      if (t == "endheader") {
        ended = true;
        break;
      }
      const std::size_t eq = t.find('=');
      const std::string_view key = eq == std::string_view::npos ? std::string_view() : trim(t.substr(0, eq));
      if (key.empty()) {  // a free line: the name if first, else a comment
        if (first) s.name = std::string(t);
        if (t == "Angles are in degrees." || t == "Angles are in radians.") {
          set_in_degrees(s, in_degrees_line, t == "Angles are in degrees.", quote(t));
        }
        if (labels_like == 0 && t.size() >= 4 && iequals(t.substr(0, 4), "time") &&
            (t.size() == 4 || t[4] == '\t' || t[4] == ' ')) {
          labels_like = line_no_;
        }
        first = false;
        continue;
      }
      first = false;
      const std::string_view value = trim(t.substr(eq + 1));
      const std::string k(key);
      if (const auto it = s.header.find(k); it != s.header.end()) {
        fail(line_no_, k, fmt::format("given twice (first {}={})", k, quote(it->second)));
      }
      s.header.emplace(k, std::string(value));
      if (key == "version") {
        long v = 0;
        if (!whole_number(value, v) || v < 0 || v > 3) {
          // 1: Storage (OpenSim 3 and 4), 2 and 3: OpenSim 4's STOFileAdapter; the same layout.
          fail(line_no_, k, fmt::format("version {} is not supported (expected 1, 2 or 3, or none for old files)", quote(value)));
        }
      } else if (key == "nRows" || key == "nr") {
        long v = 0;
        if (!whole_number(value, v) || v < 0) fail(line_no_, k, fmt::format("expected a whole number of rows, got {}", quote(value)));
        if (n_rows && n_rows->first != v) {
          fail(line_no_, k, fmt::format("{} rows, but line {} says {}", v, n_rows->second, n_rows->first));
        }
        n_rows = std::make_pair(v, line_no_);
      } else if (key == "nColumns" || key == "nc") {
        long v = 0;
        if (!whole_number(value, v) || v < 1) {
          fail(line_no_, k, fmt::format("expected a whole number of columns (time included), got {}", quote(value)));
        }
        if (n_columns && n_columns->first != v) {
          fail(line_no_, k, fmt::format("{} columns, but line {} says {}", v, n_columns->second, n_columns->first));
        }
        n_columns = std::make_pair(v, line_no_);
      } else if (key == "inDegrees") {
        bool degrees = false;
        if (iequals(value, "yes") || iequals(value, "y") || iequals(value, "true")) {
          degrees = true;
        } else if (iequals(value, "no") || iequals(value, "n") || iequals(value, "false")) {
          degrees = false;
        } else {
          fail(line_no_, k, fmt::format("expected yes or no, got {}", quote(value)));
        }
        set_in_degrees(s, in_degrees_line, degrees, fmt::format("inDegrees={}", value));
      } else if (key == "DataType") {
        if (value != "double") {
          fail(line_no_, k, fmt::format("only DataType=double is read (one number per column), got {}", quote(value)));
        }
      }
    }
    if (!ended) {
      fail(0, "", labels_like != 0
                      ? fmt::format("no endheader line: the header must end with a line \"endheader\" before the "
                                    "column labels (line {} reads like them)",
                                    labels_like)
                      : std::string("no endheader line: the header must end with a line \"endheader\""));
    }
    const int endheader_line = line_no_;

    // Column labels.
    do {
      if (!next(line)) fail(endheader_line, "", "no column labels after endheader");
    } while (is_blank(line));
    const int labels_line = line_no_;
    tabs_ = line.find('\t') != std::string_view::npos;
    std::vector<std::string_view> cells;
    split(line, tabs_, cells);
    while (!cells.empty() && cells.back().empty()) cells.pop_back();  // trailing tabs
    for (std::size_t j = 0; j < cells.size(); ++j) {
      if (cells[j].empty()) fail(labels_line, "", fmt::format("column label {} is empty", j + 1));
      for (std::size_t i = 0; i < j; ++i) {
        if (cells[i] == cells[j]) {
          fail(labels_line, "", fmt::format("column label {} given twice (columns {} and {})", quote(cells[j]), i + 1, j + 1));
        }
      }
      s.labels.emplace_back(cells[j]);
    }
    if (!iequals(s.labels[0], "time")) {
      fail(labels_line, "", fmt::format("no time column: the first column label is {} (expected \"time\")", quote(s.labels[0])));
    }
    const std::size_t ncols = s.labels.size();
    if (n_columns && static_cast<std::size_t>(n_columns->first) != ncols) {
      fail(n_columns->second, s.header.count("nColumns") ? "nColumns" : "nc",
           fmt::format("{} columns, but the label line (line {}) has {} (time included)", n_columns->first, labels_line,
                       ncols));
    }

    // Rows, up to a blank line or the end of the file.
    {
      std::size_t q = pos_, count = 0;
      std::string_view l;
      while (next_line(text_, q, l) && !is_blank(l)) ++count;
      // Bounded by what the text can hold: a row of ncols numbers takes 2 ncols - 1 bytes.
      count = std::min(count, (text_.size() - pos_) / (2 * ncols - 1) + 1);
      s.line.reserve(count);
      s.columns.assign(ncols, {});
      for (auto& c : s.columns) c.reserve(count);
    }
    while (next(line) && !is_blank(line)) {
      const int ln = line_no_;
      split(line, tabs_, cells);
      while (cells.size() > ncols && cells.back().empty()) cells.pop_back();
      if (cells.size() > ncols) {
        fail(ln, "", fmt::format("too many cells: cell {} is {}, beyond the {} column labels", ncols + 1,
                                 quote(cells[ncols]), ncols));
      }
      if (cells.size() < ncols) {
        const bool unterminated = line.data() + line.size() == text_.data() + text_.size();
        fail(ln, "", fmt::format("{}: {} of {} cells ({})", unterminated ? "truncated" : "too few cells",
                                 cells.size(), ncols, label_list(s.labels)));
      }
      for (std::size_t j = 0; j < ncols; ++j) {
        const std::string_view cell = cells[j];
        const std::string& label = s.labels[j];
        double v = 0;
        if (j > 0 && iequals(cell, "nan")) {
          v = std::numeric_limits<double>::quiet_NaN();
        } else {
          switch (csv_detail::parse_number(cell, v)) {
            case Number::ok: break;
            case Number::not_a_number:
              fail(ln, label, cell.empty() ? std::string("missing value")
                                           : fmt::format("expected a number, got {}{}", quote(cell),
                                                         !tabs_ || cell.find(' ') == std::string_view::npos
                                                             ? ""
                                                             : " (cells are separated by tabs)"));
            case Number::not_finite:
              fail(ln, label, fmt::format("expected a finite number{}, got {}", j == 0 ? "" : " or NaN", quote(cell)));
            case Number::out_of_range: fail(ln, label, fmt::format("number {} is out of range", quote(cell)));
          }
        }
        if (j == 0 && !s.line.empty()) {
          const double prev = s.columns[0].back();
          if (v == prev) fail(ln, label, fmt::format("time {} given twice (first on line {})", v, s.line.back()));
          if (v < prev) fail(ln, label, fmt::format("time {} after time {} (time must increase)", v, prev));
        }
        s.columns[j].push_back(v);
      }
      s.line.push_back(ln);
    }
    if (s.line.empty()) fail(labels_line, "", "no data rows after the column labels");
    while (next(line)) {
      if (!is_blank(line)) {
        fail(line_no_, "",
             fmt::format("more data after the blank line that ends the rows on line {} (a blank line ends the rows)",
                         s.line.back() + 1));
      }
    }
    if (n_rows && static_cast<std::size_t>(n_rows->first) != s.line.size()) {
      fail(n_rows->second, s.header.count("nRows") ? "nRows" : "nr",
           fmt::format("{} rows, but the file has {} data rows (lines {} to {})", n_rows->first, s.line.size(),
                       s.line.front(), s.line.back()));
    }
    return s;
  }

 private:
  void set_in_degrees(StorageTable& s, int& given_line, bool degrees, const std::string& what) {
    if (s.in_degrees_given && s.in_degrees != degrees) {
      fail(line_no_, "", fmt::format("{} contradicts line {}", what, given_line));
    }
    s.in_degrees = degrees;
    s.in_degrees_given = true;
    given_line = line_no_;
  }

  bool tabs_ = true;
};

/// COORD of "/jointset/JOINT/COORD/value", else the label itself.
std::string_view coordinate_name(std::string_view label) {
  if (label.empty() || label[0] != '/' || !ends_with(label, "/value")) return label;
  const std::string_view path = label.substr(0, label.size() - 6);
  return path.substr(path.rfind('/') + 1);
}

bool is_elbow_angle(std::string_view label) {
  const std::string_view c = coordinate_name(label);
  return ends_with(c, "elbow_flex") || c == "elbow_flex_r" || c == "elbow_flex_l";
}

/// Why a label or name cannot be written, or nothing.
const char* bad_text(const std::string& s, bool label) {
  if (s.empty()) return "is empty";
  for (const char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
    if (label && c == ' ') return "holds a space";
    if (!label && c == '=') return "holds '='";
  }
  if (trim(s) != s) return "starts or ends with a space";
  if (!label && s == "endheader") return "is \"endheader\"";
  return nullptr;
}

}  // namespace

StorageTable read_storage(const fs::path& file) {
  const std::string text = csv_detail::read_text_file(file);
  return parse_storage(text, file.string());
}

StorageTable parse_storage(std::string_view text, const std::string& file) {
  return Parser(csv_detail::checked_text(text, file), file).parse();
}

AngleRecording storage_angle(const StorageTable& table, const std::string& column, AngleUnit unit) {
  const std::string& file = table.file;
  const auto fail = [&file](int line, std::string field, std::string reason) {
    throw InputError(file, line, std::move(field), std::move(reason));
  };
  const std::size_t n = table.line.size();
  if (table.labels.size() < 2 || table.columns.size() != table.labels.size()) {
    fail(0, "", fmt::format("no angle column: the file has the columns {}", label_list(table.labels)));
  }
  for (const auto& c : table.columns) {
    if (c.size() != n) throw std::invalid_argument("storage_angle: columns and lines of different lengths");
  }

  std::size_t j = 0;
  if (!column.empty()) {
    for (std::size_t i = 1; i < table.labels.size(); ++i) {
      if (table.labels[i] == column) j = i;
    }
    if (j == 0) fail(0, column, fmt::format("no such column (the file has {})", label_list(table.labels)));
  } else {
    std::vector<std::string> candidates;
    for (std::size_t i = 1; i < table.labels.size(); ++i) {
      if (table.labels[i] == "elbow_flex") {
        j = i;
        candidates.clear();
        break;
      }
      if (is_elbow_angle(table.labels[i])) {
        if (candidates.empty()) j = i;
        candidates.push_back(table.labels[i]);
      }
    }
    if (j == 0) {
      fail(0, "", fmt::format("no elbow angle column (elbow_flex, or a label ending in elbow_flex such as "
                              "r_elbow_flex or /jointset/elbow/elbow_flex/value, or elbow_flex_r / elbow_flex_l); the "
                              "file has {}; name the column",
                              label_list(table.labels)));
    }
    if (candidates.size() > 1) {
      fail(0, "", fmt::format("several elbow angle columns: {}; name the one to use", label_list(candidates)));
    }
  }
  const std::string& label = table.labels[j];

  bool degrees = false;
  switch (unit) {
    case AngleUnit::from_file:
      if (!table.in_degrees_given) {
        fail(0, label,
             "the header does not say whether angles are in degrees or radians (no inDegrees line; OpenSim then "
             "assumes radians, but such files in degrees exist); add inDegrees=yes or inDegrees=no to the header, "
             "or give the unit");
      }
      degrees = table.in_degrees;
      break;
    case AngleUnit::degrees:
    case AngleUnit::radians:
      degrees = unit == AngleUnit::degrees;
      if (table.in_degrees_given && table.in_degrees != degrees) {
        fail(0, label, fmt::format("the unit given is {} but the header says inDegrees={}", degrees ? "degrees" : "radians",
                                   table.in_degrees ? "yes" : "no"));
      }
      break;
  }

  AngleRecording rec;
  rec.file = file;
  if (n == 0) fail(0, "", "no rows (at least 2 are needed)");
  if (n == 1) fail(table.line[0], "", "only 1 row (at least 2 are needed)");
  rec.t = table.columns[0];
  rec.line = table.line;
  rec.theta.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = table.columns[j][i];
    if (std::isnan(v)) fail(table.line[i], label, "NaN: the elbow angle is missing at this time");
    const double theta = degrees ? v * radians_per_degree : v;
    if (!(std::abs(theta) <= two_pi)) {
      fail(table.line[i], label,
           fmt::format("{} {} is not an elbow angle (|theta| > 2 pi rad; {})", v, degrees ? "degrees" : "radians",
                       degrees ? "not in degrees?" : "in degrees? then the header needs inDegrees=yes"));
    }
    rec.theta[i] = theta;
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(rec.t[i] > rec.t[i - 1])) throw std::invalid_argument("storage_angle: time not strictly increasing");
  }
  rec.rate_hz = uniform_grid_rate(rec.t, rec.line, file, table.labels[0], time_rounding_s);
  rec.time_column = table.labels[0];
  rec.angle_column = label;
  rec.angle_unit_rad = degrees ? radians_per_degree : 1.0;
  return rec;
}

std::string format_storage(const std::vector<std::string>& labels, const std::vector<std::vector<double>>& columns,
                           const std::string& name, bool in_degrees) {
  const auto invalid = [](const std::string& what) { throw std::invalid_argument("format_storage: " + what); };
  if (labels.empty()) invalid("no labels");
  if (labels[0] != "time") invalid(fmt::format("the first label is \"{}\", not \"time\"", labels[0]));
  if (columns.size() != labels.size()) invalid(fmt::format("{} labels but {} columns", labels.size(), columns.size()));
  if (const char* why = bad_text(name, false)) invalid(fmt::format("name \"{}\" {}", name, why));
  for (std::size_t j = 0; j < labels.size(); ++j) {
    if (const char* why = bad_text(labels[j], true)) invalid(fmt::format("label \"{}\" {}", labels[j], why));
    for (std::size_t i = 0; i < j; ++i) {
      if (labels[i] == labels[j]) invalid(fmt::format("label \"{}\" given twice", labels[j]));
    }
  }
  const std::size_t rows = columns[0].size();
  if (rows == 0) invalid("no rows");
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j].size() != rows) {
      invalid(fmt::format("column {} has {} values, time has {}", labels[j], columns[j].size(), rows));
    }
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(columns[j][i])) invalid(fmt::format("column {}, row {}: {} is not finite", labels[j], i, columns[j][i]));
    }
  }
  for (std::size_t i = 1; i < rows; ++i) {
    if (!(columns[0][i] > columns[0][i - 1])) {
      invalid(fmt::format("time {} after time {} (row {})", columns[0][i], columns[0][i - 1], i));
    }
  }

  fmt::memory_buffer out;
  out.reserve(128 + rows * labels.size() * 24);
  const auto put = std::back_inserter(out);
  fmt::format_to(put, "{}\nversion=1\nnRows={}\nnColumns={}\ninDegrees={}\nendheader\n", name, rows, labels.size(),
                 in_degrees ? "yes" : "no");
  for (std::size_t j = 0; j < labels.size(); ++j) fmt::format_to(put, "{}{}", j ? "\t" : "", labels[j]);
  out.push_back('\n');
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) out.push_back('\t');
      fmt::format_to(put, "{}", columns[j][i]);  // shortest form that reads back to the same double
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace armfit
