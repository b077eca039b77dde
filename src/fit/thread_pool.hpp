// A persistent pool of std::thread workers with a cheap fork-join (parallel_for), for the
// objective of the fit: every evaluation runs a handful of independent simulations of a few
// hundred microseconds, and the optimiser calls it thousands of times back to back, so the
// cost of one fork-join must stay at a few microseconds.
//
// How it stays cheap: a call publishes its tasks by bumping an epoch counter; idle workers
// spin on that counter (cpu pause, then std::this_thread::yield) for a bounded time before
// they block on a condition variable, and the caller's wait for completion spins the same
// way. Back-to-back calls therefore never go through the kernel; after a pause longer than
// the spin budget the first call pays one notify, and the caller starts on the tasks itself
// without waiting for the workers to wake. Tasks are claimed from an atomic counter, so
// uneven task costs balance. A call allocates nothing.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>

namespace armfit {

/// How long threads spin before they block (the defaults suit tasks of 100-500 us).
struct ThreadPoolOptions {
  /// An idle worker spins this long for the next call before it blocks on a condition
  /// variable (a wake-up then costs the kernel's latency, ~10-50 us on a loaded VM).
  std::chrono::microseconds worker_spin{200};
  /// The caller, when it has run out of tasks to claim, spins this long for the others to
  /// finish before it blocks. It waits for at most one task's duration, so this is longer.
  std::chrono::microseconds caller_spin{2000};
};

class ThreadPool {
 public:
  /// `threads` counts the calling thread too: 1 runs everything inline on the caller; 0 means
  /// std::thread::hardware_concurrency() (at least 1). Starts threads - 1 workers.
  explicit ThreadPool(unsigned threads = 0, ThreadPoolOptions options = {});
  /// Stops and joins the workers. Must not run concurrently with parallel_for.
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads including the caller.
  unsigned size() const { return size_; }

  /// Runs task(i, worker) for every i in [0, n) and returns when all have finished.
  ///
  /// `worker` in [0, size()) identifies the thread (0 = the caller) so that callers can keep
  /// per-thread state (e.g. one simulator per worker): one worker id never runs two tasks at
  /// once. The caller takes part. Tasks are claimed dynamically in increasing i, so which
  /// worker runs which i varies from call to call; results must be written by index (then
  /// they cannot depend on the number of threads). n == 1 and size() == 1 run inline.
  ///
  /// Exceptions: if tasks throw, the call still waits for every task that was started. Once
  /// task j has thrown, tasks with i > j that were not started yet are skipped; all tasks
  /// with i < j still run. The exception of the lowest throwing i is rethrown in the caller
  /// (the same one whatever the number of threads), and the pool stays usable.
  ///
  /// Not re-entrant: a task must not call parallel_for on the same pool, and calls from
  /// several caller threads at once are not supported (both are asserted in debug builds).
  /// Different pools are independent.
  void parallel_for(std::size_t n, const std::function<void(std::size_t i, unsigned worker)>& task);

 private:
  struct Shared;
  unsigned size_;
  std::unique_ptr<Shared> shared_;  // null when size_ == 1
};

/// Result of measure_pool_overhead: median wall times of one fork-join, in microseconds.
struct PoolOverhead {
  unsigned threads = 0;         ///< pool size (including the caller)
  std::size_t tasks = 0;        ///< tasks per parallel_for
  double task_us = 0;           ///< busy-wait length of one task
  int reps = 0;                 ///< timed calls of each kind
  double pool_us = 0;           ///< median wall time of one parallel_for on the pool
  double inline_us = 0;         ///< median wall time of running the same tasks in a loop
  /// inline_us scaled to a perfect split: ceil(tasks / threads) tasks on the busiest thread.
  double ideal_us = 0;
  /// Share of the timed pool calls' tasks that ran on workers other than the caller (0 when
  /// the workers never got a core in time, e.g. on a machine loaded by other processes).
  double worker_share = 0;
  double speedup() const { return pool_us > 0 ? inline_us / pool_us : 0; }
  /// Synchronisation cost of one call: pool_us - ideal_us.
  double overhead_us() const { return pool_us - ideal_us; }
};

/// Benchmark helper (nothing asserts): runs `tasks` busy-wait tasks of `task_us` microseconds
/// through parallel_for of a pool of `threads`, `reps` times back to back, and the same tasks
/// inline, in alternating blocks (each block after an untimed warm-up call); returns the
/// medians. reps >= 1.
PoolOverhead measure_pool_overhead(unsigned threads, std::size_t tasks, double task_us, int reps);

}  // namespace armfit
