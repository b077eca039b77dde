// Absorbed effects: a model that leaves physics out can still follow every configuration when
// its parameters bend to each one (a nonlinear muscle fitted as a stiff linear spring, a
// velocity-squared damping as a muscle damper). The residuals then look like noise and only
// the parameters show it: fitted to each load and to each experiment separately, a right
// model's parameters agree within their errors, a wrong model's drift with load or posture;
// and a parameter whose whole confidence interval lies outside its physiological range was
// bent to fit something else.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace armfit {

/// One group of configurations fitted on its own.
struct GroupEstimate {
  std::string label;                  ///< e.g. "1 kg", "experiment 3"
  std::vector<double> value, se;      ///< per parameter, in the order of the names given
  /// Degrees of freedom of the SEs: they rest on the trials' scatter, sum over the group's
  /// configurations of (trials - 1); 0 = known exactly (normal distribution).
  double dof = 0;
};

/// A parameter that differs between two groups by more than their errors allow.
struct ParameterDisagreement {
  std::string parameter;
  std::string group_a, group_b;
  double value_a = 0, se_a = 0, value_b = 0, se_b = 0;
  double z = 0;        ///< (value_a - value_b) / sqrt(se_a^2 + se_b^2)
  double dof = 0;      ///< Welch-Satterthwaite degrees of freedom of z (0: normal)
  double p_value = 1;  ///< two-sided (Student's t), Bonferroni-adjusted over every comparison made
};

/// The groups of one partition of the fitted configurations (by load, by experiment).
struct PartitionTest {
  std::string partition;  ///< "load" or "experiment"
  std::vector<GroupEstimate> groups;
};

/// A determined parameter whose 95 % interval lies wholly outside its physiological range.
struct ImplausibleParameter {
  std::string parameter, unit;
  double value = 0, ci_low = 0, ci_high = 0;
  double range_low = 0, range_high = 0;
};

/// The test behind an implausible verdict: the model refitted with the parameters whose
/// linearised interval lies outside their physiological range held inside it (bounded by the
/// range), and the loss of fit tested by the nested F-test of the q parameters so held.
/// Intervals from a linearisation are too narrow where the MAE surface is a curved flat valley
/// (muscle springs and dampers trading against each other): there a parameter far outside its
/// range can have a physiological value with an equally good fit, which the refit finds.
struct RangeRefit {
  bool done = false;
  std::vector<std::string> parameters;   ///< those held inside their ranges
  double chi2_free = 0, chi2_in_range = 0;  ///< residual statistic (residuals.hpp) on the fitted configurations
  double mae_free = 0, mae_in_range = 0;    ///< mean configuration MAE [rad]
  double n_eff = 0;                      ///< effective samples of the test
  double F = 0, p_value = 1;             ///< nested F-test, q = parameters.size()
  double alpha = 0;                      ///< its level
};

struct ConsistencyCheck {
  bool done = false;                  ///< false when there were too few configurations to split
  std::vector<PartitionTest> partitions;
  std::vector<ParameterDisagreement> disagreements;  ///< significant ones, most significant first
  std::size_t comparisons = 0;        ///< pairwise comparisons tested (the Bonferroni count)
  std::vector<ImplausibleParameter> implausible;  ///< outside the range, and the data exclude the range
  /// Outside the range by the linearised interval, but the refit inside the range fits as well
  /// (range_refit not rejected): reported, not counted against the model.
  std::vector<ImplausibleParameter> outside_range_compatible;
  RangeRefit range_refit;
  double min_p = 1;                   ///< smallest adjusted p of all comparisons
  bool consistent() const { return disagreements.empty() && implausible.empty(); }
};

/// Whether a group's estimate of a parameter is precise enough to compare: its SE is finite
/// and at most half of max(|value|, the parameter's typical scale) (an undetermined
/// parameter, one moving along a flat valley of the MAE, says nothing about agreement).
bool comparable(double value, double se, double scale);

/// Pairwise two-sided tests of every parameter that both groups of a pair determine
/// (comparable()), within each partition: z = (a - b) / sqrt(se_a^2 + se_b^2) against
/// Student's t with the Welch-Satterthwaite degrees of freedom
/// (se_a^2 + se_b^2)^2 / (se_a^4 / dof_a + se_b^4 / dof_b) (a few trials say little about
/// their own scatter), the p-values Bonferroni-adjusted over all comparisons of all
/// partitions; those below alpha are disagreements. Fills partitions, disagreements, comparisons, min_p and sets done.
void test_agreement(ConsistencyCheck& check, std::vector<PartitionTest> partitions,
                    const std::vector<std::string>& names, const std::vector<double>& scale, double alpha);

/// The physiological range of a passive parameter [its SI unit]: wider than any value the
/// journal's Table 3 reports for its four subjects or the synthetic truths use, narrower than
/// the fit's bounds (which the journal chose as "extreme values"). Names as PassiveParams.
/// Returns false for an unknown name.
bool physiological_range(const std::string& name, double& low, double& high);

/// The parameters (with their 95 % interval) whose interval lies wholly outside their
/// physiological range. Parameters without a known range are not judged.
std::vector<ImplausibleParameter> implausible_parameters(const std::vector<std::string>& names,
                                                         const std::vector<std::string>& units,
                                                         const std::vector<double>& value,
                                                         const std::vector<double>& ci_low,
                                                         const std::vector<double>& ci_high);

}  // namespace armfit
