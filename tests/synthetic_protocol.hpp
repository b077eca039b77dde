// Test helper: a generated protocol (armfit_synth's in-memory form) taken through the
// recordings path to averaged configurations, as `armfit_cli --subject` would.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "io/subject_file.hpp"
#include "recordings/averaging.hpp"
#include "recordings/quality.hpp"
#include "recordings/trial.hpp"
#include "recordings/vicon_csv.hpp"
#include "synth/protocol.hpp"
#include "synth/truth_file.hpp"

namespace armfit_test {

struct ProcessedProtocol {
  armfit::LoadedSubject subject;
  armfit::SyntheticTruth truth;
  armfit::GeneratedProtocol protocol;
  std::vector<armfit::ProcessedTrial> trials;
  std::vector<armfit::ConfigurationAverage> averages;
};

/// data/<name>.yaml's subject with data/synthetic/<name>.truth.yaml, generated with `seed`.
inline ProcessedProtocol processed_protocol(const std::string& name, std::uint64_t seed, double window_s = 2.0) {
  const std::string dir = ARMFIT_SOURCE_DIR;
  ProcessedProtocol p;
  p.subject = armfit::load_subject(dir + "/data/" + name + ".yaml");
  p.truth = armfit::load_truth(dir + "/data/synthetic/" + name + ".truth.yaml");
  armfit::GeneratorRun run;
  run.seed = seed;
  const armfit::ProtocolOptions opt = armfit::protocol_options_for(p.subject.subject);
  p.protocol = armfit::generate_protocol(p.subject.subject, p.truth, run, opt);
  for (const armfit::TrialRecord& rec : p.protocol.trials) {
    const auto file = std::find_if(p.protocol.files.begin(), p.protocol.files.end(),
                                   [&](const auto& f) { return f.name == rec.plan.file_name; });
    REQUIRE(file != p.protocol.files.end());
    const armfit::MarkerData m = armfit::parse_vicon_csv(file->text, file->name);
    p.trials.push_back(armfit::process_trial(m, p.subject.markers, rec.plan.experiment, rec.plan.load_kg, window_s));
  }
  armfit::apply_quality_control(p.trials);
  p.averages = armfit::average_configurations(p.trials);
  return p;
}

}  // namespace armfit_test
