// Figures of the diagnosis (diagnose/diagnosis.hpp), drawn through gnuplot (render_png):
//  - diagnosis_residuals.png: measured - simulated [mrad] over time, one panel per
//    configuration (rows = experiments, columns = loads, like fit.png), before and (when terms
//    were accepted) after, the +-2 noise band of the trials' mean and the mismatch windows
//    shaded;
//  - diagnosis_moment.png: the moment deviation dM(t) [N m] over the elbow angle and over the
//    angular velocity, one row per experiment, one colour per load, +-2 SD error bars;
//  - diagnosis_fit.png: measured against simulated before and after (report/fit_figures.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "../diagnose/diagnosis.hpp"

namespace armfit {

/// The file names written by write_diagnosis_figures, in that order.
inline constexpr const char* diagnosis_figure_names[] = {"diagnosis_residuals.png", "diagnosis_moment.png",
                                                         "diagnosis_fit.png"};

/// Writes the three figures into `dir` (which must exist), each atomically. A diagnosis
/// without configurations (interrupted before the residuals) still gets the three files, each
/// saying there is nothing to draw. Throws std::runtime_error if gnuplot fails.
void write_diagnosis_figures(const std::filesystem::path& dir, const Diagnosis& d,
                             const std::string& subject);

/// The single figures (also used by the tests).
void plot_diagnosis_residuals(const Diagnosis& d, const std::string& subject,
                              const std::filesystem::path& png);
void plot_diagnosis_moment(const Diagnosis& d, const std::string& subject,
                           const std::filesystem::path& png);
void plot_diagnosis_fit(const Diagnosis& d, const std::string& subject, const std::filesystem::path& png);

}  // namespace armfit
