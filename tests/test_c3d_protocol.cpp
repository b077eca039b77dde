// A full protocol stored as C3D fits to the same parameters, bit for bit, as the same
// protocol stored as Vicon CSV: the C3D reader hands the pipeline the same numbers. P1's 48
// trials with positions on a 1/16-mm grid (exact in float32, in int16 counts of 1/16 mm and
// in the CSV's 4 decimals), each written as CSV, as float C3D and as integer C3D; three fits.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "file_text.hpp"
#include "io/subject_file.hpp"
#include "pipeline/subject_fit.hpp"
#include "recordings/c3d.hpp"
#include "recordings/vicon_csv.hpp"

namespace fs = std::filesystem;

TEST_CASE("C3D: a full protocol fits to bit-identical parameters as the same protocol in Vicon CSV",
          "[c3d][no_asan]") {
  const fs::path src = fs::path(ARMFIT_SOURCE_DIR) / "data";
  const fs::path dir = fs::temp_directory_path() / fmt::format("armfit_c3d_protocol_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const armfit::LoadedSubject p1 = armfit::load_subject(src / "P1.yaml");
  // The subject file up to its recordings, then one list per storage.
  const std::string text = armfit_test::read(src / "P1.yaml");
  const std::string head = text.substr(0, text.find("\nfit:")) + "\nfit: {earlier_fit: " +
                           (src / "P1.table3.yaml").string() + "}\nrecordings:\n";
  std::string lists[3] = {head, head, head};
  const char* ext[3] = {"csv", "f.c3d", "i.c3d"};
  for (const armfit::RecordingEntry& e : p1.recordings) {
    armfit::MarkerData m = armfit::read_vicon_csv(e.file);
    for (auto& col : m.xyz)
      for (auto& p : col)
        for (double& x : p)
          if (!std::isnan(x)) x = std::round(x * 16000.0) / 16000.0;  // 1/16 mm
    const std::string stem = e.file.stem().string();
    armfit::C3dWriteOptions integer;
    integer.storage = armfit::C3dWriteOptions::Storage::int16;
    integer.int_scale = 1.0 / 16;
    const std::string bytes[3] = {armfit::format_vicon_csv(m), armfit::format_c3d(m), armfit::format_c3d(m, integer)};
    for (int k = 0; k < 3; ++k) {
      const std::string name = fmt::format("{}.{}", stem, ext[k]);
      armfit_test::write(dir / name, bytes[k]);
      lists[k] += fmt::format("  - {{file: {}, experiment: {}, load: {}}}\n", name, armfit::number(e.experiment),
                              e.load_kg);
    }
  }
  std::string params[3];
  double mae[3];
  for (int k = 0; k < 3; ++k) {
    const fs::path subject = dir / fmt::format("P1_{}.yaml", k);
    armfit_test::write(subject, lists[k]);
    armfit::SubjectRunOptions o;
    o.subject_file = subject;
    o.out_dir = dir / fmt::format("out{}", k);
    o.threads = 2;
    o.surfaces = false;
    o.diagnose = false;
    mae[k] = armfit::run_subject_fit(o).mae;
    // Without the note line, which names the subject file.
    std::istringstream lines(armfit_test::read(o.out_dir / "params.yaml"));
    for (std::string l; std::getline(lines, l);)
      if (l.rfind("note:", 0) != 0) params[k] += l + "\n";
  }
  INFO(params[0]);
  CHECK(mae[0] > 0);
  CHECK(mae[1] == mae[0]);
  CHECK(mae[2] == mae[0]);
  CHECK(params[1] == params[0]);
  CHECK(params[2] == params[0]);
  fs::remove_all(dir);
}
