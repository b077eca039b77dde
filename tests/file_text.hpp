// Test helper: a whole file read into, or written from, a string (binary, unchanged bytes).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace armfit_test {

inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

}  // namespace armfit_test
