// armfit_bench's stepper benchmarks (--stepper): one 1-ms control step with stimulation and
// activation (median over many steps), a 10-s closed-loop run at 1 kHz, the continuous
// four-state mode against the held mode, and the agreement with the free-fall simulator
// (without and with a stretch reflex).
#pragma once

#include <string>

namespace armfit_bench {

struct StepperBenchOptions {
  int runs = 5;          ///< repetitions; medians and ranges are reported
  int steps = 10000;     ///< control steps per run (10 s at 1 kHz)
};

/// Runs and prints them; returns the process exit code (1 on bad input, with a message).
int run_stepper_benchmarks(const std::string& subject_file, const std::string& params_file,
                           const StepperBenchOptions& options = {});

}  // namespace armfit_bench
