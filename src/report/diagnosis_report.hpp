// What the diagnosis (diagnose/diagnosis.hpp) writes into the results folder: the
// `diagnosis` object of result.json and the plain report diagnosis.md. The figures are in
// report/diagnosis_figures.hpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../diagnose/diagnosis.hpp"

namespace armfit {

/// The `diagnosis` object of result.json: verdict, mismatches, effects (the accepted terms,
/// with parameters, confidence intervals and the evidence), unexplained (with the sparse
/// description of the moment deviation), rounds (the candidates tried), configurations (the
/// residual statistics before and after), summary, seconds, interrupted. Angles in rad (the
/// mismatches' angle range also in degrees), MAEs in rad. Every non-finite number, and every
/// -1 "not computed" sentinel of EffectEvidence, is written as null.
nlohmann::json diagnosis_json(const Diagnosis& d);

/// diagnosis.md: the verdict and summary sentences, the mismatches as a table, the accepted
/// terms with their evidence, the candidates of each round, and each unexplained mismatch
/// with its sparse description as a formula ("dM(t) ~ -0.031 sign(theta') + ..."). Markdown,
/// ending in a newline.
std::string format_diagnosis_text(const Diagnosis& d, const std::string& subject);

/// The summary in plain sentences, for the console, result.json and diagnosis.md: what was
/// located, each accepted term with its values and evidence, what remains unexplained, the
/// configurations not judged, an interruption. Empty for a Diagnosis without configurations.
std::vector<std::string> diagnosis_summary(const Diagnosis& d);

/// Why a candidate was accepted or not, from its outcome and numbers ("improvement not
/// significant (F = 1.20, p = 0.31 >= 0.017)"); empty for one not refitted or not decided.
std::string candidate_reason(const CandidateResult& c);

/// "exp 2, 1 kg" (the name of a configuration in the reports and figures).
std::string configuration_label(Experiment e, double load_kg);

/// The sparse description as a formula: "dM(t) ~ -0.031 sign(theta') + 0.004 theta'^3
/// (explains 62 %)"; "dM(t): no term of the library describes it" when empty.
std::string sparse_formula(const UnexplainedMismatch& u);

}  // namespace armfit
