// The journal's two-muscle model (Yu & Wilson, eqs. 3-7; armfit/model.hpp, muscle.hpp) as a
// reduction of the nine-muscle model (Wojnicz & Wittbrodt, Part II): the flexors lumped into
// one flexor, the extensors into one extensor, matched by their static rotational stiffness
// and damping over the range of motion. docs/nine-muscle-reduction.md gives the results.
//
// Lumping. Muscle i's chain (Fig. 3B) at rest carries K_s,i u0 for an elongation u0
// (series_stiffness), and at low frequency its tension is K_s,i u0 + B_s,i u0' + O(s^2) with
// B_s,i = K_s,i^2 sum_j L_j / K_j^2 (the series of Kelvin-Voigt elements: compliance
// sum_j 1/(K_j + s L_j) = sum_j (1/K_j - s L_j/K_j^2) + O(s^2)). With u0 = l_i(alpha) - l0_i
// and u0' = -r_i alpha', the group's moment about the hinge has the rotational stiffness and
// damping
//   k_rot,g(alpha) = sum_{i in g} K_s,i r_i(alpha)^2,   b_rot,g(alpha) = sum_{i in g} B_s,i r_i(alpha)^2
// (at the natural length; away from it the moment arm's slope adds a term proportional to the
// force, which both models share in form). The journal's biceps gives k_m1 (dl_1/dtheta)^2 and
// b_m1 (dl_1/dtheta)^2 (eqs. 3-5), its triceps k_m2 d21^2 and b_m2 d21^2 (eqs. 6-7).
//
// Groups: a muscle is a flexor when its moment arm integrated over the lumping range is
// positive. ECRL (extensor at 5-15 deg flexion) and BRA (5-7 deg) change sign only below the
// journal's range (alpha >= pi - theta_lim1 = 30 deg for P1), so they are flexors over it;
// their short extensor stretch would, in any case, add stiffness (r^2 >= 0) to whichever group
// they are counted in.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "armfit/model.hpp"
#include "armfit/nine_muscle/model.hpp"
#include "armfit/parameters.hpp"
#include "armfit/subject.hpp"
#include "muscle_data.hpp"
#include "muscle_set.hpp"
#include "simulator.hpp"
#include "../recordings/averaging.hpp"
#include "../simulate/simulator.hpp"

namespace armfit::nine_muscle {

enum class Group : int { flexor = 0, extensor = 1 };

/// The lumping range: alpha in [lo, hi] [rad] on `points` equally spaced angles (>= 2).
struct LumpingRange {
  double alpha_lo = M_PI / 6;       ///< [rad], >= 0
  double alpha_hi = 13 * M_PI / 18; ///< [rad], > alpha_lo
  int points = 101;
};

/// The journal's range of motion of a subject in flexion: [pi - theta_lim1, pi - theta_lim2]
/// (P1: 30-130 deg), where the free falls move.
LumpingRange journal_range(const JointLimits<double>& limits);

/// Each muscle's group by the sign of the integral of r_i over the range (see the file).
std::vector<Group> muscle_groups(const NineMuscleModel& m, const LumpingRange& range);

/// Low-frequency damping of a chain, B_s = K_s^2 sum_j L_j / K_j^2 [N s/m] (see the file).
double series_damping(const ChainParams& c);

/// k_rot,g(alpha) = sum_{i in g} K_s,i r_i(alpha)^2 [N m/rad].
double lumped_stiffness(const NineMuscleModel& m, const std::vector<Group>& groups, Group g, double alpha);
/// b_rot,g(alpha) = sum_{i in g} B_s,i r_i(alpha)^2 [N m s/rad].
double lumped_damping(const NineMuscleModel& m, const std::vector<Group>& groups, Group g, double alpha);

/// The journal's muscle's squared moment arm (dl_i/dtheta)^2 at theta = pi - alpha [m^2/rad^2]
/// (eq. 5 for the biceps, eq. 7 for the triceps); times k_mi or b_mi it is the two-muscle
/// rotational stiffness or damping.
double two_muscle_arm_squared(const ArmGeometry<double>& arm, Group g, double alpha);

/// The flexion angle alpha = pi - theta [rad] at which the journal's muscle has its natural
/// bulk length (x_i(theta) = x_i0, eq. 3), found by bisection over theta in [0, pi]; the
/// nearer end when x_i0 is out of reach (then `reached` is false).
struct NaturalAngle {
  double alpha = 0;
  bool reached = true;
};
NaturalAngle natural_length_alpha(const ArmGeometry<double>& arm, Group g);

/// Nine -> two: k_m and b_m of each group by least squares over the range,
///   k_m,g = sum_a k_rot,g(a) A_g(a) / sum_a A_g(a)^2,  A_g = two_muscle_arm_squared,
/// likewise b_m,g; b_arm copied; k_lim = e K_lig / w_lig (the inverse of nine_from_two's
/// ligament mapping) and b_lim = e b_lig (the ligaments' damper, ligament.hpp, as the spring).
struct TwoFromNine {
  PassiveParams<double> params{};
  double rel_rms_k[2] = {0, 0};  ///< RMS of (k_rot - k_m A) over RMS of k_rot, per group
  double rel_rms_b[2] = {0, 0};
};
TwoFromNine two_from_nine(const NineMuscleModel& m, const std::vector<Group>& groups, const ArmGeometry<double>& arm,
                          const LumpingRange& range, const PassiveParams<double>& base);

/// Two -> nine: one kappa per group (all its muscles share it), chosen so that nine -> two
/// gives k_m,g back: the kappa whose lumped curve has the least-squares projection k_m,g onto
/// A_g, i.e. sum_a k_rot,g(a; kappa) A_g(a) = k_m,g sum_a A_g(a)^2 (bisection on log kappa in
/// [1e-9, 1e4]; k_rot increases with kappa, slightly sub-linearly through the tendon). Then
/// one eta per group by the same condition on the damping (affine in eta: closed form,
/// clipped at 0); b_arm copied. The ligament: the journal's limit spring gives k_lim d at a
/// depth d beyond the limit, the exponential ligament K_lig exp(d / w_lig); both the moment
/// and its slope agree at d = w_lig = ligament_depth when K_lig = k_lim w_lig / e; the limit
/// damper b_lim becomes the ligaments' damper with the same match at that depth, b_lig = b_lim / e
/// (the journal's damper acts only moving deeper into the zone, the ligaments' both ways). So two -> nine -> two is the identity (for b_m >= what eta = 0 gives).
/// This differs from fitting kappa to the curve k_m A_g by least squares by the factor
/// cos^2 of the angle between the curves' shapes (reported as rel_rms).
struct NineFromTwo {
  NinePassiveParams params{};
  double kappa[2] = {0, 0}, eta[2] = {0, 0};  ///< per group
  /// RMS of (k_rot,g - k_m,g A_g) over RMS of k_m,g A_g: how far the lumped curve's shape
  /// is from the journal muscle's; the same for the damping.
  double rel_rms_k[2] = {0, 0}, rel_rms_b[2] = {0, 0};
  std::vector<Group> groups;  ///< per muscle
};
NineFromTwo nine_from_two(const MuscleData& d, const Subject& s, const PassiveParams<double>& two,
                          const LumpingRange& range, const NinePassiveParams& base = {},
                          double ligament_depth = 2.0 * M_PI / 180);

/// The start of a free fall at rest at alpha0 with each muscle's reference length at its
/// group's natural-length angle (the two-muscle model's natural lengths, not the paper's
/// relaxed start): l0_i = l_i(alpha_nat[g_i]); a muscle stretched at alpha0 (l_i > l0_i) has
/// its chain at rest under the stretch (chain_at_rest) and is taut; a shorter one is slack
/// with its chain unloaded; one exactly at l0_i is decided as in relaxed_start.
Start natural_length_start(const NineMuscleModel& m, const std::vector<Group>& groups, const double alpha_nat[2],
                           double alpha0);

struct ReductionOptions {
  double window_s = 2;             ///< compared window after the release [s], > 0
  SimulationOptions nine{};        ///< the nine-muscle simulations
  SolverOptions two{};             ///< the two-muscle simulations
  NinePassiveParams base{};        ///< unmapped values of the nine-muscle model
  double ligament_depth = 4.0 * M_PI / 180;  ///< nine_from_two's depth d = w_lig [rad], > 0
  std::optional<LumpingRange> range;  ///< default: journal_range(subject limits)
  /// compare_reduction from a subject file without given parameters: fit the two-muscle
  /// model first (the pipeline's fit, as armfit_cli fit does) rather than take fit.earlier_fit.
  bool fit_two_muscle = true;
  unsigned threads = 2;            ///< of that fit, >= 1
};

/// One configuration of the comparison. MAEs [rad] over the samples where the recording has a
/// value (journal eq. 19 with equal weights).
struct ReductionRow {
  Experiment experiment = Experiment::flexion_horizontal;
  double load_kg = 0;
  std::size_t n_trials = 0;
  double theta0 = 0;            ///< measured mean rest angle: both models' start [rad]
  double mae_two = 0;           ///< two-muscle model vs recording
  double mae_nine = 0;          ///< nine-muscle (natural-length start) vs recording
  double mae_nine_two = 0;      ///< nine-muscle vs two-muscle
  double mae_nine_relaxed = 0;  ///< nine-muscle with the paper's relaxed start vs recording
  /// nine-muscle vs two-muscle with the joint limits off in both (K_lig = b_lig = 0; k_lim = b_lim =
  /// 0): the muscle lumping's own error, without the limit terms the two model differently
  double mae_lumping = 0;
  std::string failure;          ///< a failed simulation's message (its MAEs NaN)
  std::vector<double> t, measured, two, nine, nine_relaxed, two_nolimits, nine_nolimits;  ///< theta [rad]
};

struct ReductionComparison {
  std::string subject, params_source;
  PassiveParams<double> two{};   ///< the two-muscle parameters compared
  NineFromTwo nine;              ///< their nine-muscle image
  TwoFromNine round_trip;        ///< nine -> two of that image (should give `two` back)
  std::vector<std::string> muscles;
  NaturalAngle alpha_nat[2];     ///< the journal muscles' natural-length angles (flexor, extensor)
  LumpingRange range;
  std::vector<ReductionRow> rows;
  double mean_mae_two = 0, mean_mae_nine = 0, mean_mae_nine_two = 0, mean_mae_nine_relaxed = 0,
         mean_mae_lumping = 0;  ///< eq. 20

  std::string to_markdown() const;
  std::string to_json() const;  ///< with the trajectories
};

/// The nine-muscle passive free falls with the parameters mapped from `two` (nine_from_two),
/// started at rest at each configuration's measured theta0 with the two-muscle model's
/// natural lengths (natural_length_start), against the two-muscle model's simulations
/// (simulate/simulator.hpp) and the averaged recordings, for every average given (cut to
/// the window). Throws std::invalid_argument for bad options.
ReductionComparison compare_reduction(const MuscleData& d, const Subject& s,
                                      const std::vector<ConfigurationAverage>& averages,
                                      const PassiveParams<double>& two, const std::string& params_source,
                                      const ReductionOptions& options = {});

/// The same from a subject file: its recordings through the pipeline's recordings stage
/// (pipeline.hpp recordings_from_files) and, unless `two` is given, the two-muscle
/// parameters of the pipeline's fit (options.fit_two_muscle: the subject's fit section, its
/// seeds, both stages; fit/fit_procedure.hpp) or else its fit.earlier_fit (for data/P1.yaml:
/// Table 3). Throws InputError as the pipeline does.
ReductionComparison compare_reduction(const MuscleData& d, const std::filesystem::path& subject_file,
                                      const std::optional<PassiveParams<double>>& two = {},
                                      const ReductionOptions& options = {});

}  // namespace armfit::nine_muscle
