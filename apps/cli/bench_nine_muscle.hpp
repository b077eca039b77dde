// armfit_bench --nine-muscle: speed of the nine-muscle simulator (a benchmark, nothing
// asserts): a 2-s passive free fall (the data's arm26 forearm, hanging upper arm phi = 0,
// released at rest at alpha0 = 90 deg, default passive parameters), outputs at 200 Hz, one
// thread; the median over the runs at several tolerances, with CVODE's counts and the largest
// angle difference from a reference at rtol 1e-11.
#pragma once

namespace armfit_bench {

/// Prints one row per tolerance choice; `runs` >= 21 timed runs each (after one warm-up).
void run_nine_muscle_benchmark(int runs = 21);

}  // namespace armfit_bench
