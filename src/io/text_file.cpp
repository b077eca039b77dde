#include "io/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <system_error>

#include "io/input_error.hpp"

namespace armfit {

std::string read_text_file(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const std::string name = file.string();
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (st.type() == fs::file_type::not_found) throw InputError(name, 0, "", "file not found");
  if (st.type() == fs::file_type::directory) throw InputError(name, 0, "", "is a directory, not a file");
  if (!ec && st.type() != fs::file_type::regular) throw InputError(name, 0, "", "is not a regular file");
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) throw InputError(name, 0, "", "cannot read: " + std::generic_category().message(errno));
  std::string text;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw InputError(name, 0, "", "cannot read: " + std::generic_category().message(err));
  return text;
}

}  // namespace armfit
