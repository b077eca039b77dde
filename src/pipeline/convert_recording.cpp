#include "pipeline/convert_recording.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "recordings/c3d.hpp"
#include "recordings/joint_centres.hpp"
#include "recordings/opensim_storage.hpp"
#include "recordings/release_method.hpp"
#include "recordings/session.hpp"
#include "recordings/trc.hpp"
#include "recordings/vicon_csv.hpp"

namespace armfit {

namespace {

ConvertTarget target_of(const ConvertRequest& q, const RecordingFile& f) {
  if (q.target) return *q.target;
  const std::string ext = std::filesystem::path(q.output_name).extension().string();
  if (ext == ".trc") return ConvertTarget::trc;
  if (ext == ".c3d") return ConvertTarget::c3d;
  if (ext == ".sto" || ext == ".mot") return ConvertTarget::sto;
  if (ext == ".csv") return f.markers ? ConvertTarget::vicon_csv : ConvertTarget::angle_csv;
  throw InputError("--out", 0, "",
                   fmt::format("cannot tell the output format from {} (give --to vicon, angle, trc, c3d or sto, or "
                               "end the name in .csv, .trc, .c3d, .sto)",
                               q.output_name.empty() ? std::string("an empty name") : q.output_name));
}

}  // namespace

const char* to_string(ConvertTarget t) {
  switch (t) {
    case ConvertTarget::vicon_csv: return "vicon";
    case ConvertTarget::angle_csv: return "angle";
    case ConvertTarget::trc: return "trc";
    case ConvertTarget::c3d: return "c3d";
    case ConvertTarget::sto: return "sto";
  }
  return "?";
}

std::optional<ConvertTarget> convert_target_named(const std::string& name) {
  for (ConvertTarget t : {ConvertTarget::vicon_csv, ConvertTarget::angle_csv, ConvertTarget::trc, ConvertTarget::c3d,
                          ConvertTarget::sto})
    if (name == to_string(t)) return t;
  return std::nullopt;
}

ConvertResult convert_recording(const ConvertRequest& q) {
  const std::string in = q.input.string();
  const RecordingFile f = read_recording(q.input, q.columns);
  ConvertResult r;
  r.from = f.format;
  r.to = target_of(q, f);
  std::string read;
  if (f.markers)
    read = fmt::format("{} ({}, {} markers, {} frames at {:g} Hz)", in, to_string(f.format), f.markers->names.size(),
                       f.markers->frames(), f.markers->rate_hz);
  else
    read = fmt::format("{} ({}, {} samples at {:.6g} Hz, columns {} and {})", in, to_string(f.format),
                       f.angle->t.size(), f.angle->rate_hz, f.angle->time_column, f.angle->angle_column);

  if (r.to == ConvertTarget::vicon_csv || r.to == ConvertTarget::trc || r.to == ConvertTarget::c3d) {
    if (!f.markers)
      throw InputError("--to", 0, "",
                       fmt::format("{} is an angle recording: it has no markers to write as {} (use --to angle or sto)",
                                   in, to_string(r.to)));
    switch (r.to) {
      case ConvertTarget::vicon_csv: r.bytes = format_vicon_csv(*f.markers); break;
      case ConvertTarget::trc: r.bytes = format_trc(*f.markers); break;
      default: r.bytes = format_c3d(*f.markers); break;
    }
    r.summary = fmt::format("{} -> {} ({})", read, q.output_name, to_string(r.to));
    return r;
  }

  // The elbow angle, on the recording's own time base (markers: t = (frame - frame[0]) / rate).
  std::vector<double> t, theta, clock;
  MarkerNameMap names;
  if (f.markers) {
    const MarkerData& m = *f.markers;
    ElbowAngleSpec centres = journal_angle_spec({});
    if (q.subject) {
      const LoadedSubject s = load_subject(*q.subject);
      names = s.markers;
      centres = subject_joint_centres(s).value_or(journal_angle_spec(s.markers));
    }
    theta = elbow_angle_series(m, centres);
    t.resize(m.frames());
    clock.resize(m.frames());
    for (std::size_t k = 0; k < m.frames(); ++k) {
      t[k] = static_cast<double>(m.frame[k] - m.frame[0]) / m.rate_hz;
      clock[k] = static_cast<double>(m.frame[k] - 1) / m.rate_hz;
    }
  } else {
    t = clock = f.angle->t;
    theta = f.angle->theta;
  }

  std::vector<double> out_t;
  std::string when;
  if (q.file_clock || r.to == ConvertTarget::sto) {
    out_t = clock;
    when = "on the file's clock";
  } else {
    const Release rel = f.markers ? find_marker_release(*f.markers, names, t, theta, q.release)
                                  : find_angle_release(t, theta, f.angle->release_at_zero, q.release);
    if (!rel.found)
      throw InputError(in, 0, "release",
                       fmt::format("no release found ({}: {}); give one with --release (motion, time:SECONDS, "
                                   "event:LABEL, analog:CHANNEL) or write the file's clock with --clock file",
                                   to_string(rel.method), rel.reason));
    out_t.resize(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) out_t[k] = t[k] - rel.t;
    when = fmt::format("from the release at {:.6g} s on the file's clock ({} from {}{})", rel.t + (clock[0] - t[0]),
                       to_string(rel.method), rel.source,
                       std::isfinite(rel.clarity) ? fmt::format(", clarity {:.3g}", rel.clarity) : std::string());
  }
  std::vector<double> ct, cth;
  for (std::size_t k = 0; k < out_t.size(); ++k)
    if (std::isfinite(theta[k])) ct.push_back(out_t[k]), cth.push_back(theta[k]);
  if (ct.size() < 2) throw InputError(in, 0, "", "fewer than 2 samples with an elbow angle: nothing to write");
  if (r.to == ConvertTarget::sto) {
    r.bytes = format_storage({"time", "elbow_flex"}, {ct, cth}, "armfit elbow angle", false);
  } else {
    fmt::memory_buffer b;
    fmt::format_to(std::back_inserter(b), "{}\n", q.file_clock ? "time,theta" : "t,theta");
    for (std::size_t k = 0; k < ct.size(); ++k) fmt::format_to(std::back_inserter(b), "{},{}\n", ct[k], cth[k]);
    r.bytes = fmt::to_string(b);
  }
  r.summary = fmt::format("{} -> {} ({}, {} samples, time {}{})", read, q.output_name, to_string(r.to), ct.size(),
                          when, ct.size() < out_t.size() ? fmt::format("; {} gap samples left out", out_t.size() - ct.size())
                                                         : std::string());
  return r;
}

}  // namespace armfit
