#include "bench_readers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "recordings/c3d.hpp"
#include "recordings/recording_file.hpp"
#include "recordings/trc.hpp"
#include "recordings/vicon_csv.hpp"

namespace armfit_bench {

namespace {

/// 40 markers moving smoothly around the lab for 10 s at 200 Hz, 1 % of the points gaps.
armfit::MarkerData trial() {
  armfit::MarkerData m;
  m.file = "generated";
  m.rate_hz = 200;
  const std::size_t markers = 40, frames = 2000;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < markers; ++i) m.names.push_back(fmt::format("M{:02}", i));
  for (std::size_t k = 0; k < frames; ++k) m.frame.push_back(static_cast<long>(k + 1));
  m.line.assign(frames, 0);
  m.xyz.resize(markers);
  for (std::size_t i = 0; i < markers; ++i) {
    m.xyz[i].resize(frames);
    for (std::size_t k = 0; k < frames; ++k) {
      const double t = static_cast<double>(k) / m.rate_hz, p = static_cast<double>(i);
      m.xyz[i][k] = {0.5 + 0.3 * std::sin(t + p), 0.2 * std::cos(1.3 * t + p), 1.0 + 0.1 * std::sin(2.1 * t)};
      if (u(rng) < 0.01) m.xyz[i][k] = {NAN, NAN, NAN};
    }
  }
  return m;
}

double median_ms(int runs, const std::function<void()>& f) {
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

void run_reader_benchmark(int runs) {
  const armfit::MarkerData m = trial();
  armfit::C3dWriteOptions integer;
  integer.storage = armfit::C3dWriteOptions::Storage::int16;
  const std::pair<const char*, std::string> files[] = {
      {"C3D, float, Intel", armfit::format_c3d(m)},
      {"C3D, int16, Intel", armfit::format_c3d(m, integer)},
      {"C3D, float, DEC", armfit::format_c3d(m, {armfit::C3dWriteOptions::Storage::float32, 0.1, "DEC", "mm"})},
      {"C3D, float, MIPS", armfit::format_c3d(m, {armfit::C3dWriteOptions::Storage::float32, 0.1, "MIPS", "mm"})},
      {"Vicon Nexus CSV", armfit::format_vicon_csv(m)},
      {"OpenSim TRC", armfit::format_trc(m)},
  };
  fmt::print("recording readers: one 10-s trial, 40 markers, 200 Hz (80 000 points), parsed from memory, median of {} "
             "runs\n",
             runs);
  fmt::print("  {:<20} {:>10} {:>12} {:>14}\n", "format", "size MB", "parse ms", "frames read");
  for (const auto& [name, bytes] : files) {
    std::size_t frames = 0;
    const double direct = median_ms(runs, [&] { frames = armfit::parse_recording(bytes, "bench").markers->frames(); });
    fmt::print("  {:<20} {:>10.2f} {:>12.2f} {:>14}\n", name, static_cast<double>(bytes.size()) / 1e6, direct, frames);
  }
  fmt::print("  (target for C3D: <= 5 ms)\n");
}

}  // namespace armfit_bench
