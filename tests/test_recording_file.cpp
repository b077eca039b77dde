// Recordings told apart by content: every accepted format is recognised whatever its name,
// and a file that is none of them is told what it looks like and what armfit reads.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "recordings/c3d.hpp"
#include "recordings/recording_file.hpp"
#include "recordings/trc.hpp"
#include "recordings/vicon_csv.hpp"

namespace fs = std::filesystem;

namespace {


std::string message_of(const std::string& bytes, const std::string& name = "x.dat") {
  try {
    armfit::parse_recording(bytes, name);
  } catch (const armfit::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("recording formats are told apart by content, not by name", "[recordings]") {
  const armfit::MarkerData m = armfit::read_vicon_csv(fs::path(ARMFIT_TEST_DATA) / "vicon" / "good" / "reference.csv");
  const std::string vicon = armfit::format_vicon_csv(m), c3d = armfit::format_c3d(m), trc = armfit::format_trc(m);
  for (const auto& [bytes, format] : {std::pair{vicon, armfit::RecordingFormat::vicon_csv},
                                      std::pair{c3d, armfit::RecordingFormat::c3d},
                                      std::pair{trc, armfit::RecordingFormat::trc}}) {
    const armfit::RecordingFile f = armfit::parse_recording(bytes, "misnamed.txt");
    CHECK(f.format == format);
    REQUIRE(f.markers);
    CHECK(f.markers->names == m.names);
    CHECK(f.markers->frames() == m.frames());
  }
  const std::string mot =
      "arm26 IK\nversion=1\nnRows=3\nnColumns=2\ninDegrees=yes\nendheader\ntime\tr_elbow_flex\n0\t90\n0.01\t90\n0.02\t89\n";
  const armfit::RecordingFile s = armfit::parse_recording(mot, "ik.csv");
  CHECK(s.format == armfit::RecordingFormat::opensim_storage);
  REQUIRE(s.angle);
  CHECK(s.angle->angle_column == "r_elbow_flex");
  CHECK(s.angle->theta[2] == Approx(89 * M_PI / 180).epsilon(1e-15));
  const armfit::RecordingFile a = armfit::parse_recording("time,angle_deg\n0,90\n0.01,91\n", "gonio.mot");
  CHECK(a.format == armfit::RecordingFormat::angle_csv);
  CHECK(a.angle->theta[1] == 91 * (M_PI / 180));
}

TEST_CASE("a file that is no recording: what it looks like and what armfit reads", "[recordings]") {
  const std::string accepted = "armfit reads C3D, Vicon Nexus CSV (a Trajectories section), OpenSim TRC";
  CHECK_THAT(message_of(std::string("\x89PNG\r\n\x1a\n", 8) + std::string(600, '\0')),
             Catch::Contains("it looks like a PNG image; " + accepted));
  CHECK_THAT(message_of("PK\x03\x04 workbook"), Catch::Contains("a ZIP archive (an Excel .xlsx workbook? export it as CSV)"));
  CHECK_THAT(message_of(std::string("\x01\x02\x03\x04", 4) + std::string(600, 'x')),
             Catch::Contains("x.dat:1: not a text file (byte 0x01 in column 1) (not a recording armfit reads; " +
                             accepted));
  CHECK_THAT(message_of("# a subject, with a comma\nsubject: P1\nbody: {height: 1.7}\n"),
             Catch::Contains("a YAML file (a subject or parameters file?"));
  CHECK_THAT(message_of("a;b\n1;2\n"), Catch::Contains("semicolon-separated text"));
  CHECK_THAT(message_of("time\tangle\n0\t1\n"), Catch::Contains("tab-separated text starting \"time\tangle\" without an OpenSim header"));
  CHECK_THAT(message_of("time,value\n0,1\n"),
             Catch::Contains("x.dat:1: no angle column among \"time\", \"value\"") && Catch::Contains(accepted));
  CHECK(message_of("") == "x.dat: file is empty");
  // A damaged C3D is a C3D: its reader says what is wrong.
  armfit::MarkerData m = armfit::read_vicon_csv(fs::path(ARMFIT_TEST_DATA) / "vicon" / "good" / "reference.csv");
  const std::string c3d = armfit::format_c3d(m);
  CHECK_THAT(message_of(c3d.substr(0, 700)), !Catch::Contains("not a recording"));
}
