// The results folder as a whole (pipeline/results_folder.hpp): staging, publishing, the
// lock, and the completeness checks of io/complete_file.hpp.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "io/complete_file.hpp"
#include "io/folder_lock.hpp"
#include "io/input_error.hpp"
#include "pipeline/results_folder.hpp"
#include "report/gnuplot.hpp"

namespace fs = std::filesystem;
using namespace armfit;

namespace {

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

void put(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> n;
  for (const auto& e : fs::directory_iterator(dir)) n.insert(e.path().filename().string());
  return n;
}

/// An earlier complete (or interrupted) result: result.json, params.yaml and an extra file
/// that the next run will not write.
void earlier_result(const fs::path& dir, bool interrupted) {
  fs::create_directories(dir);
  put(dir / "result.json", std::string("{\"interrupted\": ") + (interrupted ? "true" : "false") + "}\n");
  put(dir / "params.yaml", "b_arm: 1 # earlier\n");
  put(dir / "mae_surfaces.csv", "t,x\n0,1\n");
}

void stage_result(const fs::path& staging, bool interrupted) {
  put(staging / "result.json", std::string("{\"interrupted\": ") + (interrupted ? "true" : "false") + ", \"new\": 1}\n");
  put(staging / "params.yaml", "b_arm: 2 # new\n");
}

}  // namespace

TEST_CASE("incomplete_reason tells complete files of each kind from cut ones", "[results_folder]") {
  TempDir dir("armfit_complete_file");
  const fs::path png = dir.path / "fig.png";
  render_png("plot x", png, 200, 150);
  CHECK(incomplete_reason(png).empty());
  const std::string bytes = read(png);
  put(dir.path / "cut.png", bytes.substr(0, bytes.size() - 1));
  CHECK_THAT(incomplete_reason(dir.path / "cut.png"), Catch::Contains("no IEND chunk"));
  put(dir.path / "half.png", bytes.substr(0, bytes.size() / 2));
  CHECK_THAT(incomplete_reason(dir.path / "half.png"), Catch::Contains("no IEND chunk"));
  put(dir.path / ".fig.png.1.png.tmp", bytes.substr(0, bytes.size() / 2));  // any name, as a PNG
  CHECK_THAT(png_incomplete_reason(dir.path / ".fig.png.1.png.tmp"), Catch::Contains("no IEND chunk"));
  put(dir.path / "text.png", "not an image\n");
  CHECK_THAT(incomplete_reason(dir.path / "text.png"), Catch::Contains("not a PNG"));

  put(dir.path / "a.json", "{\"a\": [1, 2]}\n");
  CHECK(incomplete_reason(dir.path / "a.json").empty());
  put(dir.path / "b.json", "{\"a\": [1, 2");
  CHECK_THAT(incomplete_reason(dir.path / "b.json"), Catch::Contains("not complete JSON"));
  put(dir.path / "a.csv", "t,x\n0,1\n");
  CHECK(incomplete_reason(dir.path / "a.csv").empty());
  put(dir.path / "b.csv", "t,x\n0,");
  CHECK_THAT(incomplete_reason(dir.path / "b.csv"), Catch::Contains("does not end in a newline"));
  put(dir.path / "empty.md", "");
  CHECK(incomplete_reason(dir.path / "empty.md") == "empty");
  CHECK(incomplete_reason(dir.path / "absent.csv") == "not a regular file");
}

TEST_CASE("render_png removes gnuplot temporaries of processes that no longer run", "[results_folder]") {
  TempDir dir("armfit_gnuplot_stale");
  // pid 999999999 runs nowhere (above any pid_max); pid 1 always runs.
  for (const char* n : {".fit.png.999999999.png.tmp", ".fit.png.999999999.gp.tmp", ".fit.png.999999999.log.tmp",
                        ".fit.png.1.png.tmp", ".notes.999999999.txt.tmp"})
    put(dir.path / n, "x");
  render_png("plot x", dir.path / "other.png", 200, 150);
  CHECK(names_in(dir.path) == std::set<std::string>{".fit.png.1.png.tmp", ".notes.999999999.txt.tmp", "other.png"});
}

TEST_CASE("FolderLock: a second holder is refused with the first one's pid", "[results_folder]") {
  TempDir dir("armfit_folder_lock");
  const fs::path file = dir.path / ".out.lock";
  {
    FolderLock first(file);
    CHECK(read(file) == std::to_string(::getpid()) + "\n");
    try {
      FolderLock second(file);
      FAIL("the second lock was granted");
    } catch (const FolderLocked& e) {
      CHECK(e.holder() == ::getpid());
      CHECK_THAT(e.what(), Catch::Contains("pid " + std::to_string(::getpid())));
    }
  }
  CHECK_FALSE(fs::exists(file));  // removed on release
  FolderLock again(file);         // and free again
}

TEST_CASE("ResultsFolder: a complete run replaces the folder as a whole", "[results_folder]") {
  TempDir dir("armfit_results_complete");
  const fs::path out = dir.path / "P1";
  earlier_result(out, false);
  earlier_result(dir.path / "P1.interrupted", true);
  put(dir.path / ".P1.staging.999999999", "");  // not a folder: removed all the same
  fs::create_directories(dir.path / ".P1.staging.999999998");
  put(dir.path / ".P1.staging.999999998" / ".fit.png.999999998.png.tmp", "cut");
  {
    ResultsFolder f(out);
    CHECK(fs::is_directory(f.staging()));
    CHECK(f.staging().parent_path() == fs::canonical(dir.path));
    CHECK_FALSE(fs::exists(dir.path / ".P1.staging.999999998"));  // a killed run's staging
    CHECK(read(out / "params.yaml") == "b_arm: 1 # earlier\n");     // untouched while running
    stage_result(f.staging(), false);
    const PublishedResults p = f.publish(false);
    CHECK(p.folder == out);
    CHECK_FALSE(p.beside_earlier);
  }
  CHECK(names_in(out) == std::set<std::string>{"params.yaml", "result.json"});  // nothing of the earlier run
  CHECK(read(out / "params.yaml") == "b_arm: 2 # new\n");
  CHECK_FALSE(fs::exists(dir.path / "P1.interrupted"));  // superseded
  CHECK(names_in(dir.path) == std::set<std::string>{"P1"});  // no staging, no lock file left
}

TEST_CASE("ResultsFolder: an interrupted run keeps a complete earlier result and goes beside it",
          "[results_folder]") {
  TempDir dir("armfit_results_interrupted");
  const fs::path out = dir.path / "P1";
  earlier_result(out, false);
  earlier_result(dir.path / "P1.interrupted", true);  // an older interrupted one: replaced whole
  {
    ResultsFolder f(out);
    stage_result(f.staging(), true);
    const PublishedResults p = f.publish(true);
    CHECK(p.beside_earlier);
    CHECK(p.folder == dir.path / "P1.interrupted");
    CHECK(p.earlier == out);
  }
  CHECK(read(out / "params.yaml") == "b_arm: 1 # earlier\n");
  CHECK(names_in(out) == std::set<std::string>{"mae_surfaces.csv", "params.yaml", "result.json"});
  CHECK(names_in(dir.path / "P1.interrupted") == std::set<std::string>{"params.yaml", "result.json"});
  CHECK(read(dir.path / "P1.interrupted" / "params.yaml") == "b_arm: 2 # new\n");

  // Over an interrupted earlier result (no complete one to keep), an interrupted run takes
  // the folder itself.
  TempDir dir2("armfit_results_interrupted2");
  const fs::path out2 = dir2.path / "P1";
  earlier_result(out2, true);
  {
    ResultsFolder f(out2);
    stage_result(f.staging(), true);
    CHECK_FALSE(f.publish(true).beside_earlier);
  }
  CHECK(read(out2 / "params.yaml") == "b_arm: 2 # new\n");
  CHECK_FALSE(fs::exists(dir2.path / "P1.interrupted"));

  // P1.interrupted holding a complete result (a subject of that name) is never replaced,
  // nor removed as superseded.
  TempDir dir3("armfit_results_interrupted3");
  const fs::path out3 = dir3.path / "P1";
  earlier_result(out3, false);
  earlier_result(dir3.path / "P1.interrupted", false);
  {
    ResultsFolder f(out3);
    stage_result(f.staging(), true);
    CHECK_THROWS_WITH(f.publish(true), Catch::Contains("holds a complete result"));
  }
  {
    ResultsFolder f(out3);
    stage_result(f.staging(), false);
    f.publish(false);
  }
  CHECK(read(dir3.path / "P1.interrupted" / "params.yaml") == "b_arm: 1 # earlier\n");
}

TEST_CASE("ResultsFolder: an incomplete file or a failing run leaves the earlier result intact",
          "[results_folder]") {
  TempDir dir("armfit_results_incomplete");
  const fs::path out = dir.path / "P1";
  earlier_result(out, false);
  {
    ResultsFolder f(out);
    stage_result(f.staging(), false);
    put(f.staging() / "fit.png", "\x89PNG\r\n\x1a\n and then the disk was full");
    CHECK_THROWS_WITH(f.publish(false), Catch::Contains("fit.png is incomplete") &&
                                            Catch::Contains("P1 is left as it was"));
  }
  {
    ResultsFolder f(out);  // a run that fails before publishing (bad input, an exception)
    stage_result(f.staging(), false);
  }
  CHECK(names_in(out) == std::set<std::string>{"mae_surfaces.csv", "params.yaml", "result.json"});
  CHECK(read(out / "params.yaml") == "b_arm: 1 # earlier\n");
  CHECK(names_in(dir.path) == std::set<std::string>{"P1"});  // staging removed
}

TEST_CASE("ResultsFolder: refuses a locked folder, foreign files and a file in the way, touching nothing",
          "[results_folder]") {
  TempDir dir("armfit_results_refused");
  const fs::path out = dir.path / "P1";
  earlier_result(out, false);
  {
    ResultsFolder first(out);
    CHECK_THROWS_AS(ResultsFolder(out), ResultsFolderRefused);
    CHECK_THROWS_WITH(ResultsFolder(out), Catch::Contains("pid " + std::to_string(::getpid())) &&
                                              Catch::Contains("nothing was changed"));
  }
  put(out / "notes.txt", "mine\n");
  CHECK_THROWS_WITH(ResultsFolder(out), Catch::Contains("files armfit did not write (notes.txt)"));
  const fs::path data = dir.path / "recordings";  // only CSVs, but no armfit result
  fs::create_directories(data);
  put(data / "trial.csv", "t,x\n");
  CHECK_THROWS_WITH(ResultsFolder(data), Catch::Contains("no armfit result"));
  CHECK(read(data / "trial.csv") == "t,x\n");
  put(dir.path / "file", "x\n");
  CHECK_THROWS_AS(ResultsFolder(dir.path / "file"), InputError);
  CHECK_THROWS_WITH(ResultsFolder(dir.path / "file" / "sub"), Catch::Contains("Not a directory"));
  CHECK(names_in(dir.path) == std::set<std::string>{"P1", "file", "recordings"});
  CHECK(names_in(out) == std::set<std::string>{"mae_surfaces.csv", "notes.txt", "params.yaml", "result.json"});
}
