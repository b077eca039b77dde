#include "io/complete_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <system_error>

namespace armfit {

namespace {

// PNG: signature, and the last chunk IEND (length 0, type, CRC) as the file's last 12 bytes.
constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr unsigned char png_iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

bool bytes_at(std::ifstream& in, std::streamoff offset, const unsigned char* expected, std::size_t n) {
  char buf[16];
  in.seekg(offset);
  if (!in.read(buf, static_cast<std::streamsize>(n))) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (static_cast<unsigned char>(buf[i]) != expected[i]) return false;
  return true;
}

}  // namespace

namespace {

std::string check(const std::filesystem::path& file, bool png) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (ec || !fs::is_regular_file(st)) return "not a regular file";
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) return "cannot read its size: " + ec.message();
  if (size == 0) return "empty";
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot be opened for reading";
  const std::string ext = file.extension().string();
  if (png || ext == ".png") {
    if (size < sizeof png_signature + sizeof png_iend || !bytes_at(in, 0, png_signature, sizeof png_signature))
      return fmt::format("not a PNG image ({} bytes)", size);
    if (!bytes_at(in, static_cast<std::streamoff>(size - sizeof png_iend), png_iend, sizeof png_iend))
      return fmt::format("PNG image cut short: no IEND chunk at its end ({} bytes)", size);
    return "";
  }
  if (ext == ".json") {
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!nlohmann::json::accept(text)) return fmt::format("not complete JSON ({} bytes)", size);
    return "";
  }
  if (ext == ".csv" || ext == ".yaml" || ext == ".md" || ext == ".sto") {
    const unsigned char newline = '\n';
    if (!bytes_at(in, static_cast<std::streamoff>(size - 1), &newline, 1))
      return fmt::format("cut short: does not end in a newline ({} bytes)", size);
  }
  return "";
}

}  // namespace

std::string incomplete_reason(const std::filesystem::path& file) { return check(file, false); }

std::string png_incomplete_reason(const std::filesystem::path& file) { return check(file, true); }

}  // namespace armfit
