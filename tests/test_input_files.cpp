// Every input file (subject, parameters, truth, recordings) is read by io/text_file.hpp's
// read_text_file: the type is checked on the open descriptor before a byte is read (a FIFO
// must not hang the run, /dev/zero must not fill the memory) and every read is bounded. And
// a subject file may not list one recording twice under two spellings (device and inode).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "io/text_file.hpp"
#include "recordings/session.hpp"

namespace fs = std::filesystem;

namespace {

const std::string source = ARMFIT_SOURCE_DIR;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) : path(fs::temp_directory_path() / (name + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string reason_of(const fs::path& file, std::uintmax_t limit = armfit::max_yaml_file_bytes) {
  try {
    armfit::read_text_file(file, limit, "a test file");
  } catch (const armfit::InputError& e) {
    return e.reason();
  }
  return "no error";
}

// data/P1.yaml with its recordings replaced by the given list.
fs::path subject_with(const fs::path& dir, const std::string& recordings) {
  std::ifstream in(source + "/data/P1.yaml");
  const std::string p1((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path file = dir / "subject.yaml";
  write(file, p1.substr(0, p1.find("\nrecordings:")) + "\nrecordings:\n" + recordings);
  return file;
}

std::string entry(const std::string& file) { return "  - {file: \"" + file + "\", experiment: 2, load: 0}\n"; }

std::string load_error(const fs::path& subject) {
  try {
    armfit::load_subject(subject);
  } catch (const armfit::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("input files: the type is checked before reading, every read is bounded", "[io]") {
  TempDir dir("armfit_input_files_");
  SECTION("a FIFO without a writer is refused at once, not waited on") {
    const fs::path fifo = dir.path / "fifo.csv";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(reason_of(fifo) == "is not a regular file (a FIFO)");
  }
  SECTION("a character device is refused before a byte is read") {
    CHECK(reason_of("/dev/zero") == "is not a regular file (a character device)");
    CHECK(reason_of("/dev/null") == "is not a regular file (a character device)");
  }
  SECTION("directories and missing files") {
    CHECK(reason_of(dir.path) == "is a directory, not a file");
    CHECK(reason_of(dir.path / "absent.yaml") == "file not found");
    write(dir.path / "plain", "x");
    CHECK(reason_of(dir.path / "plain" / "below") == "file not found");
  }
  SECTION("a file over the limit is refused by its size, without reading it") {
    const fs::path big = dir.path / "big.yaml";
    write(big, std::string(101, 'a'));
    CHECK(reason_of(big, 100) == "file too large: more than 100 bytes (the limit for a test file)");
    CHECK(armfit::read_text_file(big, 101).size() == 101);
    // A sparse file of 17 MiB: refused by the default YAML limit.
    std::filesystem::resize_file(big, std::uintmax_t{17} << 20);
    try {
      armfit::read_text_file(big);
      FAIL("no error");
    } catch (const armfit::InputError& e) {
      CHECK(std::string(e.what()) ==
            big.string() + ": file too large: more than 16 MiB (the limit for a YAML input file)");
    }
  }
  SECTION("a file that reports size 0 but has more (/proc) is still bounded") {
    struct stat st {};
    REQUIRE(::stat("/proc/self/maps", &st) == 0);
    REQUIRE(st.st_size == 0);
    CHECK(reason_of("/proc/self/maps", 16) == "file too large: more than 16 bytes (the limit for a test file)");
  }
  SECTION("recordings: a FIFO and /dev/zero are left out with their reason, the run does not hang") {
    const fs::path fifo = dir.path / "fifo.csv";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const std::string good = source + "/data/synthetic/P1/exp2_0kg_t01.csv";
    const armfit::LoadedSubject s =
        armfit::load_subject(subject_with(dir.path, entry(fifo.string()) + entry("/dev/zero") + entry(good)));
    const armfit::RecordingsResult r = armfit::process_recordings(s, 2.0);
    REQUIRE(r.trials.size() == 3);
    CHECK(r.trials[0].reason == "cannot use: " + fifo.string() + ": is not a regular file (a FIFO)");
    CHECK(r.trials[1].reason == "cannot use: /dev/zero: is not a regular file (a character device)");
    CHECK(r.trials[2].used);
  }
}

TEST_CASE("input files: one recording under two spellings is a duplicate (device and inode)", "[io]") {
  TempDir dir("armfit_same_file_");
  const fs::path data = dir.path / "data";
  fs::create_directories(data / "sub");
  fs::copy_file(source + "/tests/data/catalogue/recordings/no_release.csv", data / "x.csv");
  const std::string first = "data/x.csv";
  const std::string expected_tail = "is the same file as recordings[1] on line ";
  SECTION("absolute path: the same path once resolved") {
    const std::string e = load_error(subject_with(dir.path, entry(first) + entry((data / "x.csv").string())));
    CHECK_THAT(e, Catch::Contains("recordings[2].file: ") && Catch::Contains("listed twice (also recordings[1]") &&
                      Catch::Contains(", written \"data/x.csv\")"));
  }
  SECTION("absolute path through a linked folder: by identity") {
    fs::create_directory_symlink(data, dir.path / "data_link");
    const std::string e =
        load_error(subject_with(dir.path, entry(first) + entry((dir.path / "data_link" / "x.csv").string())));
    CHECK_THAT(e, Catch::Contains("recordings[2].file: ") && Catch::Contains(expected_tail) &&
                      Catch::Contains(", written \"data/x.csv\" (same device and inode)"));
  }
  SECTION("a/../x.csv through a real folder is caught by the text, through a symbolic link by identity") {
    CHECK_THAT(load_error(subject_with(dir.path, entry(first) + entry("data/sub/../x.csv"))),
               Catch::Contains("listed twice"));
    fs::create_directory_symlink(data / "sub", dir.path / "link");
    // link/.. is data/, not the subject's folder: lexically "x.csv", which does not exist.
    CHECK_THAT(load_error(subject_with(dir.path, entry(first) + entry("link/../x.csv"))),
               Catch::Contains(expected_tail));
    // ... and used as written, it names the right file.
    const armfit::LoadedSubject s = armfit::load_subject(subject_with(dir.path, entry("link/../x.csv")));
    CHECK(fs::equivalent(s.recordings[0].file, data / "x.csv"));
  }
  SECTION("symbolic and hard links") {
    fs::create_symlink(data / "x.csv", data / "y.csv");
    CHECK_THAT(load_error(subject_with(dir.path, entry(first) + entry("data/y.csv"))), Catch::Contains(expected_tail));
    fs::create_hard_link(data / "x.csv", data / "z.csv");
    CHECK_THAT(load_error(subject_with(dir.path, entry("data/z.csv") + entry(first))),
               Catch::Contains("recordings[2].file: \"data/x.csv\" is the same file as recordings[1]") &&
                   Catch::Contains("written \"data/z.csv\""));
  }
  SECTION("two different files, and a missing one, are not duplicates") {
    fs::copy_file(data / "x.csv", data / "w.csv");
    CHECK(load_error(subject_with(dir.path, entry(first) + entry("data/w.csv") + entry("data/absent.csv"))) ==
          "no error");
  }
}
