// Fuzz target: the subject-file loader (io/subject_file.hpp, load_subject), the whole of it:
// YAML parsing, every section's checks, the recordings list, the fit section. An InputError
// is the expected outcome of bad input; anything else (a crash, a sanitizer report, another
// exception escaping) is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armfit_fuzz::InputFile file;
  try {
    const armfit::LoadedSubject s = armfit::load_subject(file.write(data, size));
    (void)s;
  } catch (const armfit::InputError&) {
  }
  return 0;
}
