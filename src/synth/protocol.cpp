#include "synth/protocol.hpp"

#include "recordings/trial.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "armfit/model.hpp"
#include "io/atomic_file.hpp"
#include "recordings/vicon_csv.hpp"
#include "synth/random.hpp"

namespace armfit {
namespace {

constexpr std::size_t arm_marker_count = 8;   // ShoTop ... Hand: skin markers
constexpr std::size_t marker_count = 10;      // + TrigA, TrigB
constexpr int drift_components_max = 3;
constexpr double drift_freq_min = 0.05, drift_freq_max = 0.5;  // [Hz]
constexpr std::uint64_t gap_stream_key = 0x67617073;           // "gaps"

std::string load_text(double load_kg) { return fmt::format("{}", load_kg); }

std::string trial_file_name(Experiment e, double load_kg, int trial) {
  return fmt::format("exp{}_{}kg_t{:02d}.csv", number(e), load_text(load_kg), trial);
}

/// A gap decided by the protocol-level plan, before the trial's release time is known.
struct PlannedGap {
  std::string marker;
  int frames = 0;
  bool explicit_start = false;
  double start = 0;      ///< explicit: seconds after the release
  bool inside = false;   ///< random: inside the QC window
  double u = 0;          ///< random: placement within the allowed range, [0, 1)
};

using GapPlan = std::map<std::pair<int, int>, std::vector<PlannedGap>>;

bool is_not_relaxed(const SyntheticTruth& t, Experiment e, int trial) {
  return t.not_relaxed && t.not_relaxed->experiment == e && t.not_relaxed->trial == trial;
}

/// The gap plan of a run: which trials get which gaps. Drawn from its own stream.
GapPlan plan_gaps(const SyntheticTruth& truth, std::uint64_t seed, const ProtocolOptions& opt) {
  GapPlan plan;
  if (truth.gaps_explicit) {
    for (const GapSpec& g : truth.gap_list) {
      PlannedGap p;
      p.marker = g.marker;
      p.frames = g.frames;
      p.explicit_start = true;
      p.start = g.start;
      plan[{number(g.experiment), g.trial}].push_back(p);
    }
    return plan;
  }
  std::vector<std::pair<int, int>> candidates;
  for (int e = 1; e <= 3; ++e)
    for (int t = 1; t <= trials_per_experiment; ++t)
      if (!is_not_relaxed(truth, static_cast<Experiment>(e), t)) candidates.emplace_back(e, t);
  Rng rng(derive_seed(seed, {text_key(truth.subject), gap_stream_key}));
  const auto count = std::min<std::size_t>(static_cast<std::size_t>(truth.gap_count), candidates.size());
  const auto& names = canonical_marker_names();
  for (std::size_t k = 0; k < count; ++k) {
    const auto j = static_cast<std::size_t>(rng.integer(static_cast<long>(k), static_cast<long>(candidates.size()) - 1));
    std::swap(candidates[k], candidates[j]);
    PlannedGap p;
    p.marker = names[static_cast<std::size_t>(rng.integer(0, 6))];  // a marker of eqs. 13-15
    p.frames = static_cast<int>(rng.integer(opt.gap_frames_min, opt.gap_frames_max));
    p.inside = k < (count + 1) / 2;
    p.u = rng.uniform();
    plan[candidates[k]].push_back(p);
  }
  return plan;
}

/// The frame indices (0-based, inclusive) that the quality control checks for gaps: from the
/// first frame of the rest window before the release (recordings/trial.hpp) to the first
/// frame at or after release + qc_window, as recordings/quality.hpp does.
std::pair<long, long> qc_window_frames(double t_r, const ProtocolOptions& opt) {
  const long first = std::max(0L, static_cast<long>(std::ceil((t_r - rest_window_s) * opt.rate_hz - 1e-9)));
  const long last = std::min<long>(opt.frames - 1,
                                   static_cast<long>(std::ceil((t_r + opt.qc_window) * opt.rate_hz - 1e-9)));
  return {first, last};
}

/// Frame indices (0-based) [first, first + n) of a planned gap in a trial released at t_r.
/// Returns n = 0 when an explicit gap falls outside the record.
std::pair<long, long> place_gap(const PlannedGap& g, double t_r, const ProtocolOptions& opt) {
  const long N = opt.frames;
  const long n = g.frames;
  const auto [r0, wlast] = qc_window_frames(t_r, opt);
  if (g.explicit_start) {
    long first = static_cast<long>(std::ceil((t_r + g.start) * opt.rate_hz - 1e-9));
    long last = first + n - 1;
    first = std::max(first, 0L);
    last = std::min(last, N - 1);
    if (last < first) return {0, 0};
    return {first, last - first + 1};
  }
  auto pick = [&](long count) {
    return std::min(count - 1, static_cast<long>(std::floor(g.u * static_cast<double>(count))));
  };
  if (g.inside) {
    const long span = std::max(1L, wlast - n + 1 - r0 + 1);
    return {r0 + pick(span), n};
  }
  const long before = std::max(0L, r0 - n + 1);      // first in [0, r0 - n]
  const long after = std::max(0L, N - n - wlast);    // first in [wlast + 1, N - n]
  if (before + after == 0) return {0, 0};
  const long k = pick(before + after);
  return {k < before ? k : wlast + 1 + (k - before), n};
}

double quantise(double x, double resolution) {
  return std::round(x / resolution) * resolution + 0.0;  // + 0.0: no negative zero
}

/// format_vicon_csv writes 4 decimals of mm; positions on a 0.1 mm grid end in "000", which
/// is dropped (the value is unchanged, the file a third smaller). Cells that do not end in
/// "000" are left as they are.
std::string compact_decimals(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    out += text[i];
    if (text[i] != '.' || i + 4 >= n) continue;
    if (std::isdigit(static_cast<unsigned char>(text[i + 1])) && text[i + 2] == '0' &&
        text[i + 3] == '0' && text[i + 4] == '0' &&
        (i + 5 == n || text[i + 5] == ',' || text[i + 5] == '\r' || text[i + 5] == '\n')) {
      out += text[i + 1];
      i += 4;
    }
  }
  return out;
}

/// One axis of a skin marker's drift: up to three sinusoids.
struct Drift {
  int components = 0;
  std::array<double, drift_components_max> amp{}, freq{}, phase{};
  double at(double t) const {
    double d = 0;
    for (int c = 0; c < components; ++c) d += amp[c] * std::sin(2 * M_PI * freq[c] * t + phase[c]);
    return d;
  }
};

/// The angle-format file of a trial: the normal marker processing (eqs. 13-18, release
/// detection) of the generated markers, t from the detected release.
std::string angle_csv_text(const MarkerData& m, const TrialRecord& rec, const ProtocolOptions& opt) {
  const ProcessedTrial p = process_trial(m, MarkerNameMap{}, rec.plan.experiment, rec.plan.load_kg, opt.qc_window);
  if (!p.release_found)
    throw std::runtime_error(fmt::format("{}: no release detected in the generated markers ({})",
                                         rec.plan.file_name, p.release.reason));
  std::string out = fmt::format(
      "# Synthetic recording (armfit_synth): elbow angle of eqs. 13-18 from the generated noisy\n"
      "# markers, t from the release detected from the trigger block. {}, experiment {}, {} kg.\n"
      "t,theta\n",
      rec.plan.file_name, number(rec.plan.experiment), load_text(rec.plan.load_kg));
  const double lo = p.t_release - opt.angle_rest_s, hi = p.t_release + opt.angle_after_s;
  std::size_t first = p.angle.t.size(), last = 0;
  for (std::size_t i = 0; i < p.angle.t.size(); ++i) {
    const double t = p.angle.t[i];
    if (t < lo || t > hi) continue;
    first = std::min(first, i);
    last = i;
    if (!std::isfinite(p.angle.theta[i]))
      throw std::invalid_argument(fmt::format("{}: a marker gap at {:.3f} s cannot be written in the angle format",
                                              rec.plan.file_name, t - p.t_release));
  }
  if (first >= last) throw std::runtime_error(fmt::format("{}: no samples around the release", rec.plan.file_name));
  // The reader infers the rate as (n - 1) / (t_last - t_first) of the values as written;
  // the time origin is moved by at most a few ns so that this is the frame rate exactly.
  auto text_of = [](double t) { return fmt::format("{:.9f}", t + 0.0); };
  auto parsed = [](const std::string& txt) {
    double v = 0;
    std::from_chars(txt.data(), txt.data() + txt.size(), v);
    return v;
  };
  double origin = p.t_release;
  for (int j = 0; j < 200; ++j) {
    const double o = p.t_release + (j % 2 == 0 ? 1.0 : -1.0) * ((j + 1) / 2) * 1e-9;
    const double span = parsed(text_of(p.angle.t[last] - o)) - parsed(text_of(p.angle.t[first] - o));
    if (static_cast<double>(last - first) / span == opt.rate_hz) {
      origin = o;
      break;
    }
  }
  for (std::size_t i = first; i <= last; ++i)
    out += fmt::format("{},{:.5f}\n", text_of(p.angle.t[i] - origin), p.angle.theta[i]);
  return out;
}

void check_trial(Experiment e, int trial) {
  if (number(e) < 1 || number(e) > 3 || trial < 1 || trial > trials_per_experiment)
    throw std::invalid_argument(fmt::format("no trial {} of experiment {} in the protocol", trial, number(e)));
}

GeneratedTrial make_trial(Simulator& sim, const Subject& s, const SyntheticTruth& truth,
                          const GapPlan& gaps, std::uint64_t seed, Experiment e, int trial,
                          const ProtocolOptions& opt) {
  check_trial(e, trial);
  if (truth.subject != s.name)
    throw std::invalid_argument(fmt::format("truth file {} is for subject {}, the subject file for {}",
                                            truth.file, truth.subject, s.name));
  GeneratedTrial out;
  TrialRecord& rec = out.record;
  rec.plan = {e, trial, protocol_trial_load(trial), trial_file_name(e, protocol_trial_load(trial), trial)};

  // Every draw of the trial, in a fixed order and number, whatever the truth's magnitudes
  // (so that a noise-free truth gives the same release times and angles).
  Rng rng(derive_seed(seed, {text_key(s.name), static_cast<std::uint64_t>(number(e)),
                             static_cast<std::uint64_t>(trial)}));
  rec.release_time = rng.uniform(opt.release_min, opt.release_max);
  rec.theta0 = nominal_theta0(e, s.limits.theta_lim1) + truth.theta0_sd * rng.normal();
  rec.trigger_accel = rng.uniform(opt.trigger_accel_min, opt.trigger_accel_max);
  std::array<std::array<Drift, 3>, arm_marker_count> drift{};
  for (auto& marker : drift) {
    for (Drift& d : marker) {
      d.components = static_cast<int>(rng.integer(2, drift_components_max));
      for (int c = 0; c < drift_components_max; ++c) {
        d.freq[c] = rng.uniform(drift_freq_min, drift_freq_max);
        d.phase[c] = rng.uniform(0, 2 * M_PI);
        d.amp[c] = truth.drift * rng.uniform(1.0 / 3.0, 1.0);
      }
    }
  }

  // The angle: theta0 until the release, then the model from rest on the shifted frame times.
  const auto N = static_cast<std::size_t>(opt.frames);
  out.time.resize(N);
  for (std::size_t i = 0; i < N; ++i) out.time[i] = static_cast<double>(i) / opt.rate_hz;
  const double t_r = rec.release_time;
  rec.release_frame = static_cast<long>(std::ceil(t_r * opt.rate_hz)) + 1;
  constexpr double same_instant = 1e-9;  // a frame this close to t_r takes theta0
  std::vector<double> grid{0.0};
  std::size_t first_moving = N;
  for (std::size_t i = 0; i < N; ++i) {
    if (out.time[i] - t_r > same_instant) {
      if (first_moving == N) first_moving = i;
      grid.push_back(out.time[i] - t_r);
    }
  }
  const ArmModel<double> model = make_model(s, truth.params, e, rec.plan.load_kg, truth.effects);
  ActiveForceFunction active;
  if (is_not_relaxed(truth, e, trial) && truth.not_relaxed->force > 0) {
    rec.not_relaxed = true;
    rec.active_muscle = truth.not_relaxed->muscle;
    rec.active_force = truth.not_relaxed->force;
    const bool biceps = rec.active_muscle == Muscle::biceps;
    const double F = rec.active_force;
    active = [biceps, F](double) {
      ActiveForces<double> a;
      (biceps ? a.F_CE1 : a.F_CE2) = F;
      return a;
    };
  }
  Trajectory traj;
  rec.sim = sim.simulate(model, rec.theta0, grid, traj, active ? &active : nullptr);
  if (!rec.sim.ok())
    throw std::runtime_error(fmt::format("simulation of {} failed ({}): {}", rec.plan.file_name,
                                         to_string(rec.sim.status), rec.sim.message));
  out.theta.assign(N, rec.theta0);
  for (std::size_t i = first_moving; i < N; ++i) out.theta[i] = traj.theta[i - first_moving + 1];

  // Markers.
  MarkerData& m = out.markers;
  m.file = rec.plan.file_name;
  m.rate_hz = opt.rate_hz;
  m.subject_prefix = s.name;
  const auto& names = canonical_marker_names();
  m.names.assign(names.begin(), names.end());
  m.frame.resize(N);
  for (std::size_t i = 0; i < N; ++i) m.frame[i] = static_cast<long>(i) + 1;
  m.xyz.assign(marker_count, std::vector<Point3>(N));
  const Point3 wrist0 = joint_centres_at(e, opt.geometry, rec.theta0)[2];
  for (std::size_t i = 0; i < N; ++i) {
    const double t = out.time[i];
    // Measurement terms: the skin markers show the true angle + their offset.
    const std::array<Point3, 8> arm = arm_markers_at(e, opt.geometry, out.theta[i] + measurement_offset(truth.effects, e, out.theta[i]));
    for (std::size_t k = 0; k < arm_marker_count; ++k)
      for (int a = 0; a < 3; ++a) m.xyz[k][i][a] = arm[k][a] + drift[k][a].at(t);
    const double dt = t - t_r;
    const double drop = dt > 0 ? std::min(0.5 * rec.trigger_accel * dt * dt, opt.trigger_drop) : 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      const double side = k == 0 ? opt.trigger_half_spacing : -opt.trigger_half_spacing;
      m.xyz[arm_marker_count + k][i] = {wrist0[0], wrist0[1] + side, wrist0[2] - opt.trigger_below_wrist - drop};
    }
    for (std::size_t k = 0; k < marker_count; ++k)
      for (int a = 0; a < 3; ++a)
        m.xyz[k][i][a] = quantise(m.xyz[k][i][a] + truth.marker_sd * rng.normal(), opt.resolution);
  }

  // Gaps.
  if (const auto it = gaps.find({number(e), trial}); it != gaps.end()) {
    const auto [r0, wlast] = qc_window_frames(t_r, opt);
    for (const PlannedGap& g : it->second) {
      const auto [first, n] = place_gap(g, t_r, opt);
      if (n == 0) continue;
      const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), g.marker) - names.begin());
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (long i = first; i < first + n; ++i) m.xyz[k][static_cast<std::size_t>(i)] = {nan, nan, nan};
      GapRecord gr;
      gr.marker = g.marker;
      gr.first_frame = first + 1;
      gr.frames = static_cast<int>(n);
      gr.start_after_release = out.time[static_cast<std::size_t>(first)] - t_r;
      gr.end_after_release = out.time[static_cast<std::size_t>(first + n - 1)] - t_r;
      gr.in_qc_window = first <= wlast && first + n - 1 >= r0;
      rec.gaps.push_back(gr);
    }
  }

  out.csv = opt.format == OutputFormat::angle ? angle_csv_text(m, rec, opt) : compact_decimals(format_vicon_csv(m));
  return out;
}

std::string manifest_yaml(const Subject& s, const SyntheticTruth& truth, const GeneratorRun& run,
                          const ProtocolOptions& opt, const std::vector<TrialRecord>& trials) {
  std::string y =
      "# Manifest of a synthetic protocol written by armfit_synth: what each recording holds\n"
      "# (release instant, resting angle, faults). Like the truth file it is the generator's\n"
      "# hidden side: the fit must never read it.\n";
  y += "synthetic: true\n";
  y += fmt::format("subject: {}\n", s.name);
  y += fmt::format("subject_file: \"{}\"\n", run.subject_file);
  y += fmt::format("truth_file: \"{}\"\n", run.truth_file);
  y += fmt::format("seed: {}\n", run.seed);
  y += fmt::format("rate_hz: {}\n", opt.rate_hz);
  y += fmt::format("frames: {}        # per trial; frame k at (k - 1) / rate_hz\n", opt.frames);
  y += fmt::format("qc_window: {}      # s after the release: a gap here spoils the trial\n", opt.qc_window);
  // Written only when not the defaults, so that a protocol without them keeps its bytes.
  if (opt.format == OutputFormat::angle)
    y += fmt::format("format: angle      # t,theta files: {} s of rest before the detected release, {} s after\n",
                     opt.angle_rest_s, opt.angle_after_s);
  if (!truth.effect_names.empty()) y += fmt::format("effects: [{}]  # hidden, see the truth file\n", fmt::join(truth.effect_names, ", "));
  y += "trials:\n";
  // "    key: value   # comment", comments aligned.
  auto field = [&y](const std::string& key, const std::string& value, const char* comment) {
    const std::string kv = fmt::format("{}: {}", key, value);
    y += comment[0] != '\0' ? fmt::format("    {:<26} # {}\n", kv, comment) : fmt::format("    {}\n", kv);
  };
  for (const TrialRecord& r : trials) {
    y += fmt::format("  - file: {}\n", r.plan.file_name);
    field("experiment", fmt::format("{}", number(r.plan.experiment)), "");
    field("load", load_text(r.plan.load_kg), "kg");
    field("trial", fmt::format("{}", r.plan.trial), "");
    field("release_time", fmt::format("{:.6f}", r.release_time), "s after frame 1");
    field("release_frame", fmt::format("{}", r.release_frame), "first frame at or after the release");
    field("theta0", fmt::format("{:.6f}", r.theta0),
          fmt::format("rad ({:.2f} deg), resting angle", r.theta0 * 180 / M_PI).c_str());
    field("trigger_accel", fmt::format("{:.3f}", r.trigger_accel), "m/s^2, trigger block");
    field("not_relaxed", r.not_relaxed ? "true" : "false", "");
    if (r.not_relaxed)
      field("active", fmt::format("{{muscle: {}, force: {}}}", r.active_muscle == Muscle::biceps ? "biceps" : "triceps",
                                  r.active_force),
            "N, constant contractile force");
    if (r.gaps.empty()) {
      field("gaps", "[]", "");
    } else {
      y += "    gaps:\n";
      for (const GapRecord& g : r.gaps)
        y += fmt::format(
            "      - {{marker: {}, first_frame: {}, frames: {}, start_after_release: {:.3f}, "
            "end_after_release: {:.3f}, in_qc_window: {}}}\n",
            g.marker, g.first_frame, g.frames, g.start_after_release, g.end_after_release,
            g.in_qc_window ? "true" : "false");
    }
  }
  return y;
}

std::string recordings_yaml(const Subject& s, const GeneratorRun& run, const std::vector<TrialRecord>& trials) {
  std::string prefix = run.recordings_prefix;
  if (!prefix.empty() && prefix.back() != '/') prefix += '/';
  std::string y = fmt::format(
      "# recordings: list of the synthetic protocol of {} (armfit_synth, seed {}), to paste into the\n"
      "# subject file; paths relative to the subject file's folder.\n"
      "recordings:\n",
      s.name, run.seed);
  for (const TrialRecord& r : trials)
    y += fmt::format("  - {{file: {}{}, experiment: {}, load: {}, note: synthetic}}\n", prefix,
                     r.plan.file_name, number(r.plan.experiment), load_text(r.plan.load_kg));
  return y;
}

std::vector<double> turning_times(const Trajectory& tr, std::vector<double>& angles) {
  std::vector<double> times;
  angles.clear();
  for (std::size_t i = 1; i < tr.t.size(); ++i) {
    const double a = tr.omega[i - 1], b = tr.omega[i];
    if ((a > 0 && b <= 0) || (a < 0 && b >= 0)) {
      times.push_back(tr.t[i - 1] + a / (a - b) * (tr.t[i] - tr.t[i - 1]));
      angles.push_back(a > 0 ? std::max(tr.theta[i], tr.theta[i - 1]) : std::min(tr.theta[i], tr.theta[i - 1]));
    }
  }
  return times;
}

}  // namespace

MarkerGeometry marker_geometry_for(const Subject& s) {
  MarkerGeometry g;
  g.hand = s.arm.l_arm;
  g.forearm = 0.765 * s.arm.l_arm;
  g.upper_arm = 0.186 * s.height;
  return g;
}

ProtocolOptions protocol_options_for(const Subject& s) {
  ProtocolOptions o;
  o.geometry = marker_geometry_for(s);
  return o;
}

std::vector<TrialPlan> protocol_plan() {
  std::vector<TrialPlan> plan;
  for (int e = 1; e <= 3; ++e)
    for (int t = 1; t <= trials_per_experiment; ++t) {
      const double load = protocol_trial_load(t);
      plan.push_back({static_cast<Experiment>(e), t, load, trial_file_name(static_cast<Experiment>(e), load, t)});
    }
  return plan;
}

static void check_format(const SyntheticTruth& truth, const ProtocolOptions& opt) {
  const bool gaps = truth.gaps_explicit ? !truth.gap_list.empty() : truth.gap_count > 0;
  if (opt.format == OutputFormat::angle && gaps)
    throw std::invalid_argument(fmt::format("truth file {} has marker gaps, which the angle format cannot "
                                            "write (an angle CSV has no missing samples): set gaps: 0",
                                            truth.file));
}

GeneratedTrial generate_trial(const Subject& s, const SyntheticTruth& truth, std::uint64_t seed,
                              Experiment e, int trial, const ProtocolOptions& opt) {
  check_format(truth, opt);
  Simulator sim(opt.solver);
  return make_trial(sim, s, truth, plan_gaps(truth, seed, opt), seed, e, trial, opt);
}

GeneratedProtocol generate_protocol(const Subject& s, const SyntheticTruth& truth,
                                    const GeneratorRun& run, const ProtocolOptions& opt) {
  check_format(truth, opt);
  Simulator sim(opt.solver);
  const GapPlan gaps = plan_gaps(truth, run.seed, opt);
  GeneratedProtocol p;
  for (const TrialPlan& t : protocol_plan()) {
    GeneratedTrial g = make_trial(sim, s, truth, gaps, run.seed, t.experiment, t.trial, opt);
    p.trials.push_back(g.record);
    p.files.push_back({g.record.plan.file_name, std::move(g.csv)});
  }
  p.files.push_back({"generated.yaml", manifest_yaml(s, truth, run, opt, p.trials)});
  p.files.push_back({"recordings.yaml", recordings_yaml(s, run, p.trials)});
  return p;
}

std::uintmax_t write_protocol(const GeneratedProtocol& p, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  std::uintmax_t bytes = 0;
  for (const GeneratedFile& f : p.files) {
    write_file_atomically(folder / f.name, f.text);
    bytes += f.text.size();
  }
  return bytes;
}

std::vector<ConfigurationObservation> observe_configurations(const Subject& s,
                                                             const PassiveParams<double>& p) {
  Simulator sim(ProtocolOptions::default_solver());
  const std::vector<double> grid = uniform_grid(3.0, 1000.0);
  std::vector<ConfigurationObservation> out;
  for (int en = 1; en <= 3; ++en) {
    const auto e = static_cast<Experiment>(en);
    for (double load : {0.0, 1.0, 2.0}) {
      Trajectory tr;
      const SimResult r = sim.simulate(make_model(s, p, e, load), nominal_theta0(e, s.limits.theta_lim1), grid, tr);
      if (!r.ok())
        throw std::runtime_error(fmt::format("simulation of experiment {}, {} kg failed ({}): {}", en,
                                             load, to_string(r.status), r.message));
      ConfigurationObservation o;
      o.experiment = e;
      o.load_kg = load;
      std::vector<double> angles;
      const std::vector<double> times = turning_times(tr, angles);
      if (!times.empty()) {
        o.first_turn_time = times[0];
        o.first_turn_angle = angles[0];
      }
      if (times.size() > 1) o.second_turn_angle = angles[1];
      std::size_t n = 0;
      while (n < times.size() && times[n] <= 2.0) ++n;
      o.turns_2s = static_cast<int>(n);
      o.cycles_2s = static_cast<double>(n) / 2;
      if (n >= 2) o.last_swing_amplitude = std::abs(angles[n - 1] - angles[n - 2]) / 2;
      else if (n == 1) o.last_swing_amplitude = std::abs(angles[0] - tr.theta[0]) / 2;
      o.max_angle_2s = tr.theta[0];
      for (std::size_t i = 0; i < tr.t.size() && tr.t[i] <= 2.0; ++i) o.max_angle_2s = std::max(o.max_angle_2s, tr.theta[i]);
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace armfit
