// Reading a whole input file as text, with one distinct message per reason it cannot be read.
#pragma once

#include <filesystem>
#include <string>

namespace armfit {

/// The file's bytes. Throws InputError(file, 0, "", reason) for "file not found", "is a
/// directory, not a file", "is not a regular file" and "cannot read: <OS reason>". An empty
/// file is returned as ""; the callers say what empty means for them.
std::string read_text_file(const std::filesystem::path& file);

}  // namespace armfit
