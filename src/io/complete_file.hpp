// Is a written file complete? Checked on every file of a results folder before it replaces
// the earlier one: a full disk can leave a file short without any call reporting an error
// (gnuplot, for one, exits 0 after a truncated PNG).
#pragma once

#include <filesystem>
#include <string>

namespace armfit {

/// Why `file` is not a complete file of its kind, or "" when it is. PNG: the 8-byte
/// signature at the start and the IEND chunk at the end; JSON: parses as a whole; CSV, YAML,
/// Markdown and OpenSim STO: not empty and ending in a newline; any other file: not empty. Not a
/// regular file, or unreadable: a reason too.
std::string incomplete_reason(const std::filesystem::path& file);

/// The same check for a PNG image whatever its name (a temporary such as .fit.png.PID.png.tmp).
std::string png_incomplete_reason(const std::filesystem::path& file);

}  // namespace armfit
