// The nine-muscle parameters file: what `armfit_cli fit --model nine-muscle` writes as
// params.yaml and `armfit_cli simulate --model nine-muscle --params` reads.
//
//   model: nine-muscle
//   subject: P1
//   fitted: "fitted: ...; fixed at the data file's defaults: ..."   (text, not read)
//   groups: {log_kappa_flexors: 0.1, log_kappa_extensors: -0.3, log_eta: 1.2, b_arm: 0.04, K_lig: 0.6}
//   b_arm: 0.04      # N m s/rad
//   K_lig: 0.6       # N m
//   w_lig: 0.0872665 # rad
//   muscles:
//     TRIlong: {kappa: 0.0074, eta: 0.00066, group: extensor}
//     ...
//
// Numbers are written with the shortest text that reads back bit-exactly.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "muscle_data.hpp"
#include "muscle_set.hpp"
#include "nine_fit.hpp"

namespace armfit::nine_muscle {

/// The file's text for the per-muscle parameters p (one kappa and eta per muscle of `data`),
/// the group values g and the fitted/fixed statement; `note` goes into the header comment.
std::string format_nine_params_yaml(const NinePassiveParams& p, const GroupParams& g, const MuscleData& data,
                                    const std::vector<bool>& flexor, const std::string& subject,
                                    const std::string& statement, const std::string& note);

/// Reads such a file for `data`: `model` must be nine-muscle; b_arm >= 0, K_lig >= 0,
/// w_lig > 0; `muscles` must name exactly the data's muscles, each with kappa > 0 and
/// eta >= 0 (`groups` and `fitted` are not read: the per-muscle values are the parameters).
/// Throws InputError naming file, line and key.
NinePassiveParams load_nine_params(const std::filesystem::path& file, const MuscleData& data);

}  // namespace armfit::nine_muscle
