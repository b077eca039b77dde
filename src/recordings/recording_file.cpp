#include "recordings/recording_file.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/text_file.hpp"
#include "recordings/c3d.hpp"
#include "recordings/opensim_storage.hpp"
#include "recordings/trc.hpp"
#include "recordings/vicon_csv.hpp"

namespace armfit {

namespace {

std::string_view without_bom(std::string_view s) {
  if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

/// The text's first `max` non-blank lines, trimmed, trailing commas removed.
std::vector<std::string_view> first_lines(std::string_view text, std::size_t max) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  std::string_view line;
  while (out.size() < max && csv_detail::next_line(text, pos, line)) {
    if (csv_detail::is_blank(line)) continue;
    std::string_view t = csv_detail::trim(line);
    while (!t.empty() && (t.back() == ',' || t.back() == '\t' || t.back() == ' ')) t.remove_suffix(1);
    out.push_back(t);
  }
  return out;
}

bool is_nexus_section(std::string_view line) {
  for (const char* s : {"Trajectories", "Devices", "Joints", "Model Outputs", "Segments"})
    if (iequals(line, s)) return true;
  return false;
}

/// The first line that is neither blank nor a '#' comment, trimmed ("" when none).
std::string_view first_content_line(std::string_view text) {
  for (std::string_view l : first_lines(text, 200))
    if (l[0] != '#') return l;
  return {};
}

/// "key: value" or "key:": a YAML mapping line.
bool yaml_like(std::string_view line) {
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  for (std::size_t i = 0; i < colon; ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (!(std::isalnum(c) || c == '_' || c == '-')) return false;
  }
  return colon + 1 == line.size() || line[colon + 1] == ' ';
}

/// A kind of binary file that users hand in by mistake, by its magic bytes, or nullptr.
const char* known_binary(std::string_view bytes) {
  if (bytes.substr(0, 4) == std::string_view("\x89PNG", 4)) return "a PNG image";
  if (bytes.substr(0, 4) == "%PDF") return "a PDF document";
  if (bytes.substr(0, 2) == "PK") return "a ZIP archive (an Excel .xlsx workbook? export it as CSV)";
  return nullptr;
}

/// What a text that is no accepted recording looks like; `plain`: nothing more specific than
/// its first line (a CSV header among them).
struct TextKind {
  bool plain = false;
  std::string description;
};

TextKind describe_text(std::string_view text) {
  const auto lines = first_lines(text, 1);
  if (lines.empty()) return {false, "an empty text"};
  if (yaml_like(first_content_line(text)))
    return {false, "a YAML file (a subject or parameters file? list it with --subject, not as a recording)"};
  const std::string first = csv_detail::quote(lines[0].substr(0, 60));
  if (lines[0].find('\t') != std::string_view::npos)
    return {false, fmt::format("tab-separated text starting {} without an OpenSim header (no endheader line)", first)};
  if (lines[0].find(';') != std::string_view::npos && lines[0].find(',') == std::string_view::npos)
    return {false, fmt::format("semicolon-separated text starting {} (armfit reads comma-separated CSV)", first)};
  return {true, fmt::format("text starting {}", first)};
}

/// A C3D file's points with its events (the EVENT group, else the header's event block) and
/// analog channels, on the file's clock (frame 1 at 0 s: sample 0 of the analog data belongs
/// to the first frame).
MarkerData markers_of(C3dFile c) {
  MarkerData m = std::move(c.points);
  for (const C3dEvent& e : c.events.empty() ? c.header_events : c.events)
    m.events.push_back({e.label, e.context, e.time_s});
  for (std::size_t i = 0; i < c.analog.samples.size(); ++i) {
    AnalogChannel a;
    a.name = i < c.analog.names.size() ? c.analog.names[i] : "";
    a.unit = i < c.analog.units.size() ? c.analog.units[i] : "";
    a.rate_hz = c.analog.rate_hz;
    a.t0_s = static_cast<double>(c.first_frame - 1) / m.rate_hz;
    a.v = std::move(c.analog.samples[i]);
    m.analog.push_back(std::move(a));
  }
  return m;
}

}  // namespace

const char* to_string(RecordingFormat f) {
  switch (f) {
    case RecordingFormat::vicon_csv: return "Vicon Nexus CSV";
    case RecordingFormat::c3d: return "C3D";
    case RecordingFormat::trc: return "OpenSim TRC";
    case RecordingFormat::opensim_storage: return "OpenSim MOT/STO";
    case RecordingFormat::angle_csv: return "angle CSV";
  }
  return "?";
}

std::string accepted_recording_formats() {
  return "armfit reads C3D, Vicon Nexus CSV (a Trajectories section), OpenSim TRC (markers) and MOT/STO "
         "(an elbow_flex column), and CSVs with a header naming a time and an angle column (t,theta; "
         "time,angle_deg; t_ms,theta)";
}

std::optional<RecordingFormat> recording_format(std::string_view bytes, const AngleColumns& columns) {
  if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[1]) == 0x50 && static_cast<unsigned char>(bytes[0]) >= 2 &&
      static_cast<unsigned char>(bytes[0]) < 128)
    return RecordingFormat::c3d;  // parse_c3d says what is wrong with a damaged one
  const std::string_view text = without_bom(bytes);
  const auto lines = first_lines(text, 60);
  if (lines.empty()) return std::nullopt;
  if (lines[0].substr(0, 12) == "PathFileType") return RecordingFormat::trc;
  for (std::string_view l : lines)
    if (iequals(l, "endheader")) return RecordingFormat::opensim_storage;
  if (is_nexus_section(lines[0])) return RecordingFormat::vicon_csv;
  for (std::string_view l : lines)
    if (iequals(l, "Trajectories")) return RecordingFormat::vicon_csv;
  if (looks_like_angle_csv(text, columns)) return RecordingFormat::angle_csv;
  return std::nullopt;
}

RecordingFile parse_recording(std::string_view bytes, const std::string& file, const AngleColumns& columns) {
  RecordingFile r;
  if (bytes.empty()) throw InputError(file, 0, "", "file is empty");
  const auto format = recording_format(bytes, columns);
  if (!format) {
    const auto refuse = [&](const std::string& looks) {
      throw InputError(file, 0, "",
                       fmt::format("not a recording armfit reads: it looks like {}; {}", looks,
                                   accepted_recording_formats()));
    };
    if (const char* kind = known_binary(bytes)) refuse(kind);
    // A binary or non-UTF-8 text: the text check's message names the byte and its line.
    try {
      csv_detail::checked_text(bytes, file);
    } catch (const InputError& e) {
      if (e.reason().rfind("file is empty", 0) != 0)  // blanks and commas only: described below
        throw InputError(e.file(), e.line(), e.field(),
                         fmt::format("{} (not a recording armfit reads; {})", e.reason(), accepted_recording_formats()));
    }
    const TextKind kind = describe_text(without_bom(bytes));
    // A CSV header with columns but no time or angle among them: the angle reader says which.
    if (kind.plain && first_content_line(without_bom(bytes)).find(',') != std::string_view::npos) {
      try {
        r.angle = parse_angle_csv(bytes, file, columns);  // throws with the column message
      } catch (const InputError& e) {
        throw InputError(e.file(), e.line(), e.field(),
                         fmt::format("{} (not a Vicon export either: no Trajectories section; {})", e.reason(),
                                     accepted_recording_formats()));
      }
      r.format = RecordingFormat::angle_csv;
      return r;
    }
    refuse(kind.description);
  }
  r.format = *format;
  switch (*format) {
    case RecordingFormat::vicon_csv: r.markers = parse_vicon_csv(bytes, file); break;
    case RecordingFormat::angle_csv: r.angle = parse_angle_csv(bytes, file, columns); break;
    case RecordingFormat::trc: r.markers = parse_trc(bytes, file); break;
    case RecordingFormat::opensim_storage: {
      const StorageTable table = parse_storage(bytes, file);
      if (!columns.time.empty() && !table.labels.empty() && columns.time != table.labels[0])
        throw InputError(file, 0, columns.time,
                         fmt::format("an OpenSim storage's time is its first column, {}, not {} (leave columns.time "
                                     "out)",
                                     table.labels[0], columns.time));
      if (columns.time_unit_s && *columns.time_unit_s != 1.0)
        throw InputError(file, 0, "time", "an OpenSim storage's time is in seconds (leave columns.time_unit out)");
      const AngleUnit unit = !columns.angle_unit_rad        ? AngleUnit::from_file
                             : *columns.angle_unit_rad == 1 ? AngleUnit::radians
                                                            : AngleUnit::degrees;
      r.angle = storage_angle(table, columns.angle, unit);
      break;
    }
    case RecordingFormat::c3d: r.markers = markers_of(parse_c3d(bytes, file)); break;
  }
  return r;
}

RecordingFile read_recording(const std::filesystem::path& file, const AngleColumns& columns) {
  const std::string bytes = read_text_file(file, max_recording_file_bytes, "a recording");
  return parse_recording(bytes, file.string(), columns);
}

}  // namespace armfit
