// armfit_cli convert: any recording armfit reads, written as a Vicon-style CSV, a t,theta CSV,
// TRC or an OpenSim storage (pipeline/convert_recording.hpp).
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "pipeline/convert_recording.hpp"

namespace armfit_cli {

void add_convert_options(CLI::App& app, ConvertCommandOptions& o) {
  app.add_option("input", o.input, "Recording: C3D, Vicon Nexus CSV, OpenSim TRC or MOT/STO, or an angle CSV")
      ->required();
  app.add_option("--out", o.out, "Output file")->required();
  app.add_option("--to", o.to,
                 "Output format: vicon (markers as a Nexus-style CSV), angle (t,theta CSV), trc, c3d, sto (the angle "
                 "as an OpenSim storage); default from --out's extension (.csv: vicon for markers, angle for angles)");
  app.add_option("--subject", o.subject,
                 "Subject file whose markers: and joint_centres: define the elbow angle of a marker recording");
  app.add_option("--release", o.release,
                 "How the release is found for t,theta output: automatic (default), trigger, motion, file_zero, "
                 "time:SECONDS (on the file's clock), event:LABEL, analog:CHANNEL or analog:CHANNEL@LEVEL");
  app.add_option("--clock", o.clock, "Angle output's time: release (t,theta from the release, default) or file "
                                     "(time,theta on the file's own clock)")
      ->default_val("release");
  app.add_option("--time-column", o.time_column, "Angle recordings: the time column's name");
  app.add_option("--angle-column", o.angle_column, "Angle recordings: the angle column's name");
  app.add_option("--time-unit", o.time_unit, "Angle recordings: the time column's unit, s, ms or us");
  app.add_option("--angle-unit", o.angle_unit, "Angle recordings: the angle column's unit, rad or deg");
}

namespace {

armfit::ReleaseSpec parse_release(const std::string& s) {
  armfit::ReleaseSpec r;
  const auto bad = [&](const std::string& why) { throw armfit::InputError("--release", 0, "", why); };
  const std::size_t colon = s.find(':');
  const std::string head = s.substr(0, colon), value = colon == std::string::npos ? "" : s.substr(colon + 1);
  for (armfit::ReleaseMethod m : {armfit::ReleaseMethod::automatic, armfit::ReleaseMethod::trigger,
                                  armfit::ReleaseMethod::motion, armfit::ReleaseMethod::file_zero})
    if (s == armfit::to_string(m)) {
      r.method = m;
      return r;
    }
  if (colon == std::string::npos || value.empty())
    bad(fmt::format("unknown release \"{}\": expected automatic, trigger, motion, file_zero, time:SECONDS, "
                    "event:LABEL or analog:CHANNEL[@LEVEL]",
                    s));
  if (head == "time") {
    char* end = nullptr;
    r.time_s = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0' || !std::isfinite(r.time_s))
      bad(fmt::format("time:{} is not a number of seconds", value));
    r.method = armfit::ReleaseMethod::time;
  } else if (head == "event") {
    r.method = armfit::ReleaseMethod::event;
    r.event = value;
  } else if (head == "analog") {
    r.method = armfit::ReleaseMethod::analog;
    const std::size_t at = value.rfind('@');
    r.channel = value.substr(0, at);
    if (at != std::string::npos) {
      const std::string level = value.substr(at + 1);
      char* end = nullptr;
      const double v = std::strtod(level.c_str(), &end);
      if (end == level.c_str() || *end != '\0' || !std::isfinite(v)) bad(fmt::format("level {} is not a number", level));
      r.threshold = v;
    }
  } else {
    bad(fmt::format("unknown release method \"{}\" (time, event or analog take a value)", head));
  }
  return r;
}

}  // namespace

int run_convert_command(const ConvertCommandOptions& o) {
  armfit::ConvertRequest q;
  q.input = o.input;
  q.output_name = o.out;
  if (!o.to.empty()) {
    q.target = armfit::convert_target_named(o.to);
    if (!q.target) throw UsageError(fmt::format("--to {}: expected vicon, angle, trc, c3d or sto", o.to));
  }
  if (!o.subject.empty()) q.subject = o.subject;
  if (!o.release.empty()) q.release = parse_release(o.release);
  if (o.clock != "release" && o.clock != "file") throw UsageError(fmt::format("--clock {}: expected release or file", o.clock));
  q.file_clock = o.clock == "file";
  q.columns.time = o.time_column;
  q.columns.angle = o.angle_column;
  if (!o.time_unit.empty()) {
    if (o.time_unit == "s") q.columns.time_unit_s = 1.0;
    else if (o.time_unit == "ms") q.columns.time_unit_s = 1e-3;
    else if (o.time_unit == "us") q.columns.time_unit_s = 1e-6;
    else throw UsageError(fmt::format("--time-unit {}: expected s, ms or us", o.time_unit));
  }
  if (!o.angle_unit.empty()) {
    if (o.angle_unit == "rad") q.columns.angle_unit_rad = 1.0;
    else if (o.angle_unit == "deg") q.columns.angle_unit_rad = M_PI / 180;
    else throw UsageError(fmt::format("--angle-unit {}: expected rad or deg", o.angle_unit));
  }
  const armfit::ConvertResult r = armfit::convert_recording(q);
  write_output("--out", [&] { armfit::write_file_atomically(o.out, r.bytes); });
  fmt::print("{}\n", r.summary);
  return exit_ok;
}

}  // namespace armfit_cli
