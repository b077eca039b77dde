// The subject file's joint_centres: through the recordings stage. Centres defined as the
// journal's means under other marker names give the journal's angles bit for bit; a
// functional elbow centre estimated from one of the trials (the forearm's free fall turns the
// wrist markers about the elbow) gives the angles of the journal's elbow centre to within
// the markers' noise.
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
#include "recordings/session.hpp"
#include "recordings/vicon_csv.hpp"
#include "synth/protocol.hpp"
#include "synth/truth_file.hpp"

namespace fs = std::filesystem;

namespace {


/// data/P1.yaml with the first `n` recordings of experiment 2 and `extra` keys, written into
/// the data folder's temporary copy so that the relative paths hold.
fs::path subject_with(const fs::path& dir, const std::string& name, const std::string& extra, int n) {
  const fs::path data = fs::path(ARMFIT_SOURCE_DIR) / "data";
  const std::string text = armfit_test::read(data / "P1.yaml");
  std::string out = text.substr(0, text.find("\nfit:")) + "\n" + extra + "\nrecordings:\n";
  for (int k = 1; k <= n; ++k)
    out += fmt::format("  - {{file: {}/synthetic/P1/exp2_{}kg_t{:02}.csv, experiment: 2, load: {}}}\n", data.string(),
                       k <= 5 ? 0 : 1, k, k <= 5 ? 0 : 1);
  const fs::path p = dir / name;
  std::ofstream(p) << out;
  return p;
}

}  // namespace

TEST_CASE("joint_centres: the journal's means under their own names, and a functional elbow", "[joint_centres]") {
  const fs::path dir = fs::temp_directory_path() / fmt::format("armfit_jc_subject_{}", ::getpid());
  fs::create_directories(dir);
  const armfit::RecordingsResult journal =
      armfit::process_recordings(armfit::load_subject(subject_with(dir, "a.yaml", "", 5)), 2.0);
  const armfit::RecordingsResult means = armfit::process_recordings(
      armfit::load_subject(subject_with(dir, "b.yaml",
                                        "joint_centres:\n  shoulder: {mean: [ShoTop, ShoFro, ShoRea]}\n"
                                        "  elbow: {mean: [ElbOut, ElbIn]}\n  wrist: {mean: [WriA, WriB]}",
                                        5)),
      2.0);
  REQUIRE(journal.trials.size() == 5);
  REQUIRE(means.trials.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(means.trials[i].theta == journal.trials[i].theta);
    CHECK(means.trials[i].t_release == journal.trials[i].t_release);
  }
  CHECK(means.functional_centres.empty());

  // A calibration recording: a free fall of the same arm recorded with care (0.05 mm noise, no
  // skin drift, no gaps). A trial of the protocol itself, with its 3 mm drift, is a poor one:
  // its paths are not planar enough to be called a hinge (measured: a sphere fit with a 2.8 mm
  // residual, angles 0.04 rad off).
  const armfit::LoadedSubject p1 = armfit::load_subject(fs::path(ARMFIT_SOURCE_DIR) / "data/P1.yaml");
  armfit::SyntheticTruth careful = armfit::load_truth(fs::path(ARMFIT_SOURCE_DIR) / "data/synthetic/P1.truth.yaml");
  careful.marker_sd = 0.05e-3;
  careful.drift = 0;
  careful.gaps_explicit = false;
  careful.gap_count = 0;
  careful.not_relaxed.reset();
  const armfit::GeneratedTrial g = armfit::generate_trial(p1.subject, careful, 3, armfit::Experiment::flexion_horizontal,
                                                          1, armfit::protocol_options_for(p1.subject));
  const std::string cal = (dir / "calibration.csv").string();
  std::ofstream(cal) << armfit::format_vicon_csv(g.markers);
  const armfit::RecordingsResult functional = armfit::process_recordings(
      armfit::load_subject(subject_with(
          dir, "c.yaml",
          fmt::format("joint_centres:\n  elbow: {{functional: {{calibration: {}, reference: [ShoTop, ShoFro, ShoRea, "
                      "ElbOut, ElbIn], moving: [WriA, WriB, Hand], axis_markers: [ElbOut, ElbIn]}}}}",
                      cal),
          5)),
      2.0);
  REQUIRE(functional.functional_centres.size() == 1);
  const armfit::FunctionalCentreFit& f = functional.functional_centres[0].second;
  CHECK(functional.functional_centres[0].first == "elbow");
  CHECK(f.hinge);
  INFO(f.method);
  double worst = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    REQUIRE(functional.trials[i].theta.size() == journal.trials[i].theta.size());
    for (std::size_t k = 0; k < journal.trials[i].theta.size(); ++k)
      worst = std::max(worst, std::fabs(functional.trials[i].theta[k] - journal.trials[i].theta[k]));
  }
  fmt::print("functional elbow centre: {}, RMS residual {:.2f} mm; largest angle difference to the journal's "
             "centre {:.4f} rad\n",
             f.method, f.rms_m * 1e3, worst);
  CHECK(worst < 0.02);
  fs::remove_all(dir);
}
