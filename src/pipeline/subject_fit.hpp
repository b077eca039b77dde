// The main job for one subject: recordings -> averaged trajectories -> fit -> held-out
// prediction -> uncertainty and MAE surfaces -> diagnosis -> results folder. The stages are
// those of pipeline/pipeline.hpp; this one only runs them in order, reports progress and
// publishes the results folder.
#pragma once

#include <atomic>
#include <filesystem>
#include <ostream>

#include "../diagnose/diagnosis.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

struct SubjectRunOptions {
  std::filesystem::path subject_file;
  std::filesystem::path out_dir;      ///< empty: `results/<subject>`
  unsigned threads = 0;               ///< 0: the hardware's
  bool surfaces = true;               ///< compute and draw the MAE surfaces
  bool diagnose = true;               ///< run the diagnosis of model mismatch after the fit
  DiagnosisOptions diagnosis{};       ///< its settings
  int surface_points = 11;            ///< per axis
  SolverOptions solver{};
  const std::atomic<bool>* stop = nullptr;  ///< set by Ctrl-C: finish cleanly with what was reached
  std::ostream* progress = nullptr;   ///< progress and the summary table; null: silent
};

struct SubjectRunSummary {
  bool interrupted = false;
  double mae = 0;
  std::filesystem::path out_dir;  ///< where the results went
  bool beside_earlier = false;    ///< interrupted: put beside the earlier complete result...
  std::filesystem::path earlier;  ///< ... which is kept in this folder
};

/// Runs everything and writes the results (README "Outputs") through a
/// staging folder that replaces the results folder only at the end (pipeline/
/// results_folder.hpp). Throws InputError for bad input (before any work is done where it
/// can be detected up front), ResultsFolderRefused when the folder is locked by another run
/// or holds foreign files, ResultsNotWritten when the results could not be written whole
/// (the earlier result is then intact).
SubjectRunSummary run_subject_fit(const SubjectRunOptions& options);

}  // namespace armfit
