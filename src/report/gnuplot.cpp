#include "report/gnuplot.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace armfit {

std::string gnuplot_datablock(const std::string& name, const std::vector<std::vector<double>>& columns) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "${} << EOD\n", name);
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = r < columns[c].size() ? columns[c][r] : std::nan("");
      if (c) out.push_back(' ');
      if (std::isfinite(v))
        fmt::format_to(std::back_inserter(out), "{:.9g}", v);
      else
        fmt::format_to(std::back_inserter(out), "NaN");
    }
    out.push_back('\n');
  }
  fmt::format_to(std::back_inserter(out), "EOD\n");
  return fmt::to_string(out);
}

std::string gnuplot_quote(std::string_view text) {
  // gnuplot substitutes `command` and @macro in the command line and processes escapes in
  // double quotes; inside single quotes it does none of that. A control byte cannot stand
  // there as is (a newline ends the command), so it goes into a double-quoted piece as an
  // octal escape, and so does the single quote itself: gnuplot 5.4 mis-reads the doubled ''
  // it documents after the opening quote or another '', and a raw ' in double quotes makes
  // its macro scanner expand @name in the single-quoted piece after it. Double-quoted pieces
  // hold nothing but octal escapes. The pieces are joined by gnuplot's concatenation '.'.
  std::vector<std::string> pieces;
  char open = 0;  // the quote of the piece being written, 0 before the first
  const auto piece = [&](char quote) {
    if (open == quote) return;
    if (open) pieces.back().push_back(open);
    pieces.emplace_back(1, quote);
    open = quote;
  };
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == 0) {  // a gnuplot string ends at NUL: U+FFFD stands for it
      piece('\'');
      pieces.back() += "\xEF\xBF\xBD";
    } else if (c < 0x20 || c == 0x7f || ch == '\'') {
      piece('"');
      pieces.back() += fmt::format("\\{:03o}", c);
    } else {
      piece('\'');
      pieces.back().push_back(ch);
    }
  }
  if (open) pieces.back().push_back(open);
  if (pieces.empty()) return "''";
  if (pieces.size() == 1) return pieces.front();
  return fmt::format("({})", fmt::join(pieces, "."));
}

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

void render_png(const std::string& script, const std::filesystem::path& png, int width, int height) {
  namespace fs = std::filesystem;
  const fs::path dir = png.has_parent_path() ? png.parent_path() : fs::path(".");
  const std::string stem = fmt::format(".{}.{}", png.filename().string(), ::getpid());
  const fs::path tmp_png = dir / (stem + ".png.tmp");
  const fs::path script_file = dir / (stem + ".gp.tmp");
  const fs::path log_file = dir / (stem + ".log.tmp");
  auto cleanup = [&] {
    std::error_code ec;
    fs::remove(tmp_png, ec);
    fs::remove(script_file, ec);
    fs::remove(log_file, ec);
  };
  {
    std::ofstream out(script_file);
    out << fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,11'\n", width, height)
        << "set output " << gnuplot_quote(tmp_png.string()) << "\n"
        << script << "\nunset output\n";
    if (!out) {
      cleanup();
      throw std::runtime_error("cannot write a gnuplot script in " + dir.string());
    }
  }
  // Run gnuplot without a shell (posix_spawn: safe in a multi-threaded process), its
  // stderr captured in a log file, its stdout discarded.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string script_arg = script_file.string();
  char* const argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(script_arg.c_str()), nullptr};
  pid_t pid = 0;
  const int spawn_error = ::posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    cleanup();
    throw std::runtime_error(fmt::format("cannot run gnuplot ({}); install the Debian package "
                                         "gnuplot-nox", std::strerror(spawn_error)));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) break;
  }
  const std::string log = read_all(log_file);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(tmp_png) &&
                  fs::file_size(tmp_png) > 0;
  if (!ok) {
    cleanup();
    throw std::runtime_error(fmt::format("gnuplot failed for {}: {}", png.string(),
                                         log.empty() ? "no message" : log));
  }
  std::error_code ec;
  fs::rename(tmp_png, png, ec);
  if (ec) {
    cleanup();
    throw std::runtime_error(fmt::format("cannot write {}: {}", png.string(), ec.message()));
  }
  cleanup();
}

}  // namespace armfit
