// The recordings path end to end on the generator's protocols: every file of a synthetic
// protocol goes through the Vicon reader, the trial processing and the quality control, and
// the decisions are held against what the generator knows (its manifest): release times,
// gaps inside the analysis window, the trial with muscles not fully relaxed. Over many seeds
// and the four default truths, the rates are printed and bounded.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <string>

#include "synthetic_protocol.hpp"

namespace {

struct Counts {
  int trials = 0, release_within_frame = 0;
  int gap_trials = 0, gap_found = 0;
  int tense = 0, tense_flagged = 0, tense_unloaded = 0, tense_unloaded_flagged = 0;
  int clean = 0, clean_flagged = 0;
};

void run_protocol(const std::string& subject, std::uint64_t seed, Counts& c) {
  const armfit_test::ProcessedProtocol p = armfit_test::processed_protocol(subject, seed);
  const std::vector<armfit::ProcessedTrial>& trials = p.trials;
  const double rate_hz = armfit::protocol_options_for(p.subject.subject).rate_hz;

  for (std::size_t i = 0; i < trials.size(); ++i) {
    const armfit::TrialRecord& rec = p.protocol.trials[i];
    const armfit::ProcessedTrial& t = trials[i];
    ++c.trials;
    REQUIRE(t.release_found);
    if (std::abs(t.t_release - rec.release_time) <= 1.0 / rate_hz) ++c.release_within_frame;
    const bool gap = std::any_of(rec.gaps.begin(), rec.gaps.end(), [](const auto& g) { return g.in_qc_window; });
    CHECK(t.gap_in_window == gap);
    if (gap) {
      ++c.gap_trials;
      c.gap_found += t.quality.check == armfit::QualityCheck::gap_in_window;
      continue;  // the relaxation of a trial with a gap is not judged
    }
    const bool flagged = t.quality.check == armfit::QualityCheck::not_relaxed;
    if (rec.not_relaxed) {
      ++c.tense;
      c.tense_flagged += flagged;
      if (rec.plan.load_kg == 0) {
        ++c.tense_unloaded;
        c.tense_unloaded_flagged += flagged;
      }
    } else {
      ++c.clean;
      c.clean_flagged += flagged;
      if (flagged) std::cout << subject << " seed " << seed << ": clean trial flagged: " << t.reason << "\n";
    }
  }
}

}  // namespace

TEST_CASE("recordings pipeline: on generated protocols the quality control finds what the generator hid",
          "[recordings][synth]") {
  Counts all;
  for (const std::string subject : {"P1", "P2", "P3", "P4"}) {
    Counts c;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) run_protocol(subject, seed, c);
    std::cout << "recordings pipeline " << subject << ": " << c.trials << " trials, release within one frame "
              << c.release_within_frame << "/" << c.trials << ", gap trials left out " << c.gap_found << "/"
              << c.gap_trials << ", not-relaxed trials flagged " << c.tense_flagged << "/" << c.tense
              << ", clean trials flagged " << c.clean_flagged << "/" << c.clean << "\n";
    all.trials += c.trials;
    all.release_within_frame += c.release_within_frame;
    all.gap_trials += c.gap_trials;
    all.gap_found += c.gap_found;
    all.tense += c.tense;
    all.tense_flagged += c.tense_flagged;
    all.tense_unloaded += c.tense_unloaded;
    all.tense_unloaded_flagged += c.tense_unloaded_flagged;
    all.clean += c.clean;
    all.clean_flagged += c.clean_flagged;
  }
  CHECK(all.release_within_frame == all.trials);
  CHECK(all.gap_trials > 0);
  CHECK(all.gap_found == all.gap_trials);
  // The unloaded not-relaxed trials (P1 experiment 3, P4 experiment 1) must be found; a tone
  // against a hand load is reported, not required (quality.hpp).
  REQUIRE(all.tense_unloaded > 0);
  CHECK(all.tense_unloaded_flagged == all.tense_unloaded);
  CHECK(all.clean_flagged <= 0.01 * all.clean);
}
