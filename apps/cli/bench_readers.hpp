// armfit_bench --readers: how fast the recording readers are (a benchmark, nothing asserts):
// one 10-s, 40-marker, 200 Hz trial, generated in memory, parsed from memory in each format.
#pragma once

namespace armfit_bench {

/// Prints the median parse time of each format over `runs` runs.
void run_reader_benchmark(int runs = 21);

}  // namespace armfit_bench
