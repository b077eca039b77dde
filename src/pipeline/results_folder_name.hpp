// The default results folder results/<subject>/: the subject's name is text from an input
// file, so it becomes exactly one harmless path component, never a path of its own.
#pragma once

#include <string>
#include <string_view>

namespace armfit {

/// A folder name for the subject `name`: one path component that cannot leave results/.
/// Letters, digits, '-', '_', '.', '+' and non-ASCII UTF-8 characters are kept; every other
/// byte (separators '/' and '\', spaces, control bytes, quotes, backticks, '$', ';', ...)
/// becomes '_', a run of them one '_'; leading '.', '-' and '_' and trailing '_' are dropped (no
/// "..", no hidden folder: "../../x" gives "x"); the result is cut to at most 100 bytes at a
/// character boundary. A name with nothing left gives "subject". Equal to `name` for names
/// like P1, S-03 or Müller.
std::string results_folder_name(std::string_view name);

}  // namespace armfit
