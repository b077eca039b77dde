#include "report/diagnosis_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace armfit {

namespace {

using json = nlohmann::json;

constexpr double kDeg = 180.0 / M_PI;

json num(double v) { return std::isfinite(v) ? json(v) : json(); }

// A value of EffectEvidence where -1 means "not computed".
json sentinel(double v) { return v == -1.0 ? json() : num(v); }

json text_or_null(const std::string& s) { return s.empty() ? json() : json(s); }

json passive_json(const PassiveParams<double>& p) {
  json j = json::object();
  const auto v = p.as_array();
  for (std::size_t i = 0; i < v.size(); ++i) j[std::string(PassiveParams<>::names[i])] = num(v[i]);
  return j;
}

// The words for a mismatch window's facts (result.json's values and the reports' cells).
const char* words(MotionDirection d) {
  switch (d) {
    case MotionDirection::extending: return "extending";
    case MotionDirection::flexing: return "flexing";
    case MotionDirection::both: return "both";
  }
  return "unknown";
}

const char* words(LimitPosition z) {
  switch (z) {
    case LimitPosition::between_limits: return "between the limits";
    case LimitPosition::extension_limit: return "extension limit";
    case LimitPosition::flexion_limit: return "flexion limit";
    case LimitPosition::mixed_extension: return "mixed (partly in the extension limit)";
    case LimitPosition::mixed_flexion: return "mixed (partly in the flexion limit)";
  }
  return "unknown";
}

const char* words(TautMuscles t) {
  switch (t) {
    case TautMuscles::neither: return "neither";
    case TautMuscles::biceps: return "biceps";
    case TautMuscles::triceps: return "triceps";
    case TautMuscles::both: return "both";
  }
  return "unknown";
}

json mismatch_json(const Mismatch& m) {
  return {{"experiment", number(m.experiment)},
          {"load_kg", num(m.load_kg)},
          {"held_out", m.held_out},
          {"t_start", num(m.t_start)},
          {"t_end", num(m.t_end)},
          {"theta_min", num(m.theta_min)},
          {"theta_max", num(m.theta_max)},
          {"theta_min_deg", num(m.theta_min * kDeg)},
          {"theta_max_deg", num(m.theta_max * kDeg)},
          {"direction", words(m.direction)},
          {"zone", words(m.zone)},
          {"taut", words(m.taut)},
          {"size_rad", num(m.size_rad)},
          {"peak_rad", num(m.peak_rad)},
          {"size_noise", num(m.size_noise)},
          {"z", num(m.z)},
          {"p_value", num(m.p_value)},
          {"explained_by", text_or_null(m.explained_by)}};
}

// Why a per-experiment value has no estimate (EffectParameterEstimate::held).
constexpr const char* held_note = "not fitted: its experiment is not among the configurations fitted; held at 0";

json shapes_json(const std::vector<ShapeChoice>& shapes) {
  json out = json::array();
  for (const ShapeChoice& s : shapes) {
    json grid = json::array();
    for (double g : s.grid) grid.push_back(num(g));
    out.push_back({{"name", s.name}, {"unit", s.unit}, {"value", num(s.value)}, {"grid", grid}});
  }
  return out;
}

// "reflex_delay = 0.1 s, reflex_threshold = 0.15 m/s"
std::string shapes_text(const std::vector<ShapeChoice>& shapes) {
  std::string out;
  for (const ShapeChoice& s : shapes) out += fmt::format("{}{} = {:.4g} {}", out.empty() ? "" : ", ", s.name, s.value, s.unit);
  return out;
}

json effect_json(const AcceptedEffect& e) {
  json params = json::array();
  for (const EffectParameterEstimate& p : e.params) {
    json one = {{"name", p.name},
                {"unit", p.unit},
                {"value", num(p.value)},
                {"se", num(p.se)},
                {"ci95", json::array({num(p.ci_low), num(p.ci_high)})}};
    // One experiment's value of a per-experiment parameter, that experiment not fitted.
    if (p.held) one["held"] = held_note;
    params.push_back(one);
  }
  const EffectEvidence& v = e.evidence;
  return {{"name", e.name},
          {"physics", e.physics},
          {"parameters", params},
          {"shapes", shapes_json(e.shapes)},
          {"mae_before", num(e.mae_before)},
          {"mae_after", num(e.mae_after)},
          {"validation_mae_before", num(e.validation_mae_before)},
          {"validation_mae_after", num(e.validation_mae_after)},
          {"fitted_with_exp1", e.fitted_with_exp1},
          {"passive_after", passive_json(e.passive_after)},
          {"evidence",
           {{"screening_score", num(v.screening_score)},
            {"chi2_before", num(v.chi2_before)},
            {"chi2_after", num(v.chi2_after)},
            {"n_eff", num(v.n_eff)},
            {"added_parameters", v.added_parameters},
            {"f_statistic", num(v.f_statistic)},
            {"p_value", num(v.p_value)},
            {"alpha", num(v.alpha)},
            {"exp1_mae_before", sentinel(v.exp1_mae_before)},
            {"exp1_mae_after", sentinel(v.exp1_mae_after)},
            {"cv_folds", v.cv_folds},
            {"cv_folds_improved", v.cv_folds_improved},
            {"cv_mae_before", sentinel(v.cv_mae_before)},
            {"cv_mae_after", sentinel(v.cv_mae_after)}}}};
}

json candidate_json(const CandidateResult& c) {
  return {{"name", c.name},
          {"screening_score", num(c.screening_score)},
          {"refitted", c.refitted},
          {"mae", c.refitted ? num(c.mae) : json()},
          {"chi2", c.refitted ? num(c.chi2) : json()},
          {"f_statistic", c.refitted ? num(c.f_statistic) : json()},
          {"p_value", c.refitted ? num(c.p_value) : json()},
          {"validation_mae", c.refitted ? num(c.validation_mae) : json()},
          {"cv_mae", sentinel(c.cv_mae)},
          {"cv_mae_base", sentinel(c.cv_mae_base)},
          {"cv_folds", c.cv_folds},
          {"cv_folds_improved", c.cv_folds_improved},
          {"beyond_screen", c.beyond_screen},
          {"quick_refit", c.quick_refit},
          {"shapes", shapes_json(c.shapes)},
          {"shape_variants_screened", c.shape_variants_screened},
          {"shape_variants_refitted", c.shape_variants_refitted},
          {"cv_folds_other_shape", c.cv_folds_other_shape},
          {"accepted", c.accepted},
          {"reason", candidate_reason(c)}};
}

json consistency_json(const ConsistencyCheck& c) {
  json partitions = json::array();
  for (const PartitionTest& p : c.partitions) {
    json groups = json::array();
    for (const GroupEstimate& g : p.groups) {
      json values = json::array(), se = json::array();
      for (double v : g.value) values.push_back(num(v));
      for (double v : g.se) se.push_back(num(v));
      groups.push_back({{"label", g.label}, {"values", values}, {"se", se}, {"dof", num(g.dof)}});
    }
    partitions.push_back({{"partition", p.partition}, {"groups", groups}});
  }
  json disagreements = json::array();
  for (const ParameterDisagreement& g : c.disagreements)
    disagreements.push_back({{"parameter", g.parameter},
                             {"group_a", g.group_a},
                             {"value_a", num(g.value_a)},
                             {"se_a", num(g.se_a)},
                             {"group_b", g.group_b},
                             {"value_b", num(g.value_b)},
                             {"se_b", num(g.se_b)},
                             {"z", num(g.z)},
                             {"dof", num(g.dof)},
                             {"p_value", num(g.p_value)}});
  const auto outside_json = [&](const std::vector<ImplausibleParameter>& v) {
    json a = json::array();
    for (const ImplausibleParameter& p : v)
      a.push_back({{"parameter", p.parameter},
                   {"unit", p.unit},
                   {"value", num(p.value)},
                   {"ci95", json::array({num(p.ci_low), num(p.ci_high)})},
                   {"physiological_range", json::array({num(p.range_low), num(p.range_high)})}});
    return a;
  };
  json out = {{"done", c.done},
              {"consistent", c.consistent()},
              {"comparisons", c.comparisons},
              {"min_p", num(c.min_p)},
              {"disagreements", disagreements},
              {"implausible", outside_json(c.implausible)},
              {"outside_range_compatible", outside_json(c.outside_range_compatible)},
              {"partitions", partitions}};
  if (!c.range_refit.parameters.empty()) {
    const RangeRefit& r = c.range_refit;
    out["range_refit"] = {{"done", r.done},
                          {"parameters", r.parameters},
                          {"chi2_free", num(r.chi2_free)},
                          {"chi2_in_range", num(r.chi2_in_range)},
                          {"mae_free", num(r.mae_free)},
                          {"mae_in_range", num(r.mae_in_range)},
                          {"n_eff", num(r.n_eff)},
                          {"f_statistic", num(r.F)},
                          {"p_value", num(r.p_value)},
                          {"alpha", num(r.alpha)}};
  }
  return out;
}

const ConfigurationResidual* find_configuration(const std::vector<ConfigurationResidual>& v,
                                                Experiment e, double load_kg) {
  for (const ConfigurationResidual& r : v)
    if (r.experiment == e && r.load_kg == load_kg) return &r;
  return nullptr;
}

// --- text -----------------------------------------------------------------------------------

// A table cell: no line breaks, '|' escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '\n' || ch == '\r') {
      out.push_back(' ');
      continue;
    }
    if (ch == '|') out.push_back('\\');
    out.push_back(ch);
  }
  return out.empty() ? "-" : out;
}

// Three significant figures; whole numbers from 1000 up to a million without an exponent.
std::string g3(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (std::fabs(v) >= 1000 && std::fabs(v) < 1e6) return fmt::format("{:.0f}", v);
  return fmt::format("{:.3g}", v);
}

std::string fixed(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

std::string mrad(double rad) { return std::isfinite(rad) ? fmt::format("{:.2f}", rad * 1e3) : "n/a"; }

std::string p_text(double p) {
  if (!std::isfinite(p)) return "n/a";
  if (p != 0.0 && p < 1e-3) return fmt::format("{:.1e}", p);
  return fmt::format("{:.3g}", p);
}

std::string percent(double fraction) {
  return std::isfinite(fraction) ? fmt::format("{:.0f} %", fraction * 100.0) : "n/a";
}

std::string mae_change(double before, double after) {
  return fmt::format("{} -> {} mrad", mrad(before), mrad(after));
}

std::string where_text(const Mismatch& m) {
  return fmt::format("{}{}, {}-{} s, {}-{} deg, {}, {}", configuration_label(m.experiment, m.load_kg),
                     m.held_out ? " (held out)" : "", fixed(m.t_start, 2), fixed(m.t_end, 2),
                     fixed(m.theta_min * kDeg, 1), fixed(m.theta_max * kDeg, 1), words(m.direction), words(m.zone));
}

std::string consistency_table(const ConsistencyCheck& c, const std::string& when) {
  if (!c.done) return fmt::format("{}: not tested (too few configurations to split).\n\n", when);
  std::string out = fmt::format("{}: {} pairwise comparisons of parameters that both groups determine; ", when,
                                c.comparisons);
  if (c.disagreements.empty())
    out += fmt::format("none differs significantly (smallest corrected p = {}).\n", p_text(c.min_p));
  else
    out += fmt::format("{} differ{}:\n\n| parameter | group | value +- SE | group | value +- SE | z | p |\n"
                       "|---|---|---|---|---|---|---|\n",
                       c.disagreements.size(), c.disagreements.size() == 1 ? "s" : "");
  for (const ParameterDisagreement& g : c.disagreements)
    out += fmt::format("| {} | {} | {} +- {} | {} | {} +- {} | {} | {} |\n", cell(g.parameter), cell(g.group_a),
                       g3(g.value_a), g3(g.se_a), cell(g.group_b), g3(g.value_b), g3(g.se_b), fixed(g.z, 1),
                       p_text(g.p_value));
  out += "\n";
  for (const ImplausibleParameter& p : c.implausible)
    out += fmt::format("- {} = {} {} (95 % interval {} to {}) lies outside its physiological range {}-{}.\n",
                       cell(p.parameter), g3(p.value), cell(p.unit), g3(p.ci_low), g3(p.ci_high), g3(p.range_low),
                       g3(p.range_high));
  for (const ImplausibleParameter& p : c.outside_range_compatible)
    out += fmt::format("- {} = {} {} (linearised 95 % interval {} to {}) lies outside its physiological range {}-{}, "
                       "but the data do not exclude the range (below).\n",
                       cell(p.parameter), g3(p.value), cell(p.unit), g3(p.ci_low), g3(p.ci_high), g3(p.range_low),
                       g3(p.range_high));
  if (const RangeRefit& r = c.range_refit; !r.parameters.empty()) {
    std::string names;
    for (const std::string& n : r.parameters) names += (names.empty() ? "" : ", ") + cell(n);
    out += r.done ? fmt::format("- Refitted with {} held inside {}: MAE {} -> {} rad, F = {}, p = {} (level {}): {}.\n",
                                names, r.parameters.size() == 1 ? "its range" : "their ranges", g3(r.mae_free),
                                g3(r.mae_in_range), g3(r.F), p_text(r.p_value), g3(r.alpha),
                                r.p_value < r.alpha ? "the data exclude physiological values"
                                                    : "not significantly worse, so the values outside are not evidence")
                  : fmt::format("- The refit with {} held inside the range could not be tested (interrupted or too "
                                "few samples).\n",
                                names);
  }
  if (!c.implausible.empty() || !c.range_refit.parameters.empty()) out += "\n";
  return out;
}

std::string consistency_section(const Diagnosis& d) {
  std::string out =
      "A model that leaves physics out can follow each configuration by bending its parameters: fitted to "
      "each load and each experiment alone, a right model's parameters agree within their errors.\n\n";
  out += consistency_table(d.consistency_before, "With the fitted model");
  if (!d.effects.empty()) out += consistency_table(d.consistency_after, "With the accepted terms");
  return out;
}

/// Configurations without a noise estimate (fewer than two trials): not judged.
std::size_t unjudged_configurations(const Diagnosis& d) {
  std::size_t n = 0;
  for (const ConfigurationResidual& r : d.residuals_before) n += !(r.n_trials >= 2 && r.n_eff > 0);
  return n;
}

std::string verdict_sentence(const Diagnosis& d) {
  switch (d.verdict) {
    case Verdict::none:
      if (!d.mismatches.empty()) return "no term of the catalogue improves the fit significantly";
      if (const std::size_t n = unjudged_configurations(d); n > 0)
        return fmt::format("the fitted model agrees with the recordings within the trials' scatter where it "
                           "could be judged; {} configuration{} with fewer than two trials could not be",
                           n, n == 1 ? "" : "s");
      return "the fitted model agrees with the recordings within the trials' scatter";
    case Verdict::cannot_judge:
      return "no configuration has two or more trials, so there is no noise estimate and the diagnosis "
             "cannot judge the fit";
    case Verdict::explained:
      return "the mismatches are explained by the accepted terms of the catalogue";
    case Verdict::unexplained:
      return d.unexplained.empty()
                 ? "the parameters disagree between loads or experiments (or are implausible), and no term "
                   "of the catalogue removes that"
                 : "a mismatch remains that no term of the catalogue explains";
  }
  return "";
}

// --- sentences of the summary (console and reports) ---------------------------------------

std::string config_name(Experiment e, double load) {
  return fmt::format("experiment {} at {:g} kg", number(e), load);
}

double deg(double rad) { return rad * 180 / M_PI; }

std::string describe_mismatch(const Mismatch& m) {
  return fmt::format(
      "{}{} disagrees from {:.2f} to {:.2f} s after release ({:.0f}-{:.0f} deg, {}, {}, {} taut): "
      "{:.1f} mrad on average, {:.1f} times the noise (p = {:.1e})",
      config_name(m.experiment, m.load_kg), m.held_out ? " (held out)" : "", m.t_start, m.t_end,
      deg(m.theta_min), deg(m.theta_max), words(m.direction), words(m.zone), words(m.taut), 1e3 * m.size_rad,
      m.size_noise, m.p_value);
}

/// "k_m1 differs between 0 kg (850 +- 40) and 2 kg (420 +- 30) N/m, ..." and "k_m2 = 900 N/m
/// (95 % CI 850 to 950) lies outside its physiological range 0-500".
std::string consistency_text(const ConsistencyCheck& c) {
  std::vector<std::string> parts;
  const std::size_t shown = std::min<std::size_t>(c.disagreements.size(), 3);
  for (std::size_t i = 0; i < shown; ++i) {
    const ParameterDisagreement& g = c.disagreements[i];
    parts.push_back(fmt::format("{} differs between {} ({:.3g} +- {:.2g}) and {} ({:.3g} +- {:.2g}; z = {:.1f}, "
                                "p = {:.1e} over {} comparisons)",
                                g.parameter, g.group_a, g.value_a, g.se_a, g.group_b, g.value_b, g.se_b, g.z,
                                g.p_value, c.comparisons));
  }
  if (c.disagreements.size() > shown) parts.push_back(fmt::format("{} more differences", c.disagreements.size() - shown));
  for (const ImplausibleParameter& p : c.implausible)
    parts.push_back(fmt::format("{} = {:.3g} {} (95 % CI {:.3g} to {:.3g}) lies outside its physiological range "
                                "{:g}-{:g}",
                                p.parameter, p.value, p.unit, p.ci_low, p.ci_high, p.range_low, p.range_high));
  if (!c.implausible.empty() && c.range_refit.done)
    parts.back() += fmt::format(" (held inside, the fit loses significantly: MAE {:.3g} -> {:.3g} rad, p = {:.1e})",
                                c.range_refit.mae_free, c.range_refit.mae_in_range, c.range_refit.p_value);
  std::string out = c.disagreements.empty() ? "" : "the parameters fitted to each load and experiment alone disagree: ";
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
}

/// The configurations without a noise estimate: "experiment 2 at 0 kg, experiment 3 at 1 kg (held out)".
std::string unjudged_list(const std::vector<ConfigurationResidual>& residuals) {
  std::string s;
  for (const ConfigurationResidual& r : residuals)
    if (!has_noise_estimate(r))
      s += (s.empty() ? "" : ", ") + config_name(r.experiment, r.load_kg) + (r.held_out ? " (held out)" : "");
  return s;
}

}  // namespace

std::string configuration_label(Experiment e, double load_kg) {
  return fmt::format("exp {}, {:g} kg", number(e), load_kg);
}

std::string sparse_formula(const UnexplainedMismatch& u) {
  if (u.description.empty()) return "dM(t): no term of the library describes it";
  std::string f = "dM(t) ~";
  for (std::size_t i = 0; i < u.description.size(); ++i) {
    const SparseTerm& t = u.description[i];
    const double c = t.coefficient;
    if (i == 0)
      f += fmt::format(" {} {}", g3(c), t.term);
    else
      f += fmt::format(" {} {} {}", std::signbit(c) ? '-' : '+', g3(std::fabs(c)), t.term);
  }
  return f + fmt::format(" (explains {})", percent(u.explained_fraction));
}

std::vector<std::string> diagnosis_summary(const Diagnosis& d) {
  std::vector<std::string> s;
  if (d.verdict == Verdict::cannot_judge) {
    s.push_back(fmt::format(
        "Cannot judge: no configuration has two or more usable trials ({}), so there is no trial-to-trial "
        "noise to test the residuals against; record at least two trials per configuration.",
        unjudged_list(d.residuals_before)));
    return s;
  }
  if (d.residuals_before.empty()) return s;  // not a diagnosis run: nothing to say
  if (d.held_out_absorbed)
    s.push_back(
        "Fitted together with the held-out configurations, the journal's model follows all of them: "
        "the held-out mismatch came from poorly determined parameters, not from missing physics.");
  const std::size_t unjudged = static_cast<std::size_t>(
      std::count_if(d.residuals_before.begin(), d.residuals_before.end(),
                    [](const ConfigurationResidual& r) { return !has_noise_estimate(r); }));
  if (d.mismatches.empty() && d.consistency_before.consistent()) {
    double worst = 1;
    for (const auto& r : d.residuals_before) worst = std::min(worst, r.p_value);
    const std::size_t judged = d.residuals_before.size() - unjudged;
    s.push_back(fmt::format(
        "No missing physics found: the residuals of {} are consistent with the "
        "trial-to-trial noise (smallest chi-square p = {:.2g}, before correction for {} tests).",
        unjudged == 0 ? fmt::format("all {} configurations", judged)
                         : fmt::format("the {} judged configuration{}", judged, judged == 1 ? "" : "s"),
        worst, judged));
  } else if (d.mismatches.empty()) {
    s.push_back(fmt::format(
        "Every configuration is followed within the trials' scatter, but {}: the model absorbs physics it "
        "leaves out.",
        consistency_text(d.consistency_before)));
  } else {
    const std::size_t shown = std::min<std::size_t>(d.mismatches.size(), 4);
    for (std::size_t i = 0; i < shown; ++i) s.push_back(describe_mismatch(d.mismatches[i]) + ".");
    if (d.mismatches.size() > shown)
      s.push_back(fmt::format("... and {} more mismatch windows (result.json, diagnosis.md).", d.mismatches.size() - shown));
  }
  if (const ConsistencyCheck& c = d.consistency_before; !c.outside_range_compatible.empty()) {
    std::string names;
    for (const ImplausibleParameter& p : c.outside_range_compatible)
      names += fmt::format("{}{} = {:.3g} {} (range {:g}-{:g})", names.empty() ? "" : ", ", p.parameter, p.value,
                           p.unit, p.range_low, p.range_high);
    s.push_back(fmt::format(
        "Outside the physiological range but not excluded from it: {}; refitted inside the range the fit is not "
        "significantly worse (MAE {:.4f} -> {:.4f} rad, F-test p = {:.2g}), so these values are poorly determined, "
        "not evidence of missing physics.",
        names, c.range_refit.mae_free, c.range_refit.mae_in_range, c.range_refit.p_value));
  }
  for (const AcceptedEffect& a : d.effects) {
    std::string values;
    for (const auto& p : a.params)
      values += p.held ? fmt::format("{}{} held at 0 (its experiment not fitted)", values.empty() ? "" : ", ", p.name)
                       : fmt::format("{}{} = {:.4g} (95 % CI {:.4g} to {:.4g}) {}", values.empty() ? "" : ", ",
                                     p.name, p.value, p.ci_low, p.ci_high, p.unit);
    s.push_back(fmt::format("Missing physics: {}. Added {} with {}{}{}.", a.physics, a.name, values,
                            a.shapes.empty() ? "" : "; shape chosen from its grid: " + shapes_text(a.shapes),
                            a.fitted_with_exp1 ? ", fitted on all three experiments" : ""));
    s.push_back(fmt::format(
        "MAE on the fitted configurations {:.4f} -> {:.4f} rad; on unseen data {:.4f} -> {:.4f} rad "
        "(F = {:.1f}, p = {:.2g}).",
        a.mae_before, a.mae_after, a.validation_mae_before, a.validation_mae_after, a.evidence.f_statistic,
        a.evidence.p_value));
  }
  for (std::size_t i = 0; i < d.unexplained.size(); ++i) {
    const UnexplainedMismatch& u = d.unexplained[i];
    if (i == 3) {
      s.push_back(fmt::format("... and {} more unexplained windows (result.json, diagnosis.md).", d.unexplained.size() - 3));
      break;
    }
    std::string formula;
    for (const SparseTerm& t : u.description)
      formula += fmt::format("{}{:+.3g} {}", formula.empty() ? "" : " ", t.coefficient, t.term);
    s.push_back(fmt::format(
        "Unexplained: {} remains and no catalogue term explains it{}.", describe_mismatch(u.where),
        formula.empty() ? ""
                        : fmt::format("; over all configurations dM(t) ~ {} (explains {:.0f} % of its variance)", formula,
                                      100 * u.explained_fraction)));
  }
  if (unjudged > 0)
    s.push_back(fmt::format("Not judged: {} (fewer than two usable trials, so no noise estimate).", unjudged_list(d.residuals_before)));
  if (!d.consistency_after.consistent() && d.unexplained.empty()) {
    std::string formula;
    for (const SparseTerm& t : d.description)
      formula += fmt::format("{}{:+.3g} {}", formula.empty() ? "" : " ", t.coefficient, t.term);
    s.push_back(fmt::format("Unexplained: {}{}; no catalogue term removes it{}.",
                            d.effects.empty() ? "" : "with the accepted terms, ", consistency_text(d.consistency_after),
                            formula.empty() ? ""
                                            : fmt::format(" (over all configurations dM(t) ~ {}, {:.0f} % of its variance)",
                                                          formula, 100 * d.description_explained_fraction)));
  }
  if (d.interrupted) s.push_back("The diagnosis was interrupted; what it reached is reported.");
  return s;
}

std::string candidate_reason(const CandidateResult& c) {
  switch (c.outcome) {
    case CandidateOutcome::not_refitted:
    case CandidateOutcome::significant: return "";
    case CandidateOutcome::too_few_samples: return "too few effective samples to test";
    case CandidateOutcome::not_significant:
      return fmt::format("improvement not significant (F = {:.2f}, p = {:.2g} >= {:.2g})", c.f_statistic, c.p_value,
                         c.alpha);
    case CandidateOutcome::not_cross_validated:
      return fmt::format("significant (p = {:.2g}) but not cross-validated: a simulation failed", c.p_value);
    case CandidateOutcome::cv_not_improved:
      return fmt::format("significant (p = {:.2g}) but does not improve the cross-validated prediction "
                         "({:.4f} -> {:.4f} rad, better in {} of {} configurations left out)",
                         c.p_value, c.cv_mae_base, c.cv_mae, c.cv_folds_improved, c.cv_folds);
    case CandidateOutcome::accepted:
      return fmt::format("significant (F = {:.1f}, p = {:.2g} < {:.2g}) and improves the cross-validated "
                         "prediction ({:.4f} -> {:.4f} rad, better in {} of {} configurations left out)",
                         c.f_statistic, c.p_value, c.alpha, c.cv_mae_base, c.cv_mae, c.cv_folds_improved,
                         c.cv_folds);
  }
  return "";
}

json diagnosis_json(const Diagnosis& d) {
  json j;
  j["verdict"] = to_string(d.verdict);
  json mismatches = json::array();
  for (const Mismatch& m : d.mismatches) mismatches.push_back(mismatch_json(m));
  j["mismatches"] = mismatches;

  json effects = json::array();
  for (const AcceptedEffect& e : d.effects) effects.push_back(effect_json(e));
  j["effects"] = effects;

  json unexplained = json::array();
  for (const UnexplainedMismatch& u : d.unexplained) {
    json terms = json::array();
    for (const SparseTerm& t : u.description)
      terms.push_back({{"term", t.term}, {"coefficient", num(t.coefficient)}, {"share", num(t.share)}});
    unexplained.push_back({{"where", mismatch_json(u.where)},
                           {"description", terms},
                           {"explained_fraction", num(u.explained_fraction)}});
  }
  j["unexplained"] = unexplained;
  json description = json::array();
  for (const SparseTerm& t : d.description)
    description.push_back({{"term", t.term}, {"coefficient", num(t.coefficient)}, {"share", num(t.share)}});
  j["description"] = description;
  j["base_refit"] = d.base_refitted ? json{{"passive", passive_json(d.passive_base)}} : json();
  j["consistency_before"] = consistency_json(d.consistency_before);
  j["consistency_after"] = consistency_json(d.consistency_after);

  json rounds = json::array();
  for (const DiagnosisRound& r : d.rounds) {
    json candidates = json::array();
    for (const CandidateResult& c : r.candidates) candidates.push_back(candidate_json(c));
    rounds.push_back({{"mismatches", r.mismatches.size()}, {"candidates", candidates}});
  }
  j["rounds"] = rounds;

  json configurations = json::array();
  for (const ConfigurationResidual& b : d.residuals_before) {
    const ConfigurationResidual* a = find_configuration(d.residuals_after, b.experiment, b.load_kg);
    configurations.push_back({{"experiment", number(b.experiment)},
                              {"load_kg", num(b.load_kg)},
                              {"held_out", b.held_out},
                              {"n_trials", b.n_trials},
                              {"tau_int", num(b.tau_int)},
                              {"n_eff", num(b.n_eff)},
                              {"chi2_before", num(b.chi2)},
                              // Not tested without a noise estimate: unknown, not 1.
                              {"p_value_before", b.n_eff > 0 ? num(b.p_value) : json()},
                              {"mae_before", num(b.mae)},
                              {"chi2_after", a ? num(a->chi2) : json()},
                              {"p_value_after", a && a->n_eff > 0 ? num(a->p_value) : json()},
                              {"mae_after", a ? num(a->mae) : json()}});
  }
  j["configurations"] = configurations;
  j["summary"] = diagnosis_summary(d);
  j["seconds"] = num(d.seconds);
  j["interrupted"] = d.interrupted;
  return j;
}

std::string format_diagnosis_text(const Diagnosis& d, const std::string& subject) {
  fmt::memory_buffer out;
  auto put = [&out](const std::string& s) { fmt::format_to(std::back_inserter(out), "{}", s); };

  put(fmt::format("# {}: diagnosis of the model mismatch\n\n", subject));
  // No wall time here: the report is byte-identical between runs (result.json has it).
  put(fmt::format("**Verdict: {}** - {}.{}\n\n", to_string(d.verdict), verdict_sentence(d),
                  d.interrupted ? " The diagnosis was INTERRUPTED: what follows is what it reached." : ""));

  if (const std::vector<std::string> summary = diagnosis_summary(d); !summary.empty()) {
    put("## Summary\n\n");
    for (const std::string& s : summary) put("- " + s + "\n");
    put("\n");
  }

  put("## Where the simulation and the recordings disagree\n\n");
  if (d.verdict == Verdict::cannot_judge) {
    put("Not located: with a single trial per configuration there is no trial-to-trial scatter to "
        "compare the residuals with.\n\n");
  } else if (d.mismatches.empty()) {
    put(unjudged_configurations(d) > 0
            ? "No window of systematic disagreement in the configurations with two or more trials; the "
              "others have no noise estimate and were not tested.\n\n"
            : "No window of systematic disagreement: in every configuration the residuals are "
              "within the trials' scatter.\n\n");
  } else {
    put(d.base_refitted ? "Windows located with the fitted model refitted to the trials' own rest angles (each trial "
                          "is simulated from its own, as the residuals are), before any added term. "
                        : "Windows located with the fitted model, before any added term. ");
    put("Size: mean |measured - "
        "simulated| over the window, in mrad and in units of the noise of the trials' mean; peak: "
        "the largest signed residual (measured - simulated); p: two-sided, corrected for the "
        "number of windows tested.\n\n");
    put("| configuration | window [s] | angle [deg] | direction | zone | taut | size [mrad] | "
        "size [noise] | peak [mrad] | z | p | explained by |\n");
    put("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Mismatch& m : d.mismatches)
      put(fmt::format("| {}{} | {}-{} | {}-{} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      configuration_label(m.experiment, m.load_kg), m.held_out ? " (held out)" : "",
                      fixed(m.t_start, 2), fixed(m.t_end, 2), fixed(m.theta_min * kDeg, 1),
                      fixed(m.theta_max * kDeg, 1), cell(words(m.direction)), cell(words(m.zone)), cell(words(m.taut)),
                      mrad(m.size_rad), fixed(m.size_noise, 1), mrad(m.peak_rad), fixed(m.z, 1),
                      p_text(m.p_value), m.explained_by.empty() ? "not explained" : cell(m.explained_by)));
    put("\n");
  }

  if (!d.residuals_before.empty()) {
    put("## Residuals per configuration\n\n");
    put("chi2 / n_eff near 1 means the residual is as large as the trials' scatter predicts.\n\n");
    const bool after = !d.effects.empty() && !d.residuals_after.empty();
    if (after)
      put("| configuration | trials | n_eff | chi2/n_eff before | p before | MAE before [mrad] | "
          "chi2/n_eff after | MAE after [mrad] |\n|---|---|---|---|---|---|---|---|\n");
    else
      put("| configuration | trials | n_eff | chi2/n_eff | p | MAE [mrad] |\n|---|---|---|---|---|---|\n");
    for (const ConfigurationResidual& b : d.residuals_before) {
      const ConfigurationResidual* a = find_configuration(d.residuals_after, b.experiment, b.load_kg);
      const auto ratio = [](const ConfigurationResidual& r) {
        return r.n_eff > 0 ? g3(r.chi2 / r.n_eff) : std::string("n/a");
      };
      put(fmt::format("| {}{} | {} | {} | {} | {} | {} |", configuration_label(b.experiment, b.load_kg),
                      b.held_out ? " (held out)" : "", b.n_trials, fixed(b.n_eff, 0), ratio(b),
                      b.n_eff > 0 ? p_text(b.p_value) : std::string("n/a"), mrad(b.mae)));
      put(after ? fmt::format(" {} | {} |\n", a ? ratio(*a) : "-", a ? mrad(a->mae) : "-") : "\n");
    }
    put("\n");
  }

  put("## Do the parameters agree?\n\n");
  put(consistency_section(d));

  put("## Accepted terms\n\n");
  if (d.effects.empty()) put("None.\n\n");
  for (std::size_t i = 0; i < d.effects.size(); ++i) {
    const AcceptedEffect& e = d.effects[i];
    const EffectEvidence& v = e.evidence;
    put(fmt::format("### {}. {}: {}\n\n", i + 1, e.name, e.physics));
    if (!e.params.empty()) {
      put("| parameter | value | +- SE | 95 % interval |\n|---|---|---|---|\n");
      for (const EffectParameterEstimate& p : e.params)
        put(p.held ? fmt::format("| {} [{}] | 0 | - | {} |\n", cell(p.name), cell(p.unit), held_note)
                   : fmt::format("| {} [{}] | {} | {} | [{}, {}] |\n", cell(p.name), cell(p.unit), g3(p.value),
                                 g3(p.se), g3(p.ci_low), g3(p.ci_high)));
      put("\n");
    }
    if (!e.shapes.empty()) {
      put("| shape | chosen | grid profiled over |\n|---|---|---|\n");
      for (const ShapeChoice& sc : e.shapes) {
        std::string grid;
        for (double g : sc.grid) grid += (grid.empty() ? "" : ", ") + g3(g);
        put(fmt::format("| {} [{}] | {} | {} |\n", cell(sc.name), cell(sc.unit), g3(sc.value), grid));
      }
      put("\n");
    }
    put(fmt::format("- MAE on the fitted configurations: {}\n", mae_change(e.mae_before, e.mae_after)));
    put(fmt::format("- cross-validation, each of {} configurations predicted from a fit without it: mean MAE {} "
                    "(better in {} of {})\n",
                    v.cv_folds, mae_change(v.cv_mae_before, v.cv_mae_after), v.cv_folds_improved, v.cv_folds));
    if (v.exp1_mae_before != -1.0 || v.exp1_mae_after != -1.0)
      put(fmt::format("- experiment 1, held out: MAE {}\n", mae_change(v.exp1_mae_before, v.exp1_mae_after)));
    put(fmt::format("- evidence: screening score {}; chi2 {} -> {} over {} effective samples; "
                    "F = {} for {} added parameter{}, p = {} (alpha {} after the correction for the "
                    "candidates tried)\n",
                    g3(v.screening_score), g3(v.chi2_before), g3(v.chi2_after), fixed(v.n_eff, 0),
                    g3(v.f_statistic), v.added_parameters, v.added_parameters == 1 ? "" : "s",
                    p_text(v.p_value), g3(v.alpha)));
    if (e.fitted_with_exp1) put("- experiment 1 joined the fit to determine this term\n");
    std::string passive;
    const auto pv = e.passive_after.as_array();
    for (std::size_t k = 0; k < pv.size(); ++k)
      passive += fmt::format("{}{} = {}", k ? ", " : "", PassiveParams<>::names[k], g3(pv[k]));
    put("- passive parameters refitted with it: " + passive + "\n\n");
  }

  if (!d.rounds.empty()) {
    put("## Candidates tried\n\n");
    put("Screening: the fraction of the moment deviation dM(t) that the term's signature explains. "
        "MAE (fitted configurations) and validation MAE (held-out experiment) in mrad, after refitting "
        "with the term; cross-validation: mean MAE of each configuration predicted from a fit without it, "
        "without -> with the term (significant candidates only).\n\n");
    for (std::size_t i = 0; i < d.rounds.size(); ++i) {
      const DiagnosisRound& r = d.rounds[i];
      put(fmt::format("Round {} ({} mismatch{}):\n\n", i + 1, r.mismatches.size(),
                      r.mismatches.size() == 1 ? "" : "es"));
      if (r.candidates.empty()) {
        put("No candidate.\n\n");
        continue;
      }
      put("| candidate | screening | MAE | F | p | validation MAE | cross-validation | accepted | reason |\n");
      put("|---|---|---|---|---|---|---|---|---|\n");
      for (const CandidateResult& c : r.candidates)
        put(fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", cell(c.name),
                        g3(c.screening_score), c.refitted ? mrad(c.mae) : "-",
                        c.refitted ? g3(c.f_statistic) : "-", c.refitted ? p_text(c.p_value) : "-",
                        c.refitted ? mrad(c.validation_mae) : "-",
                        c.cv_folds > 0 ? mae_change(c.cv_mae_base, c.cv_mae) : "-", c.accepted ? "yes" : "no",
                        cell(candidate_reason(c) + (c.beyond_screen ? " (refitted beyond the screen)" : "") +
                             (c.quick_refit ? " (short refit only)" : ""))));
      put("\n");
    }
  }

  if (d.unexplained.empty() && !d.description.empty()) {
    UnexplainedMismatch u;
    u.description = d.description;
    u.explained_fraction = d.description_explained_fraction;
    put("## What the catalogue does not explain\n\n");
    put("The parameters disagree (above) and no catalogue term removes it. A sparse fit of the moment "
        "deviation dM(t) [N m] over a generic library of terms, over all configurations:\n\n");
    put(fmt::format("      {}\n\n", sparse_formula(u)));
  }
  if (!d.unexplained.empty()) {
    put("## What the catalogue does not explain\n\n");
    put("A sparse fit of the moment deviation dM(t) [N m] over a generic library of terms, over "
        "all configurations (missing physics acts everywhere; one configuration alone has too few "
        "effective samples), for each remaining mismatch:\n\n");
    for (const UnexplainedMismatch& u : d.unexplained) {
      put(fmt::format("- {} (size {} mrad, {} noise, p {}):\n\n      {}\n\n", where_text(u.where),
                      mrad(u.where.size_rad), fixed(u.where.size_noise, 1), p_text(u.where.p_value),
                      sparse_formula(u)));
      if (!u.description.empty()) {
        std::string shares;
        for (const SparseTerm& t : u.description)
          shares += fmt::format("{}{} {}", shares.empty() ? "" : ", ", t.term, percent(t.share));
        put("  Share of each term: " + shares + ".\n\n");
      }
    }
  }
  return fmt::to_string(out);
}

}  // namespace armfit
