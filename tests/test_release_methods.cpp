// The release without a trigger block: from the forearm's own motion (against the known
// release times of generated trials with the protocol's noise), from an analog channel, from
// an event of the file, from the subject file, and which method the automatic choice takes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/subject_file.hpp"
#include "recordings/elbow_angle.hpp"
#include "recordings/release.hpp"
#include "recordings/release_method.hpp"
#include "recordings/trial.hpp"
#include "synth/protocol.hpp"
#include "synth/truth_file.hpp"

namespace {

std::string source_path(const std::string& rel) { return std::string(ARMFIT_SOURCE_DIR) + "/" + rel; }

/// The trigger block's markers removed: a lab without one.
armfit::MarkerData without_trigger(armfit::MarkerData m) {
  for (const char* name : {"TrigA", "TrigB"}) {
    if (const auto i = m.find(name)) {
      m.names.erase(m.names.begin() + static_cast<long>(*i));
      m.xyz.erase(m.xyz.begin() + static_cast<long>(*i));
    }
  }
  return m;
}

}  // namespace

TEST_CASE("release from motion: within one frame of the truth in generated protocols", "[no_asan]") {
  // The four default subjects' full protocols (48 trials each, 200 Hz, marker noise, soft-tissue
  // drift, gaps, a not-relaxed trial), trigger markers removed; the truth is the generator's t_r.
  int within = 0, total = 0, found = 0;
  double worst = 0;
  std::vector<std::string> misses;
  std::vector<double> signed_err;
  for (int n = 1; n <= 4; ++n) {
    const armfit::LoadedSubject ls = armfit::load_subject(source_path(fmt::format("data/P{}.yaml", n)));
    const armfit::SyntheticTruth truth = armfit::load_truth(source_path(fmt::format("data/synthetic/P{}.truth.yaml", n)));
    const armfit::ProtocolOptions opt = armfit::protocol_options_for(ls.subject);
    for (const armfit::TrialPlan& plan : armfit::protocol_plan()) {
      const armfit::GeneratedTrial g = armfit::generate_trial(ls.subject, truth, 11, plan.experiment, plan.trial, opt);
      const armfit::MarkerData m = without_trigger(g.markers);
      const armfit::AngleTrace trace = armfit::elbow_angle_trace(m, {});
      const armfit::Release r = armfit::detect_release_from_motion(trace.t, trace.theta);
      ++total;
      if (!r.found) {
        misses.push_back(fmt::format("P{} {}: not found ({})", n, plan.file_name, r.reason));
        continue;
      }
      ++found;
      CHECK(r.method == armfit::ReleaseMethod::motion);
      const double err = std::fabs(r.t - g.record.release_time);
      signed_err.push_back((r.t - g.record.release_time) * m.rate_hz);
      worst = std::max(worst, err);
      if (err <= 1.0 / m.rate_hz)
        ++within;
      else
        misses.push_back(fmt::format("P{} {}: {:.2f} frames off, clarity {:.0f}", n, plan.file_name,
                                     err * m.rate_hz, r.clarity));
    }
  }
  for (const std::string& s : misses) fmt::print("  {}\n", s);
  std::sort(signed_err.begin(), signed_err.end());
  if (!signed_err.empty())
    fmt::print("release from motion: {} of {} within one frame, worst {:.2f} ms; error in frames, 5/50/95 %: {:.2f} {:.2f} {:.2f}\n", within, total, worst * 1e3,
               signed_err[signed_err.size() / 20], signed_err[signed_err.size() / 2],
               signed_err[signed_err.size() * 19 / 20]);
  INFO(fmt::format("{} of {} within one frame, {} found, worst {:.2f} ms", within, total, found, worst * 1e3));
  CHECK(total == 192);
  CHECK(within >= 0.95 * total);
}

TEST_CASE("release from motion: direction, noise and no motion") {
  const double rate = 200, tr = 1.2345;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.002);
  for (double sign : {1.0, -1.0}) {
    std::vector<double> t, th;
    for (int k = 0; k < 600; ++k) {
      const double tk = k / rate, u = tk > tr ? tk - tr : 0.0;
      t.push_back(tk);
      th.push_back(1.5 + sign * 0.5 * 15.0 * u * u + noise(rng));
    }
    const armfit::Release r = armfit::detect_release_from_motion(t, th);
    REQUIRE(r.found);
    CHECK(r.t == Approx(tr).margin(1.0 / rate));
    CHECK(r.accel == Approx(15.0).epsilon(0.2));
    CHECK(r.source == (sign > 0 ? "forearm motion (flexing)" : "forearm motion (extending)"));
    // The departure over 10 frames, (a/2)(0.05 s)^2 = 0.019 rad, in noise SDs: about 9.
    CHECK(r.clarity == Approx(0.5 * 15.0 * 0.05 * 0.05 / 0.002).epsilon(0.3));
  }
  std::vector<double> t, th;
  for (int k = 0; k < 600; ++k) {
    t.push_back(k / rate);
    th.push_back(1.5 + noise(rng));
  }
  const armfit::Release r = armfit::detect_release_from_motion(t, th);
  CHECK_FALSE(r.found);
  CHECK_THAT(r.reason, Catch::StartsWith("forearm never moved from rest more than 3 deg (largest departure 0."));
}

TEST_CASE("release from an analog channel: a switch opening, a force sensor unloading") {
  const double rate = 1000, tr = 2.0004;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<double> t, v;
  for (int k = 0; k < 4000; ++k) {
    const double tk = k / rate;
    t.push_back(tk);
    // A switch: 5 V closed, 0 V open, a 1-ms linear edge starting at tr.
    const double u = std::clamp((tk - tr) / 0.001, 0.0, 1.0);
    v.push_back(5.0 * (1 - u) + noise(rng));
  }
  const armfit::Release r = armfit::detect_release_in_analog(t, v, std::nullopt, "Switch");
  REQUIRE(r.found);
  // The half-level crossing lies in the middle of the edge.
  CHECK(r.t == Approx(tr + 0.0005).margin(1.0 / rate));
  CHECK(r.clarity > 100);
  CHECK_THAT(r.source, Catch::Contains("falling through 2.5"));
  const armfit::Release high = armfit::detect_release_in_analog(t, v, 4.0, "Switch");
  REQUIRE(high.found);
  CHECK(high.t == Approx(tr + 0.0002).margin(1.0 / rate));
  const armfit::Release never = armfit::detect_release_in_analog(t, v, -3.0, "Switch");
  CHECK_FALSE(never.found);
  CHECK(never.reason == "analog channel Switch never crossed -3 for 5 samples");
  const std::vector<double> flat(100, 1.0), tf(t.begin(), t.begin() + 100);
  CHECK_THAT(armfit::detect_release_in_analog(tf, flat, std::nullopt, "S").reason, Catch::Contains("constant"));
}

TEST_CASE("release methods of a marker trial: automatic, event, analog, time") {
  const armfit::LoadedSubject ls = armfit::load_subject(source_path("data/P1.yaml"));
  const armfit::SyntheticTruth truth = armfit::load_truth(source_path("data/synthetic/P1.truth.yaml"));
  const armfit::GeneratedTrial g =
      armfit::generate_trial(ls.subject, truth, 4, armfit::Experiment::flexion_horizontal, 2,
                             armfit::protocol_options_for(ls.subject));
  const double tr = g.record.release_time, rate = g.markers.rate_hz;
  const armfit::AngleTrace trace = armfit::elbow_angle_trace(g.markers, {});
  // The file's clock puts frame 1 at 0 s: the trial's first frame is frame[0].
  const double clock0 = static_cast<double>(g.markers.frame[0] - 1) / rate;
  armfit::ReleaseSpec spec;

  SECTION("automatic: the trigger markers when the file has them, else the motion") {
    const armfit::Release a = armfit::find_marker_release(g.markers, {}, trace.t, trace.theta, spec);
    REQUIRE(a.found);
    CHECK(a.method == armfit::ReleaseMethod::trigger);
    CHECK(a.source == "TrigA, TrigB");
    CHECK(a.t == Approx(tr).margin(1.0 / rate));
    const armfit::MarkerData none = without_trigger(g.markers);
    const armfit::Release b = armfit::find_marker_release(none, {}, trace.t, trace.theta, spec);
    REQUIRE(b.found);
    CHECK(b.method == armfit::ReleaseMethod::motion);
    CHECK(b.t == Approx(tr).margin(1.0 / rate));
  }
  SECTION("an event of the file, on the file's clock") {
    armfit::MarkerData m = g.markers;
    m.events = {{"Foot Strike", "Left", 0.3}, {"Release", "General", clock0 + tr}};
    spec.method = armfit::ReleaseMethod::event;
    spec.event = "Release";
    const armfit::Release r = armfit::find_marker_release(m, {}, trace.t, trace.theta, spec);
    REQUIRE(r.found);
    CHECK(r.t == Approx(tr).margin(1e-12));
    CHECK(std::isnan(r.clarity));
    spec.event = "Lift";
    const armfit::Release missing = armfit::find_marker_release(m, {}, trace.t, trace.theta, spec);
    CHECK_FALSE(missing.found);
    CHECK(missing.reason == "no event Lift in the file (events: Foot Strike, Release)");
  }
  SECTION("an analog channel, on the file's clock") {
    armfit::MarkerData m = g.markers;
    armfit::AnalogChannel c;
    c.name = "Switch";
    c.unit = "V";
    c.rate_hz = 1000;
    c.t0_s = clock0;
    for (int k = 0; k < 10000; ++k) c.v.push_back(clock0 + k / 1000.0 < clock0 + tr ? 5.0 : 0.0);
    m.analog = {c};
    spec.method = armfit::ReleaseMethod::analog;
    spec.channel = "Switch";
    const armfit::Release r = armfit::find_marker_release(m, {}, trace.t, trace.theta, spec);
    REQUIRE(r.found);
    CHECK(r.t == Approx(tr).margin(1e-3));
    spec.channel = "Force";
    CHECK(armfit::find_marker_release(m, {}, trace.t, trace.theta, spec).reason ==
          "no analog channel Force in the file (channels: Switch)");
  }
  SECTION("the subject file's time") {
    spec.method = armfit::ReleaseMethod::time;
    spec.time_s = clock0 + tr;
    const armfit::Release r = armfit::find_marker_release(g.markers, {}, trace.t, trace.theta, spec);
    REQUIRE(r.found);
    CHECK(r.t == Approx(tr).margin(1e-12));
    CHECK(trace.t[r.frame] <= r.t);
    CHECK(trace.t[r.frame + 1] > r.t);
  }
}

TEST_CASE("release of an angle recording: the file's zero, the motion, a given time") {
  const double rate = 100, tr = 3.21;
  std::vector<double> t, th;
  for (int k = 0; k < 700; ++k) {
    const double tk = k / rate, u = tk > tr ? tk - tr : 0.0;
    t.push_back(tk);
    th.push_back(0.5 + 0.5 * 20.0 * u * u * std::exp(-u));
  }
  armfit::ReleaseSpec spec;
  const armfit::Release m = armfit::find_angle_release(t, th, false, spec);
  REQUIRE(m.found);
  CHECK(m.method == armfit::ReleaseMethod::motion);
  CHECK(m.t == Approx(tr).margin(1.0 / rate));
  const armfit::Release z = armfit::find_angle_release(t, th, true, spec);
  CHECK(z.method == armfit::ReleaseMethod::file_zero);
  CHECK(z.t == 0.0);
  spec.method = armfit::ReleaseMethod::time;
  spec.time_s = 3.2;
  CHECK(armfit::find_angle_release(t, th, false, spec).t == 3.2);
  spec.method = armfit::ReleaseMethod::trigger;
  CHECK_THAT(armfit::find_angle_release(t, th, false, spec).reason, Catch::Contains("no trigger markers"));
}
