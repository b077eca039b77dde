// Reading YAML input files: one path for every file a user writes (subject files,
// parameters files, truth files of the synthetic generator), so that a fix to how a file is
// read (text checks, a document that begins with ',') holds for all of them.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace armfit {

/// The single YAML document of `bytes` (a file's contents; `name` names it in messages),
/// which must be a map. Throws InputError (file, line, reason): "file is empty", the text
/// checks of checked_utf8_text (binary, UTF-16, invalid UTF-8), "invalid YAML: ..." with
/// yaml-cpp's message and line, "unexpected ','" for a document that begins with a comma
/// (on which yaml-cpp 0.7's LoadAll never ends), "more than one YAML document", "file is
/// empty (only comments)", "expected a map of keys at the top level, got ...".
YAML::Node parse_yaml_map(std::string_view bytes, const std::string& name);

/// The same for a file (read_text_file: one message per reason it cannot be read).
YAML::Node read_yaml_map_file(const std::filesystem::path& file);

/// 1-based line of a node, 0 when unknown.
int line_of(const YAML::Node& n);

/// A scalar as it may appear in a one-line message: quoted, control characters escaped,
/// long text cut.
std::string quote_text(std::string_view s);

/// What a node holds, for "expected X, got Y": "no value", "a list", "a map" or the quoted
/// scalar.
std::string describe(const YAML::Node& n);

}  // namespace armfit
