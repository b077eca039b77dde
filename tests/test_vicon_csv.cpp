// Vicon Nexus CSV and plain angle CSV: written data read back, every accepted variation of
// a real export reads to the same numbers, every kind of bad input gets its own message.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "recordings/angle_csv.hpp"
#include "recordings/vicon_csv.hpp"

namespace fs = std::filesystem;
using armfit::InputError;
using armfit::MarkerData;
using armfit::Point3;

namespace {

const fs::path vicon_dir = fs::path(ARMFIT_TEST_DATA) / "vicon";
const double NaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> directory_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool is_gap(const Point3& p) { return std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2]); }

/// The numbers of tests/data/vicon/good/reference.csv, typed in here in mm from the file,
/// frame by frame, markers ShoTop, ElbOut, WriA.
const std::array<std::array<Point3, 3>, 4> reference_mm = {{
    {{{102.5, -33.25, 1450.125}, {110.75, -40.5, 1160.25}, {350.125, -35, 1150.5}}},
    {{{102.5, -33.25, 1450}, {110.75, -40.5, 1160}, {340.5, -35.25, 1100.75}}},
    {{{102.25, -33, 1449.875}, {110.5, -40.25, 1159.75}, {320.25, -35.5, 1050.125}}},
    {{{102, -32.75, 1449.75}, {110.25, -40, 1159.5}, {290.5, -36, 1010.25}}},
}};

/// A random trial: `n` markers, `frames` frames from frame 37 (with one frame number
/// skipped), about 5 % of the points gaps, coordinates in +-3 m with arbitrary bits.
MarkerData random_trial(std::size_t n, std::size_t frames, std::uint32_t seed, const std::string& prefix) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MarkerData m;
  m.file = "generated";
  m.rate_hz = 200;
  m.subject_prefix = prefix;
  for (std::size_t k = 0; k < n; ++k) m.names.push_back("Marker" + std::to_string(k));
  m.xyz.assign(n, {});
  long f = 37;
  for (std::size_t i = 0; i < frames; ++i) {
    m.frame.push_back(f);
    f += i == frames / 2 ? 2 : 1;
    m.line.push_back(0);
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

void check_same_trial(const MarkerData& back, const MarkerData& m, double tol) {
  REQUIRE(back.names == m.names);
  CHECK(back.subject_prefix == m.subject_prefix);
  CHECK(back.rate_hz == m.rate_hz);
  CHECK(back.frame == m.frame);
  REQUIRE(back.xyz.size() == m.xyz.size());
  std::size_t bad = 0, gaps = 0;
  for (std::size_t k = 0; k < m.xyz.size(); ++k) {
    REQUIRE(back.xyz[k].size() == m.xyz[k].size());
    for (std::size_t i = 0; i < m.xyz[k].size(); ++i) {
      const Point3 &a = back.xyz[k][i], &b = m.xyz[k][i];
      if (is_gap(b)) {
        ++gaps;
        if (!is_gap(a)) ++bad;
        continue;
      }
      for (std::size_t d = 0; d < 3; ++d) {
        if (!(std::abs(a[d] - b[d]) <= tol)) ++bad;
      }
    }
  }
  CHECK(bad == 0);
  INFO("gaps " << gaps);
}

}  // namespace

TEST_CASE("vicon csv: format_vicon_csv -> parse_vicon_csv round trip", "[recordings]") {
  for (const std::string prefix : {"P1", "", "Subject01"}) {
    INFO("prefix '" << prefix << "'");
    MarkerData m = random_trial(8, 300, 20240611u + static_cast<std::uint32_t>(prefix.size()), prefix);
    m.rate_hz = prefix.empty() ? 199.5 : 200;
    m.xyz[3][0] = {0.0, -0.0, 100.0};  // exact extremes: zero, negative zero, the 100 m limit
    m.xyz[4][1] = {-100.0, 1e-9, -2.5e-8};
    const std::string text = armfit::format_vicon_csv(m);
    const MarkerData back = armfit::parse_vicon_csv(text, "mem.csv");
    CHECK(back.file == "mem.csv");
    // 4 decimals in mm round to 5e-8 m; 1e-7 m is the promise.
    check_same_trial(back, m, 1e-7);
    CHECK(back.line.front() == 6);
    CHECK(back.line.back() == 305);
    // The text is stable under a second round trip, and uses CRLF throughout.
    CHECK(armfit::format_vicon_csv(back) == text);
    std::size_t lf = 0, crlf = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++lf;
        if (i > 0 && text[i - 1] == '\r') ++crlf;
      }
    }
    CHECK(lf == 305);
    CHECK(crlf == lf);
    const std::string head = prefix.empty() ? ",,Marker0,,,Marker1" : ",," + prefix + ":Marker0,,," + prefix + ":Marker1";
    CHECK_THAT(text, Catch::StartsWith(std::string("Trajectories\r\n") + (prefix.empty() ? "199.5" : "200") + "\r\n" + head));
  }

  SECTION("the layout of a small export") {
    MarkerData m;
    m.rate_hz = 100;
    m.subject_prefix = "P2";
    m.names = {"ElbIn", "Hand"};
    m.frame = {1, 2};
    m.xyz = {{{0.1, -0.2, 1.25}, {NaN, NaN, NaN}}, {{0.5, 0.000123456, 0}, {0.5, 0.6, 0.7}}};
    CHECK(armfit::format_vicon_csv(m) ==
          "Trajectories\r\n100\r\n,,P2:ElbIn,,,P2:Hand,,\r\nFrame,Sub Frame,X,Y,Z,X,Y,Z\r\n"
          ",,mm,mm,mm,mm,mm,mm\r\n"
          "1,0,100.0000,-200.0000,1250.0000,500.0000,0.1235,0.0000\r\n"
          "2,0,,,,500.0000,600.0000,700.0000\r\n");
  }
}

TEST_CASE("vicon csv: format_vicon_csv rejects data it could not read back", "[recordings]") {
  const MarkerData good = random_trial(2, 3, 5, "P1");
  CHECK_NOTHROW(armfit::format_vicon_csv(good));
  const std::vector<std::pair<const char*, void (*)(MarkerData&)>> cases = {
      {"no markers", [](MarkerData& m) { m.names.clear(); m.xyz.clear(); }},
      {"no frames", [](MarkerData& m) { m.frame.clear(); for (auto& v : m.xyz) v.clear(); }},
      {"names but", [](MarkerData& m) { m.xyz.pop_back(); }},
      {"points for", [](MarkerData& m) { m.xyz[1].pop_back(); }},
      {"frame rate", [](MarkerData& m) { m.rate_hz = 0; }},
      {"frame rate", [](MarkerData& m) { m.rate_hz = std::numeric_limits<double>::infinity(); }},
      {"frame 37 after frame 37", [](MarkerData& m) { m.frame[1] = m.frame[0]; }},
      {"holds ',' or ':'", [](MarkerData& m) { m.names[0] = "a,b"; }},
      {"holds ',' or ':'", [](MarkerData& m) { m.names[0] = "P1:ShoTop"; }},
      {"holds ',' or ':'", [](MarkerData& m) { m.subject_prefix = "a:b"; }},
      {"is empty", [](MarkerData& m) { m.names[1] = ""; }},
      {"control character", [](MarkerData& m) { m.names[1] = "a\nb"; }},
      {"starts or ends with a space", [](MarkerData& m) { m.names[1] = "Hand "; }},
      {"given twice", [](MarkerData& m) { m.names[1] = m.names[0]; }},
      {"only some coordinates are NaN", [](MarkerData& m) { m.xyz[0][1] = {1.0, NaN, 1.0}; }},
      {"not finite or beyond 100 m", [](MarkerData& m) { m.xyz[1][2][2] = 100.5; }},
      {"not finite or beyond 100 m", [](MarkerData& m) { m.xyz[1][2][0] = -std::numeric_limits<double>::infinity(); }},
  };
  for (const auto& [fragment, spoil] : cases) {
    INFO(fragment);
    MarkerData m = good;
    m.frame = {37, 38, 39};
    spoil(m);
    CHECK_THROWS_AS(armfit::format_vicon_csv(m), std::invalid_argument);
    CHECK_THROWS_WITH(armfit::format_vicon_csv(m), Catch::Contains(fragment));
  }
}

TEST_CASE("vicon csv: every accepted variation reads to the same numbers", "[recordings]") {
  struct Variant {
    const char* file;
    const char* prefix;
    int first_line;                        // line of frame 1
    std::set<std::pair<int, int>> gaps;    // (frame index, marker index)
  };
  const std::vector<Variant> variants = {
      {"reference.csv", "P1", 6, {}},
      {"crlf.csv", "P1", 6, {}},
      {"cr_only.csv", "P1", 6, {}},
      {"no_final_newline.csv", "P1", 6, {}},
      {"padded_commas.csv", "P1", 15, {}},
      {"sections_before_after.csv", "P1", 15, {}},
      {"gaps.csv", "P1", 6, {{1, 1}, {2, 2}, {3, 1}}},
      {"other_prefix.csv", "Subject01", 6, {}},
      {"no_prefix.csv", "", 6, {}},
      {"mixed_prefix.csv", "P1", 6, {}},  // P1:ShoTop, P2:ElbOut, WriA: the first prefix is kept
      {"bom.csv", "P1", 6, {}},
      {"cm_units.csv", "P1", 6, {}},
      {"m_units.csv", "P1", 6, {}},
      {"rate_decimal_empty_subframe.csv", "P1", 6, {}},
      {"spaces_around_cells.csv", "P1", 6, {}},
  };
  std::set<std::string> covered;
  for (const Variant& v : variants) {
    const fs::path file = vicon_dir / "good" / v.file;
    INFO(file.string());
    covered.insert(v.file);
    const MarkerData m = armfit::read_vicon_csv(file);
    CHECK(m.file == file.string());
    CHECK(m.rate_hz == 200);
    CHECK(m.subject_prefix == v.prefix);
    CHECK(m.names == std::vector<std::string>{"ShoTop", "ElbOut", "WriA"});
    CHECK(m.frame == std::vector<long>{1, 2, 3, 4});
    CHECK(m.line == std::vector<int>{v.first_line, v.first_line + 1, v.first_line + 2, v.first_line + 3});
    REQUIRE(m.xyz.size() == 3);
    for (int k = 0; k < 3; ++k) {
      REQUIRE(m.xyz[k].size() == 4);
      for (int i = 0; i < 4; ++i) {
        INFO("marker " << k << ", frame index " << i);
        const Point3& p = m.xyz[k][i];
        if (v.gaps.count({i, k})) {
          CHECK(is_gap(p));
          continue;
        }
        for (int d = 0; d < 3; ++d) CHECK(std::abs(p[d] - reference_mm[i][k][d] / 1000) <= 1e-12);
      }
    }
    CHECK(m.find("ElbOut") == std::size_t{1});
  }
  for (const std::string& name : directory_names(vicon_dir / "good")) {
    INFO(name);
    CHECK(covered.count(name) == 1);
  }
}

TEST_CASE("vicon csv: parse_vicon_csv of text in memory", "[recordings]") {
  const std::string text =
      "\xEF\xBB\xBFJoints\r100\r,,X:Elbow,,,\r\r"
      "Trajectories\r200.0\r,,ShoTop,,,\rFrame,Sub Frame,x,y,z\r,,m,cm,mm\r"
      "10,,1,2,3\r11, 0 , -1 , -2 , -3 \r";
  const MarkerData m = armfit::parse_vicon_csv(text, "memory");
  CHECK(m.file == "memory");
  CHECK(m.subject_prefix.empty());
  CHECK(m.frame == std::vector<long>{10, 11});
  CHECK(m.line == std::vector<int>{10, 11});
  REQUIRE(m.xyz.size() == 1);
  CHECK(m.xyz[0][0] == Point3{1, 0.02, 0.003});
  CHECK(m.xyz[0][1] == Point3{-1, -0.02, -0.003});
  CHECK_THROWS_WITH(armfit::parse_vicon_csv("", "memory"), "memory: file is empty");

  SECTION("UTF-8 is checked strictly; a control byte anywhere makes it binary") {
    const std::string head = "Trajectories\n200\n,,";
    const std::string tail = ",,\nFrame,Sub Frame,X,Y,Z\n,,mm,mm,mm\n1,0,1,2,3\n";
    const MarkerData u = armfit::parse_vicon_csv(head + "Pr\xC3\xBC" "fling:H\xC3\xA4nde\xF0\x9F\x98\x80" + tail, "u.csv");
    CHECK(u.subject_prefix == "Pr\xC3\xBC" "fling");
    CHECK(u.names == std::vector<std::string>{"H\xC3\xA4nde\xF0\x9F\x98\x80"});
    for (const char* bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\x80", "\xFF"}) {
      INFO(bad);
      CHECK_THROWS_WITH(armfit::parse_vicon_csv(head + "A" + bad + tail, "u.csv"),
                        Catch::StartsWith("u.csv:3: invalid UTF-8 (byte 0x") && Catch::Contains("in column 4)"));
    }
    CHECK_THROWS_WITH(armfit::parse_vicon_csv(head + "A\xFF" + tail + "\x01", "u.csv"),
                      "u.csv:7: not a text file (byte 0x01 in column 1)");
    CHECK_THROWS_WITH(armfit::parse_vicon_csv("Trajectories\r\n200\r\r\n\x7f", "u.csv"),
                      "u.csv:4: not a text file (byte 0x7f in column 1)");
  }
  CHECK_THROWS_WITH(armfit::parse_vicon_csv("Trajectories\n200\n,,a,,\n", "m.csv"),
                    "m.csv:3: truncated: the Trajectories header ends before the column line (end of file)");
}

TEST_CASE("vicon csv: every bad input is rejected with its own message", "[recordings]") {
  struct Case {
    const char* file;
    const char* fragment;
  };
  // The fragment includes "name:LINE:" where the line matters to the user.
  const std::vector<Case> cases = {
      {"empty.csv", "empty.csv: file is empty"},
      {"blank_lines_only.csv", "blank_lines_only.csv: file is empty (only blank lines)"},
      {"binary.csv", "binary.csv:1: not a text file (byte 0x18 in column 4)"},
      {"nul_byte.csv", "nul_byte.csv:7: not a text file (byte 0x00 in column 6)"},
      {"latin1_name.csv", "latin1_name.csv:3: invalid UTF-8 (byte 0xf6 in column 22)"},
      {"no_trajectories.csv", "no_trajectories.csv: no Trajectories section (sections found: Devices)"},
      {"no_blank_before_trajectories.csv",
       "no_blank_before_trajectories.csv: no Trajectories section (sections found: Devices); line 9 reads "
       "\"Trajectories\" but a section must start after a blank line"},
      {"truncated_header.csv",
       "truncated_header.csv:4: truncated: the Trajectories header ends before the units line (end of file)"},
      {"header_then_blank.csv",
       "header_then_blank.csv:4: truncated: the Trajectories header ends before the column line (blank line)"},
      {"no_marker_names.csv", "no_marker_names.csv:3: truncated: the Trajectories header ends before the marker names line (blank line)"},
      {"truncated_last_line.csv", "truncated_last_line.csv:10: truncated: 14 of 32 cells"},
      {"short_line.csv", "short_line.csv:7: too few cells: 8 of 11"},
      {"section_not_separated.csv",
       "section_not_separated.csv:10: Frame: expected a whole frame number, got \"Devices\" (is the blank line "
       "before a new section missing?)"},
      {"rate_zero.csv", "rate_zero.csv:2: frame rate: expected a positive number of frames per second, got \"0\""},
      {"rate_negative.csv", "rate_negative.csv:2: frame rate: expected a positive number of frames per second, got \"-200\""},
      {"rate_text.csv", "rate_text.csv:2: frame rate: expected a positive number of frames per second, got \"fast\""},
      {"rate_inf.csv", "rate_inf.csv:2: frame rate: expected a positive number of frames per second, got \"inf\""},
      {"rate_too_high.csv", "rate_too_high.csv:2: frame rate: \"1e9\" frames per second is outside 1 to 100000 (a frame rate typed wrong?)"},
      {"rate_extra_cell.csv", "rate_extra_cell.csv:2: frame rate: expected only the rate on its line, got \"200,Hz\""},
      {"name_off_triple.csv",
       "name_off_triple.csv:3: marker names: \"P1:ElbOut\" in column 7 is not on the X column of an X,Y,Z triple"},
      {"name_missing_triple.csv", "name_missing_triple.csv:3: marker names: columns 6-8 have no marker name"},
      {"name_in_frame_column.csv",
       "name_in_frame_column.csv:3: marker names: column 1 (under Frame) must be empty, got \"P1:ShoTop\""},
      {"empty_marker_name.csv", "empty_marker_name.csv:3: marker names: \"P1:\" in column 6 has no marker name after the prefix"},
      {"duplicate_marker.csv", "duplicate_marker.csv:3: marker names: duplicated marker name \"ShoTop\" (columns 3 and 9)"},
      {"duplicate_after_prefix.csv",
       "duplicate_after_prefix.csv:3: marker names: duplicated marker name \"ElbOut\" (columns 6 and 9)"},
      {"names_line_missing.csv", "names_line_missing.csv:3: marker names: expected the marker names line"},
      {"column_line_bad.csv",
       "column_line_bad.csv:4: expected the column line to start \"Frame,Sub Frame\", got \"Frame,Subframe,X,Y,Z"},
      {"column_label_wrong.csv", "column_label_wrong.csv:4: column line: column 8: expected Z, got \"Q\""},
      {"column_count_mismatch.csv", "column_count_mismatch.csv:4: column line: 6 X,Y,Z columns for 3 marker names (expected 9)"},
      {"column_count_partial.csv", "column_count_partial.csv:4: column line: 10 X,Y,Z columns for 3 marker names (expected 9)"},
      {"unit_unknown.csv", "unit_unknown.csv:5: ElbOut X: unknown unit \"in\" (expected mm, cm or m)"},
      {"unit_missing.csv", "unit_missing.csv:5: WriA Z: no unit (expected mm, cm or m)"},
      {"units_line_missing.csv", "units_line_missing.csv:5: expected the units line (,,mm,mm,mm,...), got \"1,0,102.5"},
      {"non_numeric.csv", "non_numeric.csv:9: ElbIn Y: expected a number, got \"abc\""},
      {"nan_cell.csv", "nan_cell.csv:9: ElbIn Y: expected a finite number, got \"NaN\""},
      {"inf_cell.csv", "inf_cell.csv:9: WriA Z: expected a finite number, got \"-inf\""},
      {"out_of_range.csv", "out_of_range.csv:8: ShoTop X: number \"1e400\" is out of range"},
      {"absurd_value.csv",
       "absurd_value.csv:8: ShoTop Z: \"123456.7\" is not a plausible position (more than 100 m from the origin"},
      {"partial_gap.csv", "partial_gap.csv:7: ElbIn: Y empty but X and Z given (a gap leaves all of X, Y, Z empty)"},
      {"partial_gap_two.csv", "partial_gap_two.csv:7: WriA: X and Z empty but Y given"},
      {"frame_decreasing.csv", "frame_decreasing.csv:12: Frame: frame 5 after frame 7 (frames must increase)"},
      {"frame_duplicate.csv", "frame_duplicate.csv:10: Frame: frame 4 given twice (first on line 9)"},
      {"frame_not_integer.csv", "frame_not_integer.csv:7: Frame: expected a whole frame number, got \"2.5\""},
      {"frame_empty.csv", "frame_empty.csv:7: Frame: expected a whole frame number, got \"\""},
      {"subframe_nonzero.csv", "subframe_nonzero.csv:8: Sub Frame: expected 0 or nothing (sub-frames are not supported), got \"1\""},
      {"no_data.csv", "no_data.csv:5: the Trajectories section has no data lines after the units line"},
      {"no_data_eof.csv", "no_data_eof.csv:5: the Trajectories section has no data lines after the units line"},
      {"extra_cells.csv", "extra_cells.csv:7: too many cells: cell 13 is \"12.5\", beyond the 11 columns of the header"},
      {"two_trajectories.csv", "two_trajectories.csv:11: a second Trajectories section (the first starts on line 1)"},
      // Not files of their own: a path that does not exist, and the directory itself.
      {"does_not_exist.csv", "does_not_exist.csv: file not found"},
      {"", "bad: is a directory, not a file"},
  };
  const fs::path bad_dir = vicon_dir / "bad";
  std::set<std::string> covered;
  for (const Case& c : cases) {
    const fs::path file = c.file[0] ? bad_dir / c.file : bad_dir;
    INFO(file.string());
    covered.insert(c.file);
    try {
      armfit::read_vicon_csv(file);
      FAIL("accepted a bad file");
    } catch (const InputError& e) {
      const std::string what = e.what();
      CHECK_THAT(what, Catch::Contains(c.fragment));
      CHECK_THAT(what, Catch::StartsWith(file.string()));
      CHECK(what.find('\n') == std::string::npos);
      CHECK(e.file() == file.string());
    }
  }
  for (const std::string& name : directory_names(bad_dir)) {
    INFO(name);
    CHECK(covered.count(name) == 1);
  }

  SECTION("line and field are available separately") {
    try {
      armfit::read_vicon_csv(bad_dir / "non_numeric.csv");
      FAIL("accepted a bad file");
    } catch (const InputError& e) {
      CHECK(e.line() == 9);
      CHECK(e.field() == "ElbIn Y");
      CHECK(e.reason() == "expected a number, got \"abc\"");
    }
  }
}

// Speed is measured in armfit_bench, not here; this checks a full-size trial reads back.
TEST_CASE("vicon csv: a full 10 s, 200 Hz, 10-marker trial round-trips", "[recordings]") {
  const MarkerData m = random_trial(10, 2000, 99, "P3");
  const MarkerData back = armfit::parse_vicon_csv(armfit::format_vicon_csv(m), "full.csv");
  check_same_trial(back, m, 1e-7);
}

TEST_CASE("angle csv: good files", "[recordings]") {
  const fs::path file = vicon_dir / "angle" / "good.csv";  // BOM, CRLF, comment, blank lines, padding
  const armfit::AngleRecording r = armfit::read_angle_csv(file);
  CHECK(r.file == file.string());
  CHECK(r.t == std::vector<double>{-0.010, -0.005, 0.0, 0.005, 0.010, 0.015});
  CHECK(r.theta == std::vector<double>{1.5708, 1.5708, 1.5708, 1.5702, 1.5685, 1.5656});
  CHECK(r.line == std::vector<int>{4, 5, 7, 8, 9, 10});
  CHECK(r.rate_hz == Approx(200).epsilon(1e-12));

  const armfit::AngleRecording p = armfit::read_angle_csv(vicon_dir / "angle" / "plain.csv");
  CHECK(p.t.size() == 3);
  CHECK(p.rate_hz == Approx(400).epsilon(1e-12));

  SECTION("uniform spacing within 1e-6 relative, rate inferred") {
    // 1 kHz written in shortest form of i * 0.001 (not exact in binary) is uniform.
    std::string text = "t,theta\n";
    for (int i = -50; i <= 1000; ++i) text += std::to_string(i * 0.001) + ",1.0\n";
    const armfit::AngleRecording k = armfit::parse_angle_csv(text, "k.csv");
    CHECK(k.t.size() == 1051);
    CHECK(k.rate_hz == Approx(1000).epsilon(1e-9));
    CHECK_NOTHROW(armfit::parse_angle_csv("t,theta\n0,1\n0.01,1\n0.0200000001,1\n", "ok.csv"));
    CHECK_THROWS_WITH(armfit::parse_angle_csv("t,theta\n0,1\n0.01,1\n0.02000002,1\n0.03,1\n", "x.csv"),
                      Catch::StartsWith("x.csv:4: t: non-uniform spacing"));
  }
}

TEST_CASE("angle csv: every bad input is rejected with its own message", "[recordings]") {
  struct Case {
    const char* file;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"empty.csv", "empty.csv: file is empty"},
      {"latin1.csv", "latin1.csv:1: invalid UTF-8 (byte 0xb0 in column 10)"},
      {"only_comments.csv", "only_comments.csv: no header line \"t,theta\" (only comments)"},
      {"no_header.csv", "no_header.csv:1: missing header: expected a header naming the time and angle columns (e.g. "
                        "\"t,theta\") before the first sample, got \"-0.005,1.57\""},
      {"no_angle_column.csv", "no_angle_column.csv:1: no angle column among \"time\", \"value\" (name it in the subject "
                              "file: columns: {time: NAME, angle: NAME})"},
      {"two_angle_columns.csv", "two_angle_columns.csv:1: 2 columns could be the angle: \"theta\", \"angle_deg\" (name "
                                "one in the subject file: columns: {angle: NAME})"},
      {"header_only.csv", "header_only.csv:1: no samples after the header (at least 2 are needed)"},
      {"one_sample.csv", "one_sample.csv:2: only 1 sample (at least 2 are needed)"},
      {"non_numeric.csv", "non_numeric.csv:4: theta: expected a number, got \"abc\""},
      {"nan.csv", "nan.csv:5: theta: expected a finite number, got \"nan\""},
      {"t_inf.csv", "t_inf.csv:5: t: expected a finite number, got \"inf\""},
      {"empty_t.csv", "empty_t.csv:5: t: missing value"},
      {"missing_theta.csv", "missing_theta.csv:5: too few cells: 1 of 2 (t,theta)"},
      {"extra_cell.csv", "extra_cell.csv:5: too many cells: 3 (expected 2: t,theta)"},
      {"decreasing.csv", "decreasing.csv:5: t: t = 0.001 after t = 0.005 (t must increase)"},
      {"duplicate_t.csv", "duplicate_t.csv:5: t: t = 0.005 given twice (first on line 4)"},
      {"nonuniform.csv",
       "nonuniform.csv:5: t: non-uniform spacing: t = 0.0101 is 0.0051 s after the previous sample, the usual step is 0.005 s"},
      {"no_release.csv", "no_release.csv:4: t: no sample at or after t = 0 (the release); the last is t = -0.005"},
      {"rate_too_high.csv",
       "rate_too_high.csv:3: t: samples 1e-08 s apart are a rate of 100000000 Hz, outside 1 to 100000 Hz (is t in seconds?)"},
      {"degrees.csv", "degrees.csv:3: theta: \"90\" is not an elbow angle in radians (|theta| > 2 pi; degrees? then name the column theta_deg or set columns.angle_unit: deg in the subject file)"},
      {"comment_after_header.csv", "comment_after_header.csv:4: a '#' comment line is allowed only before the header"},
      {"does_not_exist.csv", "does_not_exist.csv: file not found"},
      {"", "bad: is a directory, not a file"},
  };
  const fs::path bad_dir = vicon_dir / "angle" / "bad";
  std::set<std::string> covered;
  for (const Case& c : cases) {
    const fs::path file = c.file[0] ? bad_dir / c.file : bad_dir;
    INFO(file.string());
    covered.insert(c.file);
    try {
      armfit::read_angle_csv(file);
      FAIL("accepted a bad file");
    } catch (const InputError& e) {
      const std::string what = e.what();
      CHECK_THAT(what, Catch::Contains(c.fragment));
      CHECK_THAT(what, Catch::StartsWith(file.string()));
      CHECK(what.find('\n') == std::string::npos);
      CHECK(e.file() == file.string());
    }
  }
  for (const std::string& name : directory_names(bad_dir)) {
    INFO(name);
    CHECK(covered.count(name) == 1);
  }
}

TEST_CASE("angle CSV: named time and angle columns with their units") {
  const fs::path good = vicon_dir / "angle" / "good";
  SECTION("time,angle: seconds and radians, the file's own clock") {
    const armfit::AngleRecording a = armfit::read_angle_csv(good / "time_angle.csv");
    CHECK_FALSE(a.release_at_zero);
    CHECK(a.time_column == "time");
    CHECK(a.angle_column == "angle");
    REQUIRE(a.t.size() >= 2);
    CHECK(a.t[0] == -0.005);
    CHECK(a.theta[0] == 1.57);
  }
  SECTION("an extra column is not read") {
    const armfit::AngleRecording a = armfit::read_angle_csv(good / "extra_column.csv");
    CHECK(a.angle_column == "theta");
    CHECK(a.theta[1] == 1.57);
  }
  SECTION("time_ms,elbow_deg: milliseconds and degrees converted") {
    const armfit::AngleRecording a = armfit::read_angle_csv(good / "ms_deg.csv");
    CHECK(a.time_unit_s == 1e-3);
    CHECK(a.angle_unit_rad == M_PI / 180);
    REQUIRE(a.t.size() == 3);
    CHECK(a.t[1] == 5 * 1e-3);
    CHECK(a.theta[2] == 89.9 * (M_PI / 180));
    CHECK(a.rate_hz == Approx(200).epsilon(1e-12));
  }
  SECTION("unit spellings in brackets, and the subject file's choice over the names") {
    const std::string text = "Sample,Time (ms),Elbow [deg],Wrist [deg]\n1,0,90,1\n2,10,91,1\n3,20,92,1\n";
    const armfit::AngleRecording a = armfit::parse_angle_csv(text, "imu.csv");
    CHECK(a.time_column == "Time (ms)");
    CHECK(a.angle_column == "Elbow [deg]");
    CHECK(a.t[2] == 20 * 1e-3);
    CHECK(a.theta[1] == 91 * (M_PI / 180));
    // The subject file's column and unit win over the names.
    armfit::AngleColumns c;
    c.angle = "Wrist [deg]";
    c.angle_unit_rad = 1.0;
    const armfit::AngleRecording w = armfit::parse_angle_csv(text, "imu.csv", c);
    CHECK(w.theta[0] == 1.0);
    c.angle = "Knee";
    CHECK_THROWS_WITH(armfit::parse_angle_csv(text, "imu.csv", c),
                      Catch::Contains("imu.csv:1: no column \"Knee\" (the subject file's columns.angle) among"));
  }
  SECTION("t_ms,theta: the format's own header with a unit is not the legacy contract") {
    const armfit::AngleRecording a = armfit::parse_angle_csv("t_ms,theta\n100,1.5\n105,1.5\n", "a.csv");
    CHECK_FALSE(a.release_at_zero);
    CHECK(a.t[0] == 100 * 1e-3);
    CHECK(armfit::looks_like_angle_csv("t_ms,theta\n1,2\n"));
    CHECK_FALSE(armfit::looks_like_angle_csv("Trajectories\n200\n"));
  }
}
