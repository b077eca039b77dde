#include "pipeline/results_folder_name.hpp"

namespace armfit {

std::string results_folder_name(std::string_view name) {
  constexpr std::size_t max_bytes = 100;  // well below NAME_MAX (255) with room for suffixes
  std::string out;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      ch == '-' || ch == '_' || ch == '.' || ch == '+' || c >= 0x80;
    if (keep) {
      out.push_back(ch);
    } else if (out.empty() || out.back() != '_') {
      out.push_back('_');
    }
  }
  // No "." or "..", no hidden folder, no option-like "-x": leading dots and dashes go, and
  // with them the '_' of what was replaced at either end ("../../x" gives "x").
  const std::size_t first = out.find_first_not_of("._-");
  if (first == std::string::npos) return "subject";
  out.erase(0, first);
  out.erase(out.find_last_not_of('_') + 1);
  if (out.size() > max_bytes) {
    std::size_t cut = max_bytes;
    // Back to the start of a UTF-8 character (never inside a multi-byte sequence).
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;
    out.resize(cut);
  }
  return out.empty() ? "subject" : out;
}

}  // namespace armfit
