#include "io/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <utility>
#include <cstdio>
#include <system_error>

#include <fmt/format.h>

#include "io/input_error.hpp"

namespace armfit {

namespace {

/// "a FIFO", "a character device", ... for the "not a regular file" message.
const char* file_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string size_text(std::uintmax_t bytes) {
  constexpr std::uintmax_t mib = std::uintmax_t{1} << 20;
  return bytes % mib == 0 ? fmt::format("{} MiB", bytes / mib) : fmt::format("{} bytes", bytes);
}

/// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes, const char* what) {
  const std::string name = file.string();
  const auto os_error = [&](int err) {
    if (err == ENOENT || err == ENOTDIR) return InputError(name, 0, "", "file not found");
    if (err == EISDIR) return InputError(name, 0, "", "is a directory, not a file");
    return InputError(name, 0, "", "cannot read: " + std::generic_category().message(err));
  };
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. The type is
  // checked on the open descriptor (fstat), so the file checked is the file read.
  Descriptor d{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (d.fd < 0) throw os_error(errno);
  struct stat st {};
  if (::fstat(d.fd, &st) != 0) throw os_error(errno);
  if (S_ISDIR(st.st_mode)) throw InputError(name, 0, "", "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    throw InputError(name, 0, "", fmt::format("is not a regular file ({})", file_kind(st.st_mode)));
  const auto too_large = [&] {
    return InputError(name, 0, "",
                      fmt::format("file too large: more than {} (the limit for {})", size_text(max_bytes), what));
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_large();
  // Back to blocking reads (a regular file never blocks long, but O_NONBLOCK may give EAGAIN
  // on some file systems).
  if (const int flags = ::fcntl(d.fd, F_GETFL); flags >= 0) ::fcntl(d.fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  // Bounded even when the size was 0 or the file grows while read (/proc, a log being
  // written): at most max_bytes + 1 bytes are ever read.
  while (true) {
    const std::uintmax_t room = max_bytes + 1 - text.size();
    const ssize_t n = ::read(d.fd, buf, static_cast<std::size_t>(std::min<std::uintmax_t>(sizeof buf, room)));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw os_error(errno);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) throw too_large();
  }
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
