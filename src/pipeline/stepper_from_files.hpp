// A stepper (simulate/stepper.hpp) built from the files a user has: the subject file and a
// parameters file, either a fit's params.yaml (the journal's model) or a diagnosis's
// params.final.yaml (the refitted passive parameters with the accepted terms, which then act
// in the stepped plant too).
#pragma once

#include <filesystem>
#include <memory>

#include "../simulate/stepper.hpp"

namespace armfit {

/// The arm of the subject in `subject_file` (its fit.muscle_torque_sign applied, as the fit
/// reads it) with the model in `params_file` (load_model_params: passive parameters and any
/// candidate terms; the file's terms replace options.effects), the upper arm at
/// `upper_arm_angle` [rad] to the vertical. Throws InputError naming file, line and key for
/// bad files, std::invalid_argument (Stepper) for terms that read the delayed state.
std::unique_ptr<Stepper> stepper_from_files(const std::filesystem::path& subject_file,
                                            const std::filesystem::path& params_file, double upper_arm_angle,
                                            StepperOptions options = {});

}  // namespace armfit
