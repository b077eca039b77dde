#include "io/text_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <utility>
#include <cstdio>
#include <system_error>

#include <fmt/format.h>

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

namespace {

/// Length of the UTF-8 sequence starting at s[i] (2..4), or 0 when it is not valid UTF-8
/// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence(const unsigned char* s, std::size_t n, std::size_t i) {
  const unsigned char c = s[i];
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > n) return 0;
  if (s[i + 1] < lo || s[i + 1] > hi) return 0;
  for (std::size_t k = 2; k < len; ++k) {
    if (s[i + k] < 0x80 || s[i + k] > 0xBF) return 0;
  }
  return len;
}

/// 1-based line and column of byte `at` of `text` (LF, CRLF or CR line ends), for messages.
std::pair<int, std::size_t> position(std::string_view text, std::size_t at) {
  int line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
      ++line;
      start = i + 1;
    }
  }
  return {line, at - start + 1};
}

}  // namespace

std::string_view checked_utf8_text(std::string_view text, const std::string& file) {
  // UTF-32 before UTF-16: the UTF-32LE mark begins with the UTF-16LE one.
  static constexpr struct {
    std::string_view bom, name, bytes;
  } other_encodings[] = {{std::string_view("\xFF\xFE\0\0", 4), "UTF-32", "FF FE 00 00"},
                         {std::string_view("\0\0\xFE\xFF", 4), "UTF-32", "00 00 FE FF"},
                         {"\xFF\xFE", "UTF-16", "FF FE"},
                         {"\xFE\xFF", "UTF-16", "FE FF"}};
  for (const auto& e : other_encodings) {
    if (text.substr(0, e.bom.size()) == e.bom) {
      throw InputError(file, 1, "",
                       fmt::format("{} text (byte order mark {}); save the file as UTF-8", e.name, e.bytes));
    }
  }
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  // The first byte that is not UTF-8; reported only when no control byte is found, so that
  // a binary file is called that rather than "invalid UTF-8".
  std::size_t bad_at = n;
  constexpr std::uint64_t ones = 0x0101010101010101u, highs = 0x8080808080808080u;
  for (std::size_t i = 0; i < n;) {
    // Fast path: 8 bytes of printable ASCII (no byte < 0x20, >= 0x7f).
    if (i + 8 <= n) {
      std::uint64_t w;
      std::memcpy(&w, s + i, 8);
      const std::uint64_t del = w ^ (0x7f * ones);
      if ((((w - 0x20 * ones) | (del - ones) | w) & highs) == 0) {
        i += 8;
        continue;
      }
    }
    const unsigned char c = s[i];
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
        const auto [line, column] = position(text, i);
        throw InputError(file, line, "", fmt::format("not a text file (byte 0x{:02x} in column {})", c, column));
      }
      ++i;
      continue;
    }
    const std::size_t len = utf8_sequence(s, n, i);
    if (len == 0) {
      if (bad_at == n) bad_at = i;
      ++i;
    } else {
      i += len;
    }
  }
  if (bad_at != n) {
    const auto [line, column] = position(text, bad_at);
    throw InputError(file, line, "",
                     fmt::format("invalid UTF-8 (byte 0x{:02x} in column {}); save the file as UTF-8",
                                 static_cast<unsigned>(s[bad_at]), column));
  }
  return text;
}

}  // namespace armfit
