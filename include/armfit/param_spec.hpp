// The one description of a model parameter: its name, unit, fit bounds, typical scale,
// physiological range and meaning. The seven passive parameters (armfit/parameters.hpp,
// passive_parameters) and every candidate term's parameters (armfit/terms/*.hpp, params)
// are lists of it, so that loaders, the optimiser, the uncertainty, the reports and the
// file writers read one table instead of keeping their own copies.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace armfit {

enum class ParamKind {
  amplitude,  ///< the term is off when all its amplitudes are zero (the journal's model)
  shape,      ///< the form of its law (a delay, a threshold, a smoothing width, a fade time)
  passive,    ///< one of the journal's seven passive parameters (always in the model)
};

/// One parameter of the model: a passive parameter or a term's.
struct ParamSpec {
  std::string_view name;   ///< unique over the model (a key in parameters, truth files and reports)
  std::string_view unit;
  double lower, upper;     ///< bounds of a fit, and what every reader of a value accepts
  double scale;            ///< typical magnitude (simplex step; 1 % of it: finite-difference step)
  /// Terms: magnitudes plausible in a human elbow, from hardly detectable to obvious.
  /// Passive parameters: the range a relaxed human elbow's value lies in (a fitted value
  /// beyond it by its whole interval is an absorbed effect, diagnose/consistency.hpp).
  double phys_low, phys_high;
  ParamKind kind;
  bool fitted;             ///< estimated by the fit or the diagnosis; otherwise held at `value`
  bool per_experiment;     ///< one value per experiment (1, 2, 3)
  double value;            ///< default: 0 for an amplitude, the fixed value of a shape parameter
  int side;                ///< -1: both; 0 / 1: biceps / triceps (muscle places), extension / flexion (limit)
  bool two_sided;          ///< plausible with either sign (phys range taken for |value|)
  std::string_view doc = {};  ///< what it is, in a few words (reports, parameters files)
  /// Shape parameters: the values the diagnosis profiles it over when its term is a
  /// candidate (the first grid_size of grid, ascending; `value` among them). None: held at value.
  std::array<double, 5> grid = {};
  std::size_t grid_size = 0;
};

/// Whether the diagnosis chooses this parameter from its grid (a shape with two or more values).
constexpr bool profiled(const ParamSpec& p) { return p.kind == ParamKind::shape && p.grid_size > 1; }

}  // namespace armfit
