// Fuzz target: gnuplot_quote (report/gnuplot.hpp) on any byte string. The quoted text is read
// back by a model of gnuplot 5.4's lexer for string expressions, written from its manual
// ("Strings", "Substitution"), not from gnuplot_quote: single-quoted pieces without escapes,
// double-quoted pieces with octal escapes, joined by '.', in parentheses when there are
// several. A finding is a result that does not read back to the input (NUL as U+FFFD), or
// that gives gnuplot's substitutions a foothold: a newline or other control byte (a command
// ends there), a backtick or '@' outside single quotes, a double-quoted piece holding more
// than octal escapes (where gnuplot would substitute or mis-track quotes), a single quote
// inside a single-quoted piece. Real gnuplot reads the same strings back in
// tests/test_gnuplot_quote.cpp.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "report/gnuplot.hpp"

namespace {

[[noreturn]] void finding() { std::abort(); }

/// One quoted piece starting at q[i] (a quote); appends its value to `out`, returns the
/// index after its closing quote.
std::size_t read_piece(std::string_view q, std::size_t i, std::string& out) {
  const char quote = q[i++];
  if (quote == '\'') {
    const std::size_t end = q.find('\'', i);
    if (end == std::string_view::npos) finding();
    out += q.substr(i, end - i);
    return end + 1;
  }
  if (quote != '"') finding();
  for (;;) {
    if (i >= q.size()) finding();
    if (q[i] == '"') return i + 1;
    // Only \ooo (three octal digits) between double quotes.
    if (q[i] != '\\' || i + 3 >= q.size()) finding();
    int v = 0;
    for (std::size_t k = 1; k <= 3; ++k) {
      const char d = q[i + k];
      if (d < '0' || d > '7') finding();
      v = v * 8 + (d - '0');
    }
    if (v == 0 || v > 255) finding();
    out.push_back(static_cast<char>(v));
    i += 4;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string q = armfit::gnuplot_quote(input);
  for (const char ch : q) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) finding();
  }
  std::string_view body = q;
  const bool grouped = !body.empty() && body.front() == '(';
  if (grouped) {
    if (body.back() != ')') finding();
    body = body.substr(1, body.size() - 2);
  }
  std::string value;
  std::size_t i = 0, pieces = 0;
  while (i < body.size()) {
    if (pieces > 0) {
      if (body[i] != '.') finding();
      ++i;
    }
    if (i >= body.size()) finding();
    i = read_piece(body, i, value);
    ++pieces;
  }
  if (pieces == 0 || grouped != (pieces > 1)) finding();
  std::string expected;
  for (const char ch : input) {
    if (ch == '\0')
      expected += "\xEF\xBF\xBD";
    else
      expected.push_back(ch);
  }
  if (value != expected) finding();
  return 0;
}
