// Temporaries and staging folders carry the id of the process that made them, so that a
// later run can tell a stale one (its maker was killed) from one that is still being written.
#pragma once

namespace armfit {

/// True when no process with this id exists any more (kill(pid, 0) fails with ESRCH). A
/// process of another user, or one we may not signal, counts as running.
bool process_is_gone(long pid);

}  // namespace armfit
