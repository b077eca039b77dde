// armfit_cli synth (alias armfit_synth): writes a synthetic recording protocol (journal
// sec. 4) from a hidden truth.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"
#include "synth/protocol.hpp"
#include "synth/truth_file.hpp"

namespace armfit_cli {

namespace {

namespace fs = std::filesystem;

/// The CSV folder relative to the subject file's folder, with '/' separators.
std::string relative_prefix(const fs::path& out, const fs::path& subject) {
  const fs::path base = fs::weakly_canonical(fs::absolute(subject)).parent_path();
  const fs::path target = fs::weakly_canonical(fs::absolute(out));
  fs::path rel = target.lexically_relative(base);
  if (rel.empty()) rel = target;
  return rel.generic_string();
}

void print_observations(const armfit::Subject& s, const armfit::SyntheticTruth& t) {
  constexpr double deg = 180 / M_PI;
  fmt::print("Qualitative check of the truth (nominal start, no noise):\n");
  fmt::print("  exp load  first turn        rebound   turns<=2s  last swing  max<=2s\n");
  for (const auto& o : armfit::observe_configurations(s, t.params)) {
    fmt::print("  {}   {} kg  {:5.3f} s {:6.1f} deg  {:6.1f} deg  {:3d} ({:.1f} cyc)  {:5.2f} deg  {:6.1f} deg\n",
               armfit::number(o.experiment), o.load_kg, o.first_turn_time, o.first_turn_angle * deg,
               o.second_turn_angle * deg, o.turns_2s, o.cycles_2s, o.last_swing_amplitude * deg,
               o.max_angle_2s * deg);
  }
}

}  // namespace

void add_synth_options(CLI::App& app, SynthCommandOptions& o) {
  app.add_option("--subject", o.subject, "Subject file (YAML, e.g. data/P1.yaml)")->required();
  app.add_option("--truth", o.truth, "Truth file (YAML, e.g. data/synthetic/P1.truth.yaml)")->required();
  app.add_option("--seed", o.seed, "Seed of all random draws")->default_val(1);
  app.add_option("--out", o.out, "Output folder (e.g. data/synthetic/P1)")->required();
  app.add_flag("--quiet", o.quiet, "Print only the summary line");
  app.add_option("--format", o.format,
                 "vicon: Vicon Nexus CSVs of the markers; angle: compact t,theta CSVs computed from "
                 "those markers by the normal processing (no gaps allowed)")
      ->check(CLI::IsMember({"vicon", "angle"}))
      ->default_val("vicon");
  app.add_option("--angle-rest", o.angle_rest, "angle format: seconds of rest written before the release")
      ->check(CLI::Range(0.3, 4.0))
      ->default_val(0.5);
  app.add_option("--angle-after", o.angle_after, "angle format: seconds written after the release")
      ->check(CLI::Range(2.1, 4.0))
      ->default_val(2.5);
}

int run_synth_command(const SynthCommandOptions& o) {
  armfit::LoadedSubject loaded = armfit::load_subject(o.subject);
  for (const auto& w : loaded.warnings) fmt::print(stderr, "warning: {}\n", w);
  const armfit::Subject& s = loaded.subject;
  const armfit::SyntheticTruth truth = armfit::load_truth(o.truth);
  if (truth.subject != s.name)
    throw armfit::InputError(o.truth, 0, "subject",
                             fmt::format("truth is for subject {}, but {} describes subject {}",
                                         truth.subject, o.subject, s.name));
  if (!o.quiet) {
    try {
      print_observations(s, truth);
    } catch (const std::runtime_error& e) {  // it simulates: a failure is the solver's
      if (dynamic_cast<const armfit::InputError*>(&e)) throw;
      throw SimulationFailed(e.what());
    }
  }

  armfit::GeneratorRun run;
  run.seed = o.seed;
  run.truth_file = o.truth;
  run.subject_file = o.subject;
  run.recordings_prefix = relative_prefix(o.out, o.subject);
  armfit::ProtocolOptions opt = armfit::protocol_options_for(s);
  if (o.format == "angle") {
    opt.format = armfit::OutputFormat::angle;
    opt.angle_rest_s = o.angle_rest;
    opt.angle_after_s = o.angle_after;
  }
  if (!o.quiet && !truth.effect_names.empty())
    fmt::print("Hidden effects: {}\n", fmt::join(truth.effect_names, ", "));
  armfit::GeneratedProtocol p;
  try {
    p = armfit::generate_protocol(s, truth, run, opt);
  } catch (const std::invalid_argument& e) {
    throw armfit::InputError(o.truth, 0, "gaps", e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const armfit::InputError*>(&e)) throw;
    throw SimulationFailed(e.what());
  }
  std::uintmax_t bytes = 0;
  write_output("--out", [&] { bytes = armfit::write_protocol(p, o.out); });
  if (!o.quiet) {
    for (const auto& r : p.trials) {
      if (!r.not_relaxed && r.gaps.empty()) continue;
      fmt::print("  {}:", r.plan.file_name);
      if (r.not_relaxed)
        fmt::print(" not relaxed ({} {} N)", r.active_muscle == armfit::Muscle::biceps ? "biceps" : "triceps",
                   r.active_force);
      for (const auto& g : r.gaps)
        fmt::print(" gap {} frames {}-{} ({:+.3f} s after release, {})", g.marker, g.first_frame,
                   g.first_frame + g.frames - 1, g.start_after_release,
                   g.in_qc_window ? "inside the QC window" : "outside the QC window");
      fmt::print("\n");
    }
  }
  fmt::print("{}: {} trials, seed {} -> {} ({} files, {:.1f} MB)\n", s.name, p.trials.size(), o.seed,
             o.out, p.files.size(), static_cast<double>(bytes) / 1e6);
  return exit_ok;
}

}  // namespace armfit_cli
