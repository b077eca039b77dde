// After the fit: where and how the simulation and the recordings disagree, which physics of
// the catalogue (armfit/effects.hpp) explains it, and how much the fit improves once that
// physics is added. diagnose() sequences the steps, each in its own file:
//   residuals.hpp          locate: residuals against the trials' noise, mismatch windows
//   inverse_dynamics.hpp   the missing torque dM(t) (Wojnicz eq. 11) from the measurements
//   step_consistency.hpp   absorbed effects: parameters fitted per load and per experiment
//                          that disagree, or lie outside their physiological range
//   step_screen.hpp        screen: rank the catalogue's terms by how much of dM(t) they explain
//   step_refit.hpp         refit: the base model plus a candidate term, refitted
//   step_test.hpp          test: the nested F-test of the refit's improvement
//   step_validate.hpp      validate: leave-one-configuration-out cross-validation
//   step_accept.hpp        accept: the decision from the test and the validation; the verdict
//   step_describe.hpp      describe what the catalogue cannot: a sparse fit of dM(t)
// Shared: records.hpp (what the steps find), configurations.hpp (the model runs on the
// configurations), parameter_layout.hpp (a refit's free parameters). The report layer
// (report/diagnosis_report.hpp) says the findings in sentences.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "records.hpp"
#include "../fit/objective.hpp"
#include "../fit/thread_pool.hpp"
#include "../simulate/simulator.hpp"

namespace armfit {

/// Everything the diagnosis needs: the subject, its averaged configurations (all
/// experiments), their trials, which experiments the fit used, and the fitted parameters.
struct DiagnosisInput {
  const Subject* subject = nullptr;
  std::vector<FitTarget> fitted;     ///< the fit's configurations (window 2 s), with trials
  std::vector<FitTarget> held_out;   ///< the others (experiment 1), with trials
  PassiveParams<double> params{};    ///< the fit's result
};

using DiagnosisProgress = std::function<void(const std::string& line)>;

/// Runs the diagnosis. Deterministic for given inputs and independent of the thread count.
Diagnosis diagnose(const DiagnosisInput& input, ThreadPool& pool, const DiagnosisOptions& options,
                   SolverOptions solver = {}, const std::atomic<bool>* stop = nullptr,
                   const DiagnosisProgress& progress = {});

}  // namespace armfit
