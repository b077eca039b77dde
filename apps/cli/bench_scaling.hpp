// armfit_bench --scaling: how the fit's and the diagnosis's cost grows with the study (a
// benchmark, nothing asserts). On generated P1 protocols (in memory; the default truth, and a
// demo truth hiding a term, so that the diagnosis has something to name): the
// number of trials averaged per configuration, the number of fitted configurations and the
// length of the recordings, each at 1x, 2x and 4x of the journal's protocol, one at a time.
#pragma once

#include <cstdint>

namespace armfit_bench {

struct ScalingBenchOptions {
  std::uint64_t seed = 21;  ///< seed of the first generated protocol (the others follow it)
  unsigned threads = 2;
};

void run_scaling_benchmark(const ScalingBenchOptions& options);

}  // namespace armfit_bench
