// Which column of a recording holds which marker of the journal's Table 1.
#pragma once

#include <map>
#include <string>

namespace armfit {

/// Canonical marker name (ShoTop, ShoFro, ShoRea, ElbOut, ElbIn, WriA, WriB, Hand, TrigA,
/// TrigB) -> the name used in the recording files (without subject prefix). A canonical name
/// not in the map is looked up under its own name. Set in the subject file's `markers:`.
struct MarkerNameMap {
  std::map<std::string, std::string> file_name_of;

  // By value: the argument may be a temporary.
  std::string in_file(const std::string& canonical) const {
    const auto it = file_name_of.find(canonical);
    return it == file_name_of.end() ? canonical : it->second;
  }
};

}  // namespace armfit
