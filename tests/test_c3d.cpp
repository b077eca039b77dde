// C3D files (recordings/c3d.hpp): markers written by format_c3d in every processor type and
// storage read back, numbers checked against bytes worked out by hand (IEEE and VAX
// F-floats), and every kind of damaged file gets its own message. The cross-check against an
// independent reader (ezc3d) is tests/c3d/test_c3d_ezc3d.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "file_text.hpp"
#include "io/input_error.hpp"
#include "recordings/c3d.hpp"

namespace fs = std::filesystem;
using armfit::C3dFile;
using armfit::C3dWriteOptions;
using armfit::InputError;
using armfit::MarkerData;
using armfit::Point3;

namespace {

const double NaN = std::numeric_limits<double>::quiet_NaN();
using Storage = C3dWriteOptions::Storage;

bool is_gap(const Point3& p) { return std::isnan(p[0]) && std::isnan(p[1]) && std::isnan(p[2]); }

/// `n` markers, `frames` frames from `first`, about 5 % gaps, coordinates in +-3 m.
MarkerData random_trial(std::size_t n, std::size_t frames, long first, std::uint32_t seed, const std::string& prefix) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MarkerData m;
  m.file = "generated";
  m.rate_hz = 200;
  m.subject_prefix = prefix;
  for (std::size_t k = 0; k < n; ++k) m.names.push_back("M" + std::to_string(k));
  for (std::size_t f = 0; f < frames; ++f) {
    m.frame.push_back(first + static_cast<long>(f));
    m.line.push_back(0);
  }
  m.xyz.assign(n, std::vector<Point3>(frames));
  for (auto& col : m.xyz)
    for (auto& p : col) p = u(rng) < 0.05 ? Point3{NaN, NaN, NaN} : Point3{coord(rng), coord(rng), coord(rng)};
  return m;
}

/// What the reader must give for coordinate v [m] written with `o`.
double expected(double v, const C3dWriteOptions& o) {
  const double per_m = o.units == "mm" ? 1000 : o.units == "cm" ? 100 : 1;
  if (o.storage == Storage::float32) return static_cast<double>(static_cast<float>(v * per_m)) / per_m;
  const double scale = static_cast<double>(static_cast<float>(o.int_scale));
  return std::nearbyint(v * per_m / scale) * scale / per_m;
}

void check_round_trip(const MarkerData& m, const C3dWriteOptions& o) {
  const std::string bytes = armfit::format_c3d(m, o);
  REQUIRE(bytes.size() % 512 == 0);
  REQUIRE(armfit::looks_like_c3d(bytes));
  const C3dFile c = armfit::parse_c3d(bytes, "rt.c3d");
  CHECK(c.processor == o.processor);
  CHECK(c.float_storage == (o.storage == Storage::float32));
  CHECK(c.points.file == "rt.c3d");
  CHECK(c.points.rate_hz == m.rate_hz);
  CHECK(c.points.subject_prefix == m.subject_prefix);
  CHECK(c.points.names == m.names);
  CHECK(c.points.frame == m.frame);
  CHECK(c.first_frame == m.frame[0]);
  CHECK(c.points.line == std::vector<int>(m.frames(), 0));
  CHECK(c.units == o.units);
  CHECK(c.analog.samples.empty());
  CHECK(c.events.empty());
  REQUIRE(c.points.xyz.size() == m.names.size());
  std::size_t bad = 0;
  for (std::size_t k = 0; k < m.names.size(); ++k) {
    REQUIRE(c.points.xyz[k].size() == m.frames());
    for (std::size_t f = 0; f < m.frames(); ++f) {
      const Point3& want = m.xyz[k][f];
      const Point3& got = c.points.xyz[k][f];
      if (is_gap(want)) {
        if (!is_gap(got) || !std::isnan(c.residual_m[k][f])) ++bad;
        continue;
      }
      for (std::size_t d = 0; d < 3; ++d)
        if (got[d] != expected(want[d], o)) ++bad;
      if (c.residual_m[k][f] != 0) ++bad;
    }
  }
  CHECK(bad == 0);
}

/// Byte offset of the data of parameter NAME of group `id` in bytes written by format_c3d
/// (name length, group id and name are unique there).
std::size_t param_data(const std::string& bytes, int id, const std::string& name) {
  std::string key;
  key += static_cast<char>(name.size());
  key += static_cast<char>(id);
  key += name;
  const std::size_t at = bytes.find(key);
  REQUIRE(at != std::string::npos);
  const std::size_t q = at + key.size() + 2;  // type, ndims
  return q + 2 + static_cast<unsigned char>(bytes[q + 1]);
}

void put_le16(std::string& b, std::size_t at, unsigned v) {
  b[at] = static_cast<char>(v & 0xff);
  b[at + 1] = static_cast<char>((v >> 8) & 0xff);
}

void put_le_float(std::string& b, std::size_t at, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>((u >> (8 * i)) & 0xff);
}

std::string hex(const std::string& b, std::size_t at, std::size_t n) {
  std::string s;
  char buf[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned char>(b[at + i]));
    s += (i ? " " : "") + std::string(buf);
  }
  return s;
}

/// The message of the InputError that parsing `bytes` throws ("" when none).
std::string error_of(const std::string& bytes) {
  try {
    armfit::parse_c3d(bytes, "bad.c3d");
  } catch (const InputError& e) {
    CHECK(e.file() == "bad.c3d");
    CHECK(e.line() == 0);
    return e.what();
  }
  return "";
}

MarkerData small_trial() { return random_trial(3, 10, 1, 7, "P1"); }

}  // namespace

TEST_CASE("C3D round trip in every processor type and storage", "[c3d]") {
  const MarkerData m = random_trial(5, 40, 17, 1, "P1");  // 80 or 40 bytes a frame: frames cross block ends
  for (const char* proc : {"Intel", "DEC", "MIPS"}) {
    for (const Storage s : {Storage::float32, Storage::int16}) {
      C3dWriteOptions o;
      o.processor = proc;
      o.storage = s;
      INFO(proc << (s == Storage::float32 ? " float" : " int16"));
      check_round_trip(m, o);
    }
  }
}

TEST_CASE("C3D round trip: units, one marker, no prefix, many markers, many frames", "[c3d]") {
  C3dWriteOptions o;
  SECTION("cm and m") {
    for (const char* u : {"cm", "m"}) {
      o.units = u;
      check_round_trip(random_trial(2, 5, 3, 2, ""), o);
      o.storage = Storage::int16;
      o.int_scale = 0.01;
      check_round_trip(random_trial(2, 5, 3, 2, ""), o);
    }
  }
  SECTION("one marker, one frame") { check_round_trip(random_trial(1, 1, 1, 3, ""), o); }
  SECTION("300 markers: LABELS and LABELS2") {
    const MarkerData m = random_trial(300, 3, 1, 4, "Subject");
    const std::string bytes = armfit::format_c3d(m, o);
    CHECK(bytes.find("LABELS2") != std::string::npos);
    CHECK(bytes.find("LABELS3") == std::string::npos);
    o.processor = "MIPS";
    o.storage = Storage::int16;
    check_round_trip(m, o);
  }
  SECTION("70000 frames from frame 70000: TRIAL:ACTUAL_START_FIELD and ACTUAL_END_FIELD") {
    o.storage = Storage::int16;
    o.processor = "DEC";
    const MarkerData m = random_trial(1, 70000, 70000, 5, "");
    const std::string bytes = armfit::format_c3d(m, o);
    // Header words 4 and 5 (bytes 6-9) capped at 65535.
    CHECK(hex(bytes, 6, 4) == "ff ff ff ff");
    check_round_trip(m, o);
  }
}

TEST_CASE("C3D numbers as bytes worked out by hand", "[c3d]") {
  MarkerData m;
  m.rate_hz = 200;
  m.names = {"A"};
  m.frame = {1};
  m.line = {0};
  m.xyz = {{Point3{NaN, NaN, NaN}}};
  C3dWriteOptions o;
  // 200 = 1.5625 x 2^7: IEEE bits 0x43480000; VAX F (0.78125 x 2^8, exponent 136 = 0x88,
  // bias 128) 0x44480000, stored as the words 0x4448, 0x0000, each little-endian.
  // A gap's residual word -1.0: IEEE 0xbf800000, VAX 0xc0800000.
  const std::size_t data = 512 * 2;  // one parameter block: the data start at block 3
  o.processor = "Intel";
  std::string b = armfit::format_c3d(m, o);
  CHECK(hex(b, 0, 2) == "02 50");
  CHECK(hex(b, 20, 4) == "00 00 48 43");
  CHECK(hex(b, 512 + 3, 1) == "54");  // processor 84
  CHECK(hex(b, data + 12, 4) == "00 00 80 bf");
  o.processor = "MIPS";
  b = armfit::format_c3d(m, o);
  CHECK(hex(b, 2, 2) == "00 01");  // one point, big-endian
  CHECK(hex(b, 20, 4) == "43 48 00 00");
  CHECK(hex(b, 512 + 3, 1) == "56");
  CHECK(hex(b, data + 12, 4) == "bf 80 00 00");
  o.processor = "DEC";
  b = armfit::format_c3d(m, o);
  CHECK(hex(b, 2, 2) == "01 00");
  CHECK(hex(b, 20, 4) == "48 44 00 00");
  CHECK(hex(b, 512 + 3, 1) == "55");
  CHECK(hex(b, data + 12, 4) == "80 c0 00 00");
  CHECK(armfit::parse_c3d(b, "dec.c3d").points.rate_hz == 200);

  // A DEC point set by hand: X = VAX 1.0 (0x40800000: bytes 80 40 00 00) mm, Y = VAX 0.75
  // (0.75 x 2^0, exponent 128, fraction 0.5 x 2^23: 0x40400000) mm, Z = VAX -3 (-0.75 x 2^2:
  // 0xc1400000) mm, residual 0; the Z words 0xc140, 0x0000 are the bytes 40 c1 00 00.
  std::string hand = b;
  hand.replace(data, 16, std::string("\x80\x40\x00\x00\x40\x40\x00\x00\x40\xc1\x00\x00\x00\x00\x00\x00", 16));
  C3dFile c = armfit::parse_c3d(hand, "dec.c3d");
  CHECK(c.points.xyz[0][0][0] == 0.001);
  CHECK(c.points.xyz[0][0][1] == 0.00075);
  CHECK(c.points.xyz[0][0][2] == -0.003);
  // Y = VAX exponent 2, fraction 0 (bits 0x01000000, bytes 00 01 00 00): 0.5 x 2^-126 mm, below
  // the IEEE single normal range.
  hand[data + 4] = '\x00';
  hand[data + 5] = '\x01';
  CHECK(armfit::parse_c3d(hand, "dec.c3d").points.xyz[0][0][1] == std::ldexp(1.0, -127) / 1000);
  // The DEC reserved operand (sign set, exponent 0) is no number.
  hand[data] = '\x00';
  hand[data + 1] = '\x80';
  CHECK_THAT(error_of(hand), Catch::Contains("bad.c3d: data frame 1: marker \"A\" X (byte 1024)") &&
                                 Catch::Contains("not a finite number"));

  // Int16: 12.3 mm with scale 0.1 is 123 counts (0x007b), little-endian 7b 00.
  m.xyz = {{Point3{0.0123, -0.0001, 0}}};
  o.processor = "Intel";
  o.storage = Storage::int16;
  b = armfit::format_c3d(m, o);
  CHECK(hex(b, data, 8) == "7b 00 ff ff 00 00 00 00");
  c = armfit::parse_c3d(b, "int.c3d");
  CHECK(c.points.xyz[0][0][0] == Approx(0.0123).epsilon(1e-6));
  CHECK(c.point_scale == static_cast<double>(0.1f));
  // Residual word 0x0305: cameras 3, residual 5 counts x 0.1 mm; still valid.
  b[data + 6] = '\x05';
  b[data + 7] = '\x03';
  c = armfit::parse_c3d(b, "int.c3d");
  CHECK(c.residual_m[0][0] == Approx(5 * 0.1e-3).epsilon(1e-6));
  // Residual word 0x8000 (high byte negative): a gap.
  b[data + 6] = '\x00';
  b[data + 7] = '\x80';
  CHECK(is_gap(armfit::parse_c3d(b, "int.c3d").points.xyz[0][0]));
}

TEST_CASE("C3D header events", "[c3d]") {
  std::string b = armfit::format_c3d(small_trial());
  put_le16(b, 300, 2);  // word 151: two events
  put_le_float(b, 304, 0.25f);
  put_le_float(b, 308, 1.5f);
  b.replace(396, 8, "HS  TO  ");
  const C3dFile c = armfit::parse_c3d(b, "ev.c3d");
  REQUIRE(c.header_events.size() == 2);
  CHECK(c.header_events[0].label == "HS");
  CHECK(c.header_events[0].time_s == 0.25);
  CHECK(c.header_events[1].label == "TO");
  CHECK(c.header_events[1].time_s == 1.5);
  put_le16(b, 300, 19);
  CHECK_THAT(error_of(b), Catch::Contains("header: 19 events (word 151); the header holds at most 18"));
}

TEST_CASE("C3D damaged files: each gets its message", "[c3d]") {
  const std::string good = armfit::format_c3d(small_trial());
  REQUIRE(error_of(good).empty());
  std::string b = good;
  SECTION("truncated header") {
    CHECK(error_of(good.substr(0, 100)) ==
          "bad.c3d: header: truncated: the file has 100 bytes; a C3D file starts with a 512-byte header");
    CHECK(error_of("") == "bad.c3d: header: truncated: the file has 0 bytes; a C3D file starts with a 512-byte header");
  }
  SECTION("bad magic") {
    b[1] = 'Q';
    CHECK(error_of(b) == "bad.c3d: header: not a C3D file: byte 1 is 0x51, expected 0x50 (the C3D key)");
    CHECK_FALSE(armfit::looks_like_c3d(b));
  }
  SECTION("parameter block 0 or past the end") {
    b[0] = 0;
    CHECK_THAT(error_of(b), Catch::Contains("header: the parameter block number (byte 0) is 0"));
    b[0] = 50;
    CHECK_THAT(error_of(b), Catch::Contains("header: the parameter section (block 50) starts at byte 25088, past the "
                                            "end of the file (1536 bytes)"));
    CHECK_FALSE(armfit::looks_like_c3d(b));
  }
  SECTION("unknown processor") {
    b[512 + 3] = 87;
    CHECK(error_of(b) == "bad.c3d: parameter section: unknown processor type 87 at byte 515 (expected 84 Intel, 85 "
                         "DEC or 86 MIPS)");
  }
  SECTION("unsupported units") {
    const std::size_t at = param_data(b, 1, "UNITS");
    b.replace(at, 2, "in");
    CHECK(error_of(b) == "bad.c3d: parameter POINT:UNITS: unsupported unit \"in\" (expected mm, cm or m)");
  }
  SECTION("non-finite scale and rate") {
    put_le_float(b, param_data(b, 1, "SCALE"), std::numeric_limits<float>::quiet_NaN());
    CHECK_THAT(error_of(b), Catch::Contains("bad.c3d: parameter POINT:SCALE: nan is not a finite number"));
    b = good;
    put_le_float(b, param_data(b, 1, "RATE"), std::numeric_limits<float>::infinity());
    CHECK_THAT(error_of(b), Catch::Contains("bad.c3d: parameter POINT:RATE: frame rate inf Hz is outside 1 to 100000 Hz"));
    b = good;
    put_le_float(b, param_data(b, 1, "SCALE"), 0);
    CHECK_THAT(error_of(b), Catch::Contains("parameter POINT:SCALE: point scale 0"));
  }
  SECTION("truncated data") {
    // 3 markers x 16 bytes = 48 bytes a frame, 10 frames from byte 1024: 1504 bytes used.
    CHECK(error_of(good.substr(0, 1024 + 48 * 6 + 5)) ==
          "bad.c3d: data frame 7: truncated: 10 frames of 48 bytes from byte 1024 need 480 bytes; the file has 293 (the "
          "file ends in frame 7 of 10)");
  }
  SECTION("data start past the end") {
    put_le16(b, param_data(b, 1, "DATA_START"), 200);
    CHECK_THAT(error_of(b), Catch::Contains("parameter POINT:DATA_START: the data start block 200 begins at byte 101888, "
                                            "past the end of the file (1536 bytes)"));
    b = good;
    put_le16(b, param_data(b, 1, "DATA_START"), 2);
    CHECK_THAT(error_of(b), Catch::Contains("the data start block 2 is not after the parameter block 2"));
  }
  SECTION("truncated parameter section") {
    CHECK_THAT(error_of(good.substr(0, 600)), Catch::Contains("parameter section:") && Catch::Contains("past the end"));
  }
  SECTION("parameter offset past the end or backwards") {
    const std::size_t scale_name = b.find(std::string("\x05\x01SCALE", 7));
    put_le16(b, scale_name + 7, 30000);
    CHECK_THAT(error_of(b), Catch::Contains("the item \"SCALE\" at byte") &&
                                Catch::Contains("past the end of the file (1536 bytes)"));
    put_le16(b, scale_name + 7, 0xfff0);
    CHECK_THAT(error_of(b), Catch::Contains("the offset to the next item is -16, backwards"));
  }
  SECTION("point counts: zero, more than labels, header and POINT:USED apart") {
    put_le16(b, 2, 0);
    CHECK(error_of(b) == "bad.c3d: parameter POINT:USED: 3 points, but header word 2 says 0");
    put_le16(b, param_data(b, 1, "USED"), 0);
    CHECK(error_of(b) == "bad.c3d: header: no points (word 2 is 0): a C3D file without marker trajectories");
    put_le16(b, 2, 4);
    put_le16(b, param_data(b, 1, "USED"), 4);
    CHECK(error_of(b) == "bad.c3d: parameter POINT:LABELS: 3 labels for 4 points");
  }
  SECTION("duplicate and empty labels") {
    const std::size_t at = param_data(b, 1, "LABELS");  // "P1:M0", "P1:M1", "P1:M2"
    b[at + 5 + 4] = '0';
    CHECK(error_of(b) == "bad.c3d: parameter POINT:LABELS: duplicated marker name \"M0\" (labels 1 and 2)");
    b.replace(at + 5, 5, "P1:  ");
    CHECK(error_of(b) == "bad.c3d: parameter POINT:LABELS: label 2 (\"P1:\") has no marker name");
  }
  SECTION("no frames") {
    put_le16(b, 6, 5);  // first frame 5 > last frame 1 (and TRIAL gives fewer: end < start)
    put_le16(b, 8, 4);
    put_le16(b, param_data(b, 3, "ACTUAL_START_FIELD"), 5);
    put_le16(b, param_data(b, 3, "ACTUAL_END_FIELD"), 4);
    CHECK(error_of(b) == "bad.c3d: header: no frames: first frame 5 (word 4), last frame 4 (word 5)");
  }
  SECTION("implausible coordinates") {
    C3dWriteOptions o;
    o.storage = Storage::int16;
    b = armfit::format_c3d(small_trial(), o);
    put_le_float(b, param_data(b, 1, "SCALE"), 1000.0f);  // one count = 1 m
    CHECK_THAT(error_of(b), Catch::Contains("bad.c3d: data frame 1: marker ") &&
                                Catch::Contains("beyond 100 m from the origin (wrong unit or scale?)"));
  }
  SECTION("analog counts that do not fit") {
    put_le16(b, 4, 5);   // word 3: 5 analog measurements a frame
    put_le16(b, 18, 2);  // word 10: 2 samples a frame
    CHECK_THAT(error_of(b), Catch::Contains("header: 5 analog measurements per frame (word 3) is not a multiple of 2"));
    put_le16(b, 4, 4);
    CHECK_THAT(error_of(b), Catch::Contains("parameter ANALOG:USED: 0 analog channels, but the header gives 2"));
  }
}

TEST_CASE("C3D files on disk and format_c3d's refusals", "[c3d]") {
  const fs::path dir = fs::temp_directory_path() / ("armfit_c3d_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const MarkerData m = small_trial();
  armfit_test::write(dir / "a.c3d", armfit::format_c3d(m));
  const C3dFile c = armfit::read_c3d(dir / "a.c3d");
  CHECK(c.points.names == m.names);
  CHECK(c.points.file == (dir / "a.c3d").string());
  armfit_test::write(dir / "empty.c3d", "");
  CHECK_THROWS_WITH(armfit::read_c3d(dir / "empty.c3d"), Catch::EndsWith("empty.c3d: file is empty"));
  CHECK_THROWS_WITH(armfit::read_c3d(dir / "missing.c3d"), Catch::EndsWith("missing.c3d: file not found"));
  fs::remove_all(dir);

  MarkerData bad = m;
  bad.frame[3] = bad.frame[2] + 2;
  CHECK_THROWS_AS(armfit::format_c3d(bad), std::invalid_argument);
  bad = m;
  bad.xyz[0][0][1] = NaN;
  CHECK_THROWS_AS(armfit::format_c3d(bad), std::invalid_argument);
  bad = m;
  bad.xyz[0][0] = {4, 0, 0};  // 4000 mm is 40000 counts of 0.1 mm
  C3dWriteOptions o;
  o.storage = Storage::int16;
  CHECK_THROWS_AS(armfit::format_c3d(bad, o), std::invalid_argument);
  CHECK_NOTHROW(armfit::format_c3d(bad));
  o.processor = "VAX";
  CHECK_THROWS_AS(armfit::format_c3d(m, o), std::invalid_argument);
  bad = m;
  bad.names[1] = "a:b";
  CHECK_THROWS_AS(armfit::format_c3d(bad), std::invalid_argument);
}
