// The recordings stage of one subject (recordings/session.hpp): a bad recording is left out
// with a reason naming its file and line while the others go on; when nothing usable is left
// the run stops before any work, naming the subject file.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "file_text.hpp"
#include "recordings/session.hpp"

namespace fs = std::filesystem;

namespace {

const std::string source = ARMFIT_SOURCE_DIR;

using armfit_test::read;
using armfit_test::write;

// data/P1.yaml without its recordings, followed by the given list.
fs::path subject_with(const fs::path& dir, const std::string& recordings) {
  const std::string p1 = read(source + "/data/P1.yaml");
  const fs::path file = dir / "subject.yaml";
  write(file, p1.substr(0, p1.find("\nrecordings:")) + "\nrecordings:\n" + recordings);
  return file;
}

std::string entry(const fs::path& file, int experiment, int load) {
  return "  - {file: \"" + file.string() + "\", experiment: " + std::to_string(experiment) +
         ", load: " + std::to_string(load) + "}\n";
}

const armfit::ProcessedTrial& trial_named(const armfit::RecordingsResult& r, const std::string& name) {
  for (const auto& t : r.trials)
    if (t.file.find(name) != std::string::npos) return t;
  FAIL("no trial " << name);
  return r.trials.front();
}

}  // namespace

TEST_CASE("session: bad recordings are left out with their reason, the rest goes on", "[recordings]") {
  const fs::path dir = fs::temp_directory_path() / "armfit_session_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path synth = source + "/data/synthetic/P1";
  // A trial at 100 Hz: the same file with its frame-rate line changed.
  std::string slow = read(synth / "exp2_0kg_t04.csv");
  slow.replace(slow.find("\n200"), 4, "\n100");
  write(dir / "rate100.csv", slow);
  const fs::path bad = source + "/tests/data/vicon/bad";

  std::string list;
  for (const char* f : {"exp2_0kg_t01.csv", "exp2_0kg_t02.csv", "exp2_0kg_t03.csv"}) list += entry(synth / f, 2, 0);
  list += entry(dir / "rate100.csv", 2, 0);
  list += entry(dir / "does_not_exist.csv", 2, 0);
  list += entry(bad / "truncated_last_line.csv", 2, 0);
  list += entry(bad / "frame_decreasing.csv", 2, 0);
  list += entry(bad / "nan_cell.csv", 2, 0);
  list += entry(source + "/tests/data/vicon/good/crlf.csv", 2, 0);  // lacks most markers

  const armfit::LoadedSubject s = armfit::load_subject(subject_with(dir, list));
  const armfit::RecordingsResult r = armfit::process_recordings(s, 2.0);
  REQUIRE(r.trials.size() == 9);
  for (const char* f : {"exp2_0kg_t01.csv", "exp2_0kg_t02.csv", "exp2_0kg_t03.csv"})
    CHECK(trial_named(r, f).used);
  auto reason = [&](const std::string& name) {
    const auto& t = trial_named(r, name);
    CHECK_FALSE(t.used);
    return t.reason;
  };
  CHECK_THAT(reason("rate100.csv"), Catch::Contains("frame rate 100 Hz differs from the 200 Hz"));
  CHECK_THAT(reason("does_not_exist.csv"), Catch::Contains("does_not_exist.csv: file not found"));
  CHECK_THAT(reason("truncated_last_line.csv"), Catch::Contains("truncated_last_line.csv:") &&
                                                    Catch::Contains("truncated"));
  CHECK_THAT(reason("frame_decreasing.csv"), Catch::Contains("frame_decreasing.csv:12:"));
  CHECK_THAT(reason("nan_cell.csv"), Catch::Contains("expected a finite number"));
  CHECK_THAT(reason("crlf.csv"), Catch::Contains("missing marker column"));
  // The subject file's order is kept, and only the used trials are averaged.
  CHECK(r.trials[0].file.find("exp2_0kg_t01.csv") != std::string::npos);
  CHECK(r.trials[8].file.find("crlf.csv") != std::string::npos);
  REQUIRE(r.averages.size() == 1);
  CHECK(r.averages[0].n_trials == 3);
  fs::remove_all(dir);
}

TEST_CASE("session: with no usable trial the run stops, naming the subject file", "[recordings]") {
  const fs::path dir = fs::temp_directory_path() / "armfit_session_test_none";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path bad = source + "/tests/data/vicon/bad";
  const std::string list = entry(bad / "empty.csv", 2, 0) + entry(dir / "missing.csv", 3, 1);
  const fs::path subject = subject_with(dir, list);
  const armfit::LoadedSubject s = armfit::load_subject(subject);
  try {
    armfit::process_recordings(s, 2.0);
    FAIL("no error");
  } catch (const armfit::InputError& e) {
    // Every trial with its own reason, one per line, not only the first.
    CHECK_THAT(std::string(e.what()),
               Catch::Contains(subject.string()) &&
                   Catch::Contains("no usable trial in any experiment: all 2 listed were left out:\n") &&
                   Catch::Contains("\n  recordings[1] (line ") && Catch::Contains("empty.csv: file is empty") &&
                   Catch::Contains("\n  recordings[2] (line ") && Catch::Contains("missing.csv: file not found"));
  }
  // A subject file without recordings cannot be fitted either.
  const fs::path none = dir / "none.yaml";
  const std::string p1 = read(source + "/data/P1.yaml");
  write(none, p1.substr(0, p1.find("\nrecordings:")) + "\n");
  CHECK_THROWS_WITH(armfit::process_recordings(armfit::load_subject(none), 2.0),
                    Catch::Contains("no recordings listed"));
  fs::remove_all(dir);
}
