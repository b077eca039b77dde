// The one exception type for bad input files, so that every caller (CLI, tests) can report
// where the problem is in the same compiler-like form.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace armfit {

/// Bad input. what() reads "FILE:LINE: FIELD: REASON" (LINE 1-based; the ":LINE" part
/// omitted when unknown, i.e. line <= 0; the "FIELD: " part omitted when field is empty).
/// FIELD is the dotted key path, e.g. "arm.d22".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, std::string reason)
      : std::runtime_error(compose(file, line, field, reason)),
        file_(std::move(file)),
        line_(line > 0 ? line : 0),
        field_(std::move(field)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  /// 1-based line, 0 when unknown.
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  // Header-only without fmt: installed headers must not need the engine's private deps.
  static std::string compose(const std::string& file, int line, const std::string& field,
                             const std::string& reason) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!field.empty()) s += field + ": ";
    return s + reason;
  }

  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

}  // namespace armfit
