// Averaging the repeated trials of each configuration (journal sec. 5: "repeated trials from
// each experimental configuration (e.g. exp2 0 kg) were averaged to give an average time
// history", the measured trajectory of eq. 19).
//
// For each (experiment, load) with at least one used trial, on the common grid t_k = k/rate
// from the release: mean_k = (1/n_k) sum_i theta_i(t_k) and the sample standard deviation
// sd_k = sqrt(sum_i (theta_i(t_k) - mean_k)^2 / (n_k - 1)) (0 when n_k = 1), with n_k the
// number of trials with a finite sample at t_k (a forced-in trial may end early). All three
// experiments are averaged, experiment 1 too (the journal leaves it out of the fit only).
#pragma once

#include <cstddef>
#include <vector>

#include "armfit/experiment.hpp"
#include "trial.hpp"

namespace armfit {

struct ConfigurationAverage {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;              ///< [kg]
  std::vector<double> t;           ///< grid [s from release]: that of the first trial used
  std::vector<double> mean;        ///< mean elbow angle [rad]; NaN where n = 0
  std::vector<double> sd;          ///< sample SD [rad]; 0 where n = 1, NaN where n = 0
  std::vector<std::size_t> n;      ///< trials with a sample at each t
  std::size_t n_trials = 0;        ///< trials averaged
  double theta0_mean = 0;          ///< mean of their theta0 [rad]
  double theta0_sd = 0;            ///< sample SD of their theta0 [rad]; 0 with one trial
  std::vector<std::size_t> trials; ///< their indices in the input, ascending
};

/// The averages of the used trials (ProcessedTrial::used), ordered by experiment number, then
/// load. A trial whose grid differs from the configuration's (another rate or window) is
/// brought onto it by cubic_resample of its own trajectory. Deterministic: the same input
/// gives bit-identical output (fixed summation order).
std::vector<ConfigurationAverage> average_configurations(const std::vector<ProcessedTrial>& trials);

}  // namespace armfit
