// Reading a whole input file as text, with one distinct message per reason it cannot be read,
// and the check that it is UTF-8 text (shared by the YAML and CSV readers).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace armfit {

/// Largest input file read by default [bytes]: subject, parameters and truth files (YAML).
inline constexpr std::uintmax_t max_yaml_file_bytes = std::uintmax_t{16} << 20;  // 16 MiB

/// Largest recording read [bytes]: a Vicon export of a 60 s trial at 1000 Hz with 40 markers
/// is about 150 MB; anything larger is not one trial's recording.
inline constexpr std::uintmax_t max_recording_file_bytes = std::uintmax_t{256} << 20;  // 256 MiB

/// The file's bytes, at most `max_bytes` of them. The file is opened without blocking
/// (O_NONBLOCK, so a FIFO without a writer cannot hang the run) and its type checked on the
/// open descriptor before a byte is read. Throws InputError(file, 0, "", reason) for "file
/// not found", "is a directory, not a file", "is not a regular file (a FIFO)" (likewise a
/// character device such as /dev/zero, a block device, a socket), "cannot read: <OS reason>"
/// and "file too large: more than 16 MiB (the limit for WHAT)" when the file has, or grows
/// to, more than `max_bytes` bytes (`what` names the kind of file for that message). An
/// empty file is returned as ""; the callers say what empty means for them.
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes = max_yaml_file_bytes,
                           const char* what = "a YAML input file");

/// `text` without a leading UTF-8 byte order mark, after checking that it is UTF-8 text.
/// Throws InputError(file, line, "", reason): a UTF-16 or UTF-32 byte order mark gives
/// "UTF-16 text (byte order mark FF FE); save the file as UTF-8" (line 1); any NUL or control
/// byte other than tab, CR and LF "not a text file (byte 0x00 in column C)"; a byte sequence
/// that is not UTF-8 (RFC 3629: no overlong forms, surrogates or code points above U+10FFFF)
/// "invalid UTF-8 (byte 0xf6 in column C); save the file as UTF-8". A control byte is
/// reported before an invalid sequence anywhere, so a binary file is called that. Lines are
/// counted at LF, CRLF and a lone CR; columns in bytes from 1. Empty text is returned as is.
std::string_view checked_utf8_text(std::string_view text, const std::string& file);

}  // namespace armfit
