#include "report/gnuplot.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <signal.h>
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

#include "io/complete_file.hpp"
#include "io/stale_files.hpp"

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

/// Removes the temporaries `.NAME.PID.{png,gp,log}.tmp` in `dir` whose PID no longer runs: a
/// killed armfit leaves them (gnuplot draws into them). Best effort.
void remove_stale_gnuplot_temporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() < 10 || name[0] != '.' || name.compare(name.size() - 4, 4, ".tmp") != 0) continue;
    const std::string head = name.substr(0, name.size() - 4);  // .NAME.PID.KIND
    const std::size_t kind_dot = head.rfind('.');
    if (kind_dot == std::string::npos || kind_dot == 0) continue;
    const std::string kind = head.substr(kind_dot + 1);
    if (kind != "png" && kind != "gp" && kind != "log") continue;
    const std::size_t pid_dot = head.rfind('.', kind_dot - 1);
    if (pid_dot == std::string::npos || pid_dot == 0) continue;
    const std::string pid = head.substr(pid_dot + 1, kind_dot - pid_dot - 1);
    if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long p = std::stol(pid);
    if (p == ::getpid() || !process_is_gone(p)) continue;
    std::error_code rm;
    std::filesystem::remove(it->path(), rm);
  }
}

/// fsync of a file written by another process (gnuplot), so that the rename publishes data
/// that is on the disk.
bool sync_file(const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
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
    out.close();  // a full disk shows at the flush
    if (out.fail()) {
      const int err = errno;  // of the failed write, typically ENOSPC
      cleanup();
      throw std::runtime_error(fmt::format("cannot write a gnuplot script in {}: {}", dir.string(),
                                           err ? std::strerror(err) : "write failed"));
    }
  }
  // Run gnuplot without a shell (posix_spawn: safe in a multi-threaded process), its
  // stderr captured in a log file, its stdin and stdout /dev/null. In a process group of
  // its own, so that a Ctrl-C (SIGINT to the terminal's foreground group), or any signal to
  // armfit's group, reaches armfit only: armfit then ends the run as interrupted, and the
  // figure being drawn is finished instead of being reported as "gnuplot failed".
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string script_arg = script_file.string();
  char* const argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(script_arg.c_str()), nullptr};
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  pid_t pid = 0;
  const int spawn_error = ::posix_spawnp(&pid, "gnuplot", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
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
    const std::string how = WIFSIGNALED(status) ? fmt::format(" (gnuplot killed by signal {})", WTERMSIG(status))
                                                : std::string();
    throw std::runtime_error(fmt::format("gnuplot failed for {}{}: {}", png.string(), how,
                                         log.empty() ? "no message" : log));
  }
  // gnuplot exits 0 even when the disk filled up under its PNG: the image must be whole
  // (signature to IEND) and on the disk before it is renamed into place.
  if (const std::string why = png_incomplete_reason(tmp_png); !why.empty()) {
    cleanup();
    throw std::runtime_error(fmt::format("cannot write {}: gnuplot's image is incomplete: {}{}", png.string(), why,
                                         log.empty() ? std::string() : "; gnuplot said: " + log));
  }
  if (!sync_file(tmp_png)) {
    const int err = errno;
    cleanup();
    throw std::runtime_error(fmt::format("cannot write {}: fsync failed: {}", png.string(), std::strerror(err)));
  }
  std::error_code ec;
  fs::rename(tmp_png, png, ec);
  if (ec) {
    cleanup();
    throw std::runtime_error(fmt::format("cannot write {}: {}", png.string(), ec.message()));
  }
  cleanup();
  remove_stale_gnuplot_temporaries(dir);
}

}  // namespace armfit
