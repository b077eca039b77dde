// OpenSim files: TRC markers and Storage (.mot/.sto) tables. Real layouts (OpenSim's own
// example file, Vicon/Cortex-style exports) read to the numbers typed into the Vicon CSV
// reference; what armfit writes reads back bit for bit and has the layout OpenSim's readers
// expect; every bad input gets its own message.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "recordings/opensim_storage.hpp"
#include "recordings/trc.hpp"
#include "recordings/vicon_csv.hpp"

namespace fs = std::filesystem;
using armfit::InputError;
using armfit::MarkerData;
using armfit::Point3;

namespace {

const fs::path osim_dir = fs::path(ARMFIT_TEST_DATA) / "opensim";
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double pi = 3.14159265358979323846;

bool same_bits(double a, double b) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y || (std::isnan(a) && std::isnan(b));
}

bool is_gap(const Point3& p) { return std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2]); }

/// The same trial bit for bit (gaps where gaps are); MarkerData::line and file not compared.
void check_identical(const MarkerData& a, const MarkerData& b) {
  REQUIRE(a.names == b.names);
  CHECK(a.subject_prefix == b.subject_prefix);
  CHECK(same_bits(a.rate_hz, b.rate_hz));
  REQUIRE(a.frame == b.frame);
  REQUIRE(a.xyz.size() == b.xyz.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.xyz.size(); ++k) {
    REQUIRE(a.xyz[k].size() == b.xyz[k].size());
    for (std::size_t f = 0; f < a.xyz[k].size(); ++f)
      for (std::size_t d = 0; d < 3; ++d) differ += !same_bits(a.xyz[k][f][d], b.xyz[k][f][d]);
  }
  CHECK(differ == 0);
}

/// A random trial: `n` markers from frame 37 (one frame number skipped), about 5 % gaps,
/// coordinates in +-3 m with arbitrary bits.
MarkerData random_trial(std::size_t n, std::size_t frames, std::uint32_t seed, const std::string& prefix, double rate) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MarkerData m;
  m.file = "generated.trc";
  m.rate_hz = rate;
  m.subject_prefix = prefix;
  for (std::size_t k = 0; k < n; ++k) m.names.push_back("M" + std::to_string(k) + (k % 3 == 0 ? ".R" : " x"));
  m.xyz.assign(n, {});
  long frame = 37;
  for (std::size_t f = 0; f < frames; ++f) {
    m.frame.push_back(frame);
    m.line.push_back(0);
    frame += f == frames / 2 ? 2 : 1;
    for (std::size_t k = 0; k < n; ++k) {
      if (u(rng) < 0.05) {
        m.xyz[k].push_back({NaN, NaN, NaN});
      } else {
        m.xyz[k].push_back({coord(rng), coord(rng), coord(rng)});
      }
    }
  }
  return m;
}

/// OpenSim's FileAdapter::tokenize, modelled from its source: cells between delimiters,
/// trimmed; a delimiter at the very end adds no empty cell.
std::vector<std::string> opensim_tokens(const std::string& line, const std::string& delims) {
  std::vector<std::string> tokens;
  std::size_t start = 0, end = 0;
  const auto trimmed = [](std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    const auto e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  while ((end = line.find_first_of(delims, start)) != std::string::npos) {
    tokens.push_back(trimmed(line.substr(start, end - start)));
    start = end + 1;
  }
  if (line.size() > start) tokens.push_back(trimmed(line.substr(start)));
  return tokens;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

struct Case {
  const char* file;
  const char* message;  // the whole message after "PATH"
};

void check_bad(const fs::path& dir, const std::vector<Case>& cases, bool angle) {
  std::set<std::string> covered;
  for (const Case& c : cases) {
    const fs::path file = dir / c.file;
    INFO(file.string());
    covered.insert(c.file);
    try {
      if (file.extension() == ".trc") {
        armfit::read_trc(file);
      } else {
        const armfit::StorageTable t = armfit::read_storage(file);
        if (!angle) FAIL("accepted a bad file");
        armfit::storage_angle(t);
      }
      FAIL("accepted a bad file");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()) == file.string() + c.message);
      CHECK(e.file() == file.string());
    }
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    INFO(e.path().string());
    CHECK(covered.count(e.path().filename().string()) == 1);  // every bad file has its case
  }
}

}  // namespace

TEST_CASE("trc: OpenSim's own example file", "[opensim]") {
  // tests/data/opensim/good/opensim_example_format.trc is opensim-core's
  // OpenSim/Common/Test/exampleFormat.trc unchanged (README.md there).
  const fs::path file = osim_dir / "good" / "opensim_example_format.trc";
  const MarkerData m = armfit::read_trc(file);
  CHECK(m.file == file.string());
  CHECK(m.rate_hz == 100);
  CHECK(m.subject_prefix.empty());
  CHECK(m.names == std::vector<std::string>{"marker1", "marker2", "marker3"});
  CHECK(m.frame == std::vector<long>{1, 2, 3, 4, 5});
  CHECK(m.line == std::vector<int>{6, 7, 8, 9, 10});
  CHECK(is_gap(m.xyz[0][0]));  // empty cells
  CHECK(is_gap(m.xyz[1][2]));  // Nan nan NAN
  CHECK(m.xyz[0][1] == Point3{-0.273, 0.0745, -1.57});
  CHECK(m.xyz[1][0] == Point3{-0.152, 0.245, -1.71});
  CHECK(m.xyz[2][4] == Point3{-0.0517, 0.305, -1.7});
}

TEST_CASE("trc: exporters' layouts read to the numbers of the Vicon CSV reference", "[opensim]") {
  // The same mm numbers as tests/data/vicon/good/reference.csv, as text: both readers divide
  // the same decimal by 1000, so the doubles must be identical.
  const MarkerData ref = armfit::read_vicon_csv(fs::path(ARMFIT_TEST_DATA) / "vicon" / "good" / "reference.csv");
  SECTION("Vicon Nexus style: P1: prefix, CRLF, trailing tabs, blank line before the data") {
    const MarkerData m = armfit::read_trc(osim_dir / "good" / "vicon_style.trc");
    check_identical(m, ref);
    CHECK(m.subject_prefix == "P1");
    CHECK(m.line == std::vector<int>{7, 8, 9, 10});
  }
  SECTION("Cortex style: spaces on line 1, padded values, names off their columns, stale NumFrames") {
    MarkerData m = armfit::read_trc(osim_dir / "good" / "cortex_style.trc");
    CHECK(m.subject_prefix.empty());
    CHECK(m.line == std::vector<int>{6, 7, 8, 9});
    m.subject_prefix = ref.subject_prefix;
    check_identical(m, ref);
  }
  SECTION("cm, NaN gaps, left-out trailing markers, X Y Z labels, a deleted frame, no final newline") {
    const MarkerData m = armfit::read_trc(osim_dir / "good" / "gaps_cm.trc");
    CHECK(m.frame == std::vector<long>{0, 1, 3, 4});
    CHECK(m.line == std::vector<int>{8, 9, 10, 11});
    const auto near = [](const Point3& a, const Point3& b) {
      for (std::size_t d = 0; d < 3; ++d)
        if (!(std::abs(a[d] - b[d]) <= 1e-15)) return false;
      return true;
    };
    for (std::size_t k = 0; k < 3; ++k) CHECK(near(m.xyz[k][0], ref.xyz[k][0]));
    CHECK(near(m.xyz[0][1], ref.xyz[0][1]));
    CHECK(near(m.xyz[1][1], ref.xyz[1][1]));
    CHECK(is_gap(m.xyz[2][1]));  // left out at the end of the line
    CHECK(is_gap(m.xyz[0][2]));  // NaN nan NAN
    CHECK(near(m.xyz[1][2], ref.xyz[1][3]));
    CHECK(near(m.xyz[2][2], ref.xyz[2][3]));
    CHECK(near(m.xyz[0][3], ref.xyz[0][3]));
    CHECK(is_gap(m.xyz[1][3]));  // empty cells
    CHECK(near(m.xyz[2][3], ref.xyz[2][3]));
  }
}

TEST_CASE("trc: format_trc reads back bit for bit", "[opensim]") {
  for (const double rate : {200.0, 119.88012, 1000.0 / 3}) {
    const MarkerData m = random_trial(7, 600, 11, "P2", rate);
    const std::string text = armfit::format_trc(m);
    const MarkerData back = armfit::parse_trc(text, "back.trc");
    check_identical(back, m);
    CHECK(back.line.front() == 7);  // 5 header lines and the blank line
  }
  MarkerData plain = random_trial(2, 3, 5, "", 100);
  check_identical(armfit::parse_trc(armfit::format_trc(plain), "plain.trc"), plain);
}

TEST_CASE("trc: a TRC and a Vicon CSV of the same markers read to the same values", "[opensim]") {
  const MarkerData m = random_trial(5, 400, 23, "P1", 200);
  // Written by both writers: each reads back its own to its precision (Vicon 0.1 um).
  const MarkerData from_csv = armfit::parse_vicon_csv(armfit::format_vicon_csv(m), "m.csv");
  const MarkerData from_trc = armfit::parse_trc(armfit::format_trc(m), "m.trc");
  REQUIRE(from_csv.frame == from_trc.frame);
  REQUIRE(from_csv.names == from_trc.names);
  CHECK(from_csv.subject_prefix == from_trc.subject_prefix);
  double worst = 0;
  for (std::size_t k = 0; k < m.names.size(); ++k)
    for (std::size_t f = 0; f < m.frames(); ++f) {
      CHECK(is_gap(from_csv.xyz[k][f]) == is_gap(from_trc.xyz[k][f]));
      if (!is_gap(from_trc.xyz[k][f]))
        for (std::size_t d = 0; d < 3; ++d) worst = std::max(worst, std::abs(from_csv.xyz[k][f][d] - from_trc.xyz[k][f][d]));
    }
  CHECK(worst <= 5e-8);
  // What the Vicon reader gave, written as a TRC, is read to the same doubles.
  check_identical(armfit::parse_trc(armfit::format_trc(from_csv), "again.trc"), from_csv);
}

TEST_CASE("trc: format_trc has the layout OpenSim's TRCFileAdapter reads", "[opensim]") {
  // The checks of TRCFileAdapter::extendRead (opensim-core), with its tokenizer.
  MarkerData m = random_trial(4, 20, 3, "S1", 250);
  m.xyz[3][19] = {NaN, NaN, NaN};  // a gap in the last cells of the last line
  const std::vector<std::string> lines = lines_of(armfit::format_trc(m));
  REQUIRE(lines.size() == 6 + 20);
  CHECK(opensim_tokens(lines[0], " \t\r")[0] == "PathFileType");
  const auto keys = opensim_tokens(lines[1], "\t\r");
  CHECK(keys == std::vector<std::string>{"DataRate", "CameraRate", "NumFrames", "NumMarkers", "Units", "OrigDataRate",
                                         "OrigDataStartFrame", "OrigNumFrames"});
  const auto values = opensim_tokens(lines[2], "\t\r");
  CHECK(values == std::vector<std::string>{"250", "250", "20", "4", "m", "250", "37", "20"});
  std::vector<std::string> labels;
  for (const auto& t : opensim_tokens(lines[3], "\t\r"))
    if (!t.empty()) labels.push_back(t);
  CHECK(labels == std::vector<std::string>{"Frame#", "Time", "S1:M0.R", "S1:M1 x", "S1:M2 x", "S1:M3.R"});
  std::vector<std::string> xyz;
  for (const auto& t : opensim_tokens(lines[4], "\t\r"))
    if (!t.empty()) xyz.push_back(t);
  CHECK(xyz.size() == 12);
  CHECK(xyz[0] == "X1");
  CHECK(xyz[11] == "Z4");
  CHECK(lines[5].empty());  // the blank line OpenSim skips
  for (std::size_t i = 6; i < lines.size(); ++i) {
    INFO(lines[i]);
    CHECK(opensim_tokens(lines[i], "\t\r").size() == 2 + 3 * 4);  // RowLengthMismatch otherwise
  }
  CHECK(opensim_tokens(lines.back(), "\t\r")[13].empty());  // the trailing gap kept as empty cells
}

TEST_CASE("trc: format_trc refuses what it could not write", "[opensim]") {
  const MarkerData good = random_trial(2, 3, 1, "P1", 100);
  const auto refused = [](MarkerData m) { CHECK_THROWS_AS(armfit::format_trc(m), std::invalid_argument); };
  MarkerData m = good;
  m.rate_hz = 0.5;
  refused(m);
  m = good;
  m.names[1] = "a:b";
  refused(m);
  m = good;
  m.names[1] = "a\tb";
  refused(m);
  m = good;
  m.names[1] = m.names[0];
  refused(m);
  m = good;
  m.xyz[0][1][1] = NaN;
  refused(m);
  m = good;
  m.xyz[0][1][1] = 150;
  refused(m);
  m = good;
  m.frame[2] = m.frame[1];
  refused(m);
  m = good;
  m.xyz[1].pop_back();
  refused(m);
}

TEST_CASE("trc and storage: every bad file is rejected with its own message", "[opensim]") {
  check_bad(osim_dir / "bad",
            {
                {"not_trc.trc", ":1: expected a TRC file, starting \"PathFileType 4 (X/Y/Z) ...\", got \"Trajectories\""},
                {"version3.trc", ":1: PathFileType: expected version 4 (\"PathFileType 4 (X/Y/Z) ...\"), got \"3\""},
                {"no_datarate.trc",
                 ":2: no DataRate key in the header line (expected the keys DataRate CameraRate NumFrames NumMarkers "
                 "Units OrigDataRate OrigDataStartFrame OrigNumFrames), got \"Rate CameraRate NumFrames NumMarkers "
                 "Uni...\""},
                {"values_count.trc", ":3: 7 header values for the 8 keys of line 2"},
                {"unknown_units.trc", ":3: Units: unknown unit \"in\" (expected mm, cm or m)"},
                {"rate_zero.trc", ":3: DataRate: expected a positive number of frames per second, got \"0\""},
                {"nummarkers_mismatch.trc", ":4: marker names: 2 marker names, but the header says NumMarkers 3"},
                {"duplicate_marker.trc", ":4: marker names: duplicated marker name \"ShoTop\" (markers 1 and 2)"},
                {"no_frame_column.trc",
                 ":4: marker names: expected the names line to start \"Frame#<tab>Time\", got \"Time ShoTop ElbOut\""},
                {"bad_xyz_label.trc", ":5: coordinate labels: label 5 is \"Z2\", expected Y2 (for marker ElbOut)"},
                {"header_only.trc", ":5: no data lines after the header"},
                {"non_numeric.trc", ":8: ElbOut Y: expected a number, got \"abc\""},
                {"partial_gap.trc", ":8: ShoTop: Y empty or NaN but X and Z given (a gap leaves all of X, Y, Z empty)"},
                {"partial_triple.trc",
                 ":8: too few cells: 6 of 8 (a marker's X, Y and Z are left out together or not at all)"},
                {"space_separated_rows.trc", ":8: too few cells: 1 of 8 (cells are separated by tabs, not spaces)"},
                {"too_many_cells.trc", ":8: too many cells: cell 9 is \"7\", beyond the 8 columns of the header"},
                {"far_away.trc",
                 ":7: ShoTop X: \"102.5\" is not a plausible position (more than 100 m from the origin; wrong Units?)"},
                {"time_not_increasing.trc", ":9: Time: Time 0.005 given twice (first on line 8)"},
                {"time_vs_rate.trc",
                 ":8: Time: Time 0.005 is 0.005 s after the first frame, but frame 2 at DataRate 100 Hz is 0.01 s "
                 "after frame 1 (DataRate wrong?)"},
                {"frame_repeated.trc", ":9: Frame#: frame 2 given twice (first on line 8)"},
                {"truncated.trc", ":9: truncated: 5 of 8 cells (the file ends inside this line)"},
                {"data_after_blank.trc",
                 ":10: more data after the blank line that ends the data on line 9 (a blank line ends the data)"},
                // Storage files of the same folder, checked by the next test case.
                {"bad_indegrees.sto", ":5: inDegrees: expected yes or no, got \"maybe\""},
                {"contradicting_units.sto", ":6: \"Angles are in radians.\" contradicts line 5"},
                {"data_after_blank.sto",
                 ":11: more data after the blank line that ends the rows on line 10 (a blank line ends the rows)"},
                {"datatype_vec3.sto", ":3: DataType: only DataType=double is read (one number per column), got \"Vec3\""},
                {"duplicate_key.sto", ":6: inDegrees: given twice (first inDegrees=\"yes\")"},
                {"duplicate_label.sto", ":7: column label \"elbow_flex\" given twice (columns 2 and 3)"},
                {"empty_label.sto", ":7: column label 2 is empty"},
                {"infinite_time.sto", ":10: time: expected a finite number, got \"inf\""},
                {"missing_value.sto", ":9: elbow_flex: missing value"},
                {"ncolumns_mismatch.sto", ":4: nColumns: 2 columns, but the label line (line 7) has 3 (time included)"},
                {"no_endheader.sto",
                 ": no endheader line: the header must end with a line \"endheader\" before the column labels (line 6 "
                 "reads like them)"},
                {"no_labels.sto", ":6: no column labels after endheader"},
                {"no_rows.sto", ":7: no data rows after the column labels"},
                {"no_time.sto", ":7: no time column: the first column label is \"t\" (expected \"time\")"},
                {"non_numeric.sto", ":9: elbow_flex_speed: expected a number, got \"-1O\""},
                {"nrows_mismatch.sto", ":3: nRows: 4 rows, but the file has 3 data rows (lines 8 to 10)"},
                {"nrows_not_a_number.sto", ":3: nRows: expected a whole number of rows, got \"three\""},
                {"time_decreasing.sto", ":10: time: time 0.004 after time 0.005 (time must increase)"},
                {"time_repeated.sto", ":10: time: time 0.005 given twice (first on line 9)"},
                {"too_few_cells.sto", ":9: too few cells: 2 of 3 cells (time, elbow_flex, elbow_flex_speed)"},
                {"too_many_cells.sto", ":9: too many cells: cell 4 is \"3\", beyond the 3 column labels"},
                {"version9.sto", ":2: version: version \"9\" is not supported (expected 1, 2 or 3, or none for old files)"},
            },
            false);
}

TEST_CASE("storage: real and exporters' layouts", "[opensim]") {
  SECTION("an excerpt of opensim-core's arm26_InverseKinematics.mot: SIMM header, no inDegrees") {
    const fs::path file = osim_dir / "good" / "arm26_ik_excerpt.mot";
    const armfit::StorageTable s = armfit::read_storage(file);
    CHECK(s.name == "inverse kinematics");
    REQUIRE(s.labels.size() == 12);
    CHECK(s.labels[2] == "r_elbow_flex");
    CHECK(s.columns[0] == std::vector<double>{0.0, 0.00833333, 0.01666667, 0.025, 0.03333333});
    CHECK(s.columns[2] == std::vector<double>{0.89932091, 0.92606446, 0.95466896, 0.98516023, 1.16797448});
    CHECK(s.line == std::vector<int>{13, 14, 15, 16, 17});
    CHECK_FALSE(s.in_degrees_given);
    CHECK(s.header.at("nColumns") == "12");
    // The unit is not guessed; given, the arm26 angle (r_elbow_flex) is found by its suffix.
    CHECK_THROWS_WITH(armfit::storage_angle(s), Catch::Contains("does not say whether angles are in degrees"));
    const armfit::AngleRecording a = armfit::storage_angle(s, "", armfit::AngleUnit::radians);
    CHECK(a.t == s.columns[0]);
    CHECK(a.theta == s.columns[2]);
    CHECK(a.line == s.line);
    CHECK(a.rate_hz == Approx(120).epsilon(1e-6));  // 8-decimal times: steps 1.2e-6 apart, allowed
  }
  SECTION("OpenSim 3 IK output (legacy Storage writer): degrees, padded fixed decimals, t before 0") {
    const armfit::StorageTable s = armfit::read_storage(osim_dir / "good" / "ik_legacy_degrees.mot");
    CHECK(s.name == "drop01_ik");
    CHECK(s.in_degrees_given);
    CHECK(s.in_degrees);
    CHECK(s.header.at("version") == "1");
    CHECK(s.header.at("inDegrees") == "yes");
    const armfit::AngleRecording a = armfit::storage_angle(s);
    REQUIRE(a.t.size() == 10);
    CHECK(a.t.front() == -0.01);  // raw times: the caller shifts them to the release
    CHECK(a.theta[0] == Approx(pi / 2).epsilon(1e-15));
    CHECK(a.theta[5] == Approx(s.columns[2][5] * pi / 180).epsilon(1e-15));
    CHECK(a.rate_hz == Approx(200).epsilon(1e-9));
    CHECK(a.line.front() == 12);
    // The same with the unit given as the header says it; contradicting it is refused.
    CHECK(armfit::storage_angle(s, "r_elbow_flex", armfit::AngleUnit::degrees).theta == a.theta);
    CHECK_THROWS_WITH(armfit::storage_angle(s, "", armfit::AngleUnit::radians),
                      Catch::EndsWith("r_elbow_flex: the unit given is radians but the header says inDegrees=yes"));
    CHECK_THROWS_WITH(armfit::storage_angle(s, "elbow"),
                      Catch::EndsWith("elbow: no such column (the file has time, r_shoulder_elev, r_elbow_flex, pro_sup)"));
  }
  SECTION("OpenSim 4 STOFileAdapter (version=3): blank name line, state paths, CRLF, a hole") {
    const armfit::StorageTable s = armfit::read_storage(osim_dir / "good" / "opensim4_states.sto");
    CHECK(s.name.empty());
    CHECK(s.header.at("OpenSimVersion") == "4.5-2024-01-10-34fd6af");
    const armfit::AngleRecording a = armfit::storage_angle(s);  // the /value, not the /speed
    CHECK(a.theta == std::vector<double>{1.5707963267948966, 1.5690000000000002, 1.5636, 1.5546, 1.5258});
    CHECK(a.t == std::vector<double>{0, 0.01, 0.02, 0.03, 0.05});
    CHECK(a.rate_hz == Approx(100).epsilon(1e-12));  // 5 spacings over 0.05 s
  }
  SECTION("space-separated, no version, no nRows") {
    const armfit::StorageTable s = armfit::read_storage(osim_dir / "good" / "space_separated.sto");
    CHECK(s.labels == std::vector<std::string>{"time", "elbow_flex"});
    CHECK(s.columns[1] == std::vector<double>{1.5, 1.4, 1.25});
    CHECK(armfit::storage_angle(s).rate_hz == Approx(10).epsilon(1e-12));
  }
}

TEST_CASE("storage: angle recordings that cannot be taken", "[opensim]") {
  check_bad(osim_dir / "angle_bad",
            {
                {"no_indegrees.sto",
                 ": elbow_flex: the header does not say whether angles are in degrees or radians (no inDegrees line; "
                 "OpenSim then assumes radians, but such files in degrees exist); add inDegrees=yes or "
                 "inDegrees=no to the header, or give the unit"},
                {"no_elbow_column.sto",
                 ": no elbow angle column (elbow_flex, or a label ending in elbow_flex such as r_elbow_flex or "
                 "/jointset/elbow/elbow_flex/value, or elbow_flex_r / elbow_flex_l); the file has time, knee_angle_r, "
                 "hip_flexion_r; name the column"},
                {"only_speed.sto",
                 ": no elbow angle column (elbow_flex, or a label ending in elbow_flex such as r_elbow_flex or "
                 "/jointset/elbow/elbow_flex/value, or elbow_flex_r / elbow_flex_l); the file has time, "
                 "/jointset/elbow/elbow_flex/speed, elbow_flex_u; name the column"},
                {"two_elbow_columns.sto", ": several elbow angle columns: elbow_flex_r, elbow_flex_l; name the one to use"},
                {"nonuniform.sto",
                 ":10: time: non-uniform spacing: time = 0.0101 is 0.0051 s after the previous sample, the usual step "
                 "is 0.005 s"},
                {"degrees_marked_radians.sto",
                 ":8: elbow_flex: 90 radians is not an elbow angle (|theta| > 2 pi rad; in degrees? then the header "
                 "needs inDegrees=yes)"},
                {"nan_angle.sto", ":9: elbow_flex: NaN: the elbow angle is missing at this time"},
                {"one_row.sto", ":8: only 1 row (at least 2 are needed)"},
            },
            true);
}

TEST_CASE("storage: format_storage reads back bit for bit", "[opensim]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<std::string> labels = {"time", "elbow_flex", "elbow_flex_speed", "/jointset/elbow/elbow_flex/value"};
  std::vector<std::vector<double>> columns(labels.size());
  double t = -0.1;
  for (int i = 0; i < 500; ++i) {
    columns[0].push_back(t);
    t += 0.001 * (1 + 0.5 * u(rng));  // variable steps, arbitrary bits
    columns[1].push_back(u(rng) * 3);
    columns[2].push_back(u(rng) * 1e3 * std::pow(10.0, 10 * u(rng)));
    columns[3].push_back(i == 3 ? -0.0 : i == 4 ? 4.9406564584124654e-324 : i == 5 ? 1e300 : u(rng) * 1e-7);
  }
  for (const bool degrees : {false, true}) {
    const std::string text = armfit::format_storage(labels, columns, "fitted drop 3", degrees);
    const armfit::StorageTable s = armfit::parse_storage(text, "back.sto");
    CHECK(s.name == "fitted drop 3");
    CHECK(s.in_degrees == degrees);
    CHECK(s.in_degrees_given);
    REQUIRE(s.labels == labels);
    std::size_t differ = 0;
    for (std::size_t j = 0; j < labels.size(); ++j) {
      REQUIRE(s.columns[j].size() == columns[j].size());
      for (std::size_t i = 0; i < columns[j].size(); ++i) differ += !same_bits(s.columns[j][i], columns[j][i]);
    }
    CHECK(differ == 0);
    CHECK(s.line.front() == 8);
  }
}

TEST_CASE("storage: format_storage has the layout OpenSim's Storage reads", "[opensim]") {
  // Storage::parseHeaders (version <= 1: exactly nRows rows of nColumns numbers read with
  // >>, labels split at whitespace) and STOFileAdapter (endheader, "time" first, tabs).
  const std::vector<std::string> labels = {"time", "elbow_flex", "speed"};
  const std::vector<std::vector<double>> columns = {{0, 0.005, 0.01}, {1.5, 1.25, -2e-9}, {0, -50, 1e21}};
  const std::string text = armfit::format_storage(labels, columns, "sim", false);
  const std::vector<std::string> lines = lines_of(text);
  REQUIRE(lines.size() == 6 + 1 + 3);
  CHECK(lines[0] == "sim");
  CHECK(lines[1] == "version=1");
  CHECK(lines[2] == "nRows=3");
  CHECK(lines[3] == "nColumns=3");
  CHECK(lines[4] == "inDegrees=no");
  CHECK(lines[5] == "endheader");
  CHECK(opensim_tokens(lines[6], "	") == labels);
  std::istringstream data(text.substr(text.find(lines[7])));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      double v = NaN;
      data >> v;
      CHECK(v == columns[j][i]);
    }
  CHECK(data.good());
}

TEST_CASE("storage: format_storage refuses what OpenSim could not read back", "[opensim]") {
  const std::vector<std::string> labels = {"time", "a"};
  const std::vector<std::vector<double>> columns = {{0, 1}, {2, 3}};
  CHECK_NOTHROW(armfit::format_storage(labels, columns, "n", true));
  const auto refused = [](std::vector<std::string> l, std::vector<std::vector<double>> c, std::string name) {
    CHECK_THROWS_AS(armfit::format_storage(l, c, name, false), std::invalid_argument);
  };
  refused({"t", "a"}, columns, "n");
  refused({"time", "a b"}, columns, "n");
  refused({"time", "time"}, columns, "n");
  refused(labels, {{0, 1}}, "n");
  refused(labels, {{0, 1}, {2}}, "n");
  refused(labels, {{0, 0}, {2, 3}}, "n");
  refused(labels, {{0, 1}, {2, NaN}}, "n");
  refused(labels, {{}, {}}, "n");
  refused(labels, columns, "");
  refused(labels, columns, "a=b");
  refused(labels, columns, "endheader");
  refused(labels, columns, "two\nlines");
}
