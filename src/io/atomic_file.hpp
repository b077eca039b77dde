// Crash-safe replacement of a file's contents (results and parameters files are rewritten
// while a long fit runs; an interrupted run must not leave a truncated file behind).
#pragma once

#include <filesystem>
#include <string_view>

namespace armfit {

/// Writes contents to a temporary file in the same directory, flushes, fsyncs and renames it
/// over `file`, so a crash leaves either the old file or the new one, never a partial one.
/// An existing file's permission bits are kept; a new file gets 0666 minus the umask.
/// Throws std::runtime_error naming the file and the OS reason (strerror) on failure; removes
/// the temporary on failure. The temporary is `.NAME.tmp.PID.N` beside `file`; after a
/// successful write, such temporaries of `file` left by a process that no longer runs (a
/// writer killed by SIGKILL) are removed.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace armfit
