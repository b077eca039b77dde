#include "pipeline/stepper_from_files.hpp"

#include "io/subject_file.hpp"
#include "pipeline/pipeline.hpp"

namespace armfit {

std::unique_ptr<Stepper> stepper_from_files(const std::filesystem::path& subject_file,
                                            const std::filesystem::path& params_file, double upper_arm_angle,
                                            StepperOptions options) {
  const SubjectInput input = read_subject_input(subject_file);
  const ModelParams model = load_model_params(params_file);
  options.effects = model.effects;
  return std::make_unique<Stepper>(input.loaded.subject, model.passive, upper_arm_angle, std::move(options));
}

}  // namespace armfit
