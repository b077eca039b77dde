#include "io/stale_files.hpp"

#include <signal.h>
#include <sys/types.h>

#include <cerrno>

namespace armfit {

bool process_is_gone(long pid) {
  if (pid <= 0 || pid > 0x7fffffffL) return false;  // not a pid_t: not ours to judge
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace armfit
