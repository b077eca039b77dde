// Test helper: a generated protocol (armfit_synth's in-memory form) taken through the
// pipeline's recordings stage (pipeline/pipeline.hpp) to averaged configurations, as
// `armfit_cli --subject` would take files.
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "io/subject_file.hpp"
#include "pipeline/pipeline.hpp"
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
  armfit::Recordings r = armfit::recordings_from_protocol(p.subject, p.protocol, window_s);
  p.trials = std::move(r.result.trials);
  p.averages = std::move(r.result.averages);
  return p;
}

}  // namespace armfit_test
