// Fuzz target: the parameters-file loader (io/subject_file.hpp, load_params), and the
// bit-exact round trip of what it accepts through format_params_yaml. An InputError is the
// expected outcome of bad input; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_input_file.hpp"
#include "io/input_error.hpp"
#include "io/subject_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armfit_fuzz::InputFile file;
  armfit::PassiveParams<double> p{};
  try {
    p = armfit::load_params(file.write(data, size));
  } catch (const armfit::InputError&) {
    return 0;
  }
  // Accepted: writing it back and reading that must give the same numbers bit for bit.
  const std::string text = armfit::format_params_yaml(p, "fuzz", "round trip");
  const armfit::PassiveParams<double> q =
      armfit::load_params(file.write(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  if (p.as_array() != q.as_array()) std::abort();
  return 0;
}
