// Mixed frame rates with no majority (recordings/session.hpp): the file order must not decide
// which trials are used, so the run stops with an error naming both groups.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "file_text.hpp"
#include "recordings/session.hpp"

namespace fs = std::filesystem;

namespace {

const std::string source = ARMFIT_SOURCE_DIR;

using armfit_test::read;
using armfit_test::write;

/// data/P1.yaml with the given files as its recordings (experiment 2, 0 kg).
fs::path subject_listing(const fs::path& dir, const std::vector<fs::path>& files) {
  const std::string p1 = read(source + "/data/P1.yaml");
  std::string text = p1.substr(0, p1.find("\nrecordings:")) + "\nrecordings:\n";
  for (const fs::path& f : files) text += "  - {file: \"" + f.string() + "\", experiment: 2, load: 0}\n";
  const fs::path file = dir / "subject.yaml";
  write(file, text);
  return file;
}

std::string error_of(const fs::path& subject) {
  const armfit::LoadedSubject s = armfit::load_subject(subject);
  try {
    armfit::process_recordings(s, 2.0);
  } catch (const armfit::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("session: a tie of frame rates is an error naming both groups, in any file order", "[recordings]") {
  const fs::path dir = fs::temp_directory_path() / "armfit_frame_rate_tie_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path synth = source + "/data/synthetic/P1";
  const fs::path a = synth / "exp2_0kg_t01.csv", b = synth / "exp2_0kg_t02.csv";
  // Two trials at 100 Hz: the same files with their frame-rate line changed.
  std::vector<fs::path> slow;
  for (const char* f : {"exp2_0kg_t03.csv", "exp2_0kg_t04.csv"}) {
    std::string text = read(synth / f);
    text.replace(text.find("\n200"), 4, "\n100");
    slow.push_back(dir / (std::string("slow_") + f));
    write(slow.back(), text);
  }
  const std::string expected_200 = "200 Hz (2 trials: " + a.string() + ", " + b.string() + ")";
  const std::string expected_100 = "100 Hz (2 trials: " + slow[0].string() + ", " + slow[1].string() + ")";
  for (const auto& order : std::vector<std::vector<fs::path>>{{a, b, slow[0], slow[1]},
                                                              {slow[0], a, slow[1], b},
                                                              {slow[0], slow[1], a, b}}) {
    const fs::path subject = subject_listing(dir, order);
    const std::string e = error_of(subject);
    INFO(e);
    CHECK_THAT(e, Catch::StartsWith(subject.string() + ": recordings: mixed frame rates and none is the majority: "));
    CHECK_THAT(e, Catch::Contains(expected_200));
    CHECK_THAT(e, Catch::Contains(expected_100));
  }
  // One each: a tie too.
  CHECK_THAT(error_of(subject_listing(dir, {slow[0], a})),
             Catch::Contains("100 Hz (1 trial: " + slow[0].string() + ") and 200 Hz (1 trial: " + a.string() + ")"));
  // A majority still decides: the other trials are left out with their reason.
  const armfit::LoadedSubject s = armfit::load_subject(subject_listing(dir, {slow[0], a, b}));
  const armfit::RecordingsResult r = armfit::process_recordings(s, 2.0);
  REQUIRE(r.trials.size() == 3);
  CHECK_FALSE(r.trials[0].used);
  CHECK_THAT(r.trials[0].reason, Catch::Contains("frame rate 100 Hz differs from the 200 Hz"));
  CHECK(r.trials[1].used);
  CHECK(r.trials[2].used);
  fs::remove_all(dir);
}
