#include "fit/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace armfit {

namespace {

using Clock = std::chrono::steady_clock;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield" ::: "memory");
#endif
}

// Spins until ready() or until `budget` has passed; returns ready()'s last value. Pure cpu
// pauses for the first few microseconds, then a yield per round, so that an oversubscribed
// machine (more pool threads than cores) still lets the thread that has the work run.
template <class Ready>
bool spin_until(Ready ready, std::chrono::microseconds budget) {
  if (ready()) return true;
  if (budget.count() <= 0) return false;
  const auto start = Clock::now();
  const auto pause_phase = std::min<Clock::duration>(budget, std::chrono::microseconds(5));
  for (;;) {
    for (int k = 0; k < 32; ++k) {
      if (ready()) return true;
      cpu_relax();
    }
    const auto elapsed = Clock::now() - start;
    if (elapsed >= budget) return ready();
    if (elapsed >= pause_phase) std::this_thread::yield();
  }
}

constexpr std::size_t no_failure = std::numeric_limits<std::size_t>::max();

}  // namespace

// Protocol. epoch is even while a call's tasks are published ("open") and odd while the
// caller rewrites the call's description ("closed"). A worker that sees a new even epoch e
// registers in `active`, then re-reads epoch: if it is still e, the description (task, n,
// counters) stays valid until it deregisters, because the caller closes the epoch and then
// waits for active == 0 before it rewrites it (a Dekker pair on epoch/active, hence seq_cst).
// A worker that registers late, when all tasks are done, finds no index to claim and leaves;
// the caller never waits for a worker to wake up, only for claimed tasks to finish.
struct ThreadPool::Shared {
  explicit Shared(ThreadPoolOptions o) : options(o) {}

  const ThreadPoolOptions options;

  alignas(64) std::atomic<std::uint64_t> epoch{0};
  std::atomic<bool> stop{false};

  alignas(64) std::atomic<unsigned> active{0};  // workers registered in the open epoch

  // Description of the current call, written by the caller while the epoch is closed.
  alignas(64) const std::function<void(std::size_t, unsigned)>* task = nullptr;
  std::size_t n = 0;

  alignas(64) std::atomic<std::size_t> next{0};  // next index to claim
  alignas(64) std::atomic<std::size_t> done{0};  // tasks finished or skipped
  alignas(64) std::atomic<std::size_t> first_failure{no_failure};  // lowest throwing i so far
  std::exception_ptr error;                                         // its exception (under mutex)

  alignas(64) std::atomic<unsigned> sleepers{0};   // workers blocked (or about to) on wake
  std::atomic<bool> caller_waiting{false};         // caller blocked (or about to) on finished
  std::mutex mutex;
  std::condition_variable wake;      // workers: a new epoch, or stop
  std::condition_variable finished;  // caller: done == n

#ifndef NDEBUG
  std::atomic<bool> in_call{false};
#endif

  std::vector<std::thread> threads;

  // Claims and runs tasks of the open call until none is left. The caller runs it too.
  void run_tasks(unsigned worker) {
    const std::size_t count = n;
    for (;;) {
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) return;
      if (i < first_failure.load(std::memory_order_relaxed)) {
        try {
          (*task)(i, worker);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (i < first_failure.load(std::memory_order_relaxed)) {
            first_failure.store(i, std::memory_order_relaxed);
            error = std::current_exception();
          }
        }
      }
      // Release: the task's writes (and error) are visible to the caller once it sees n.
      if (done.fetch_add(1, std::memory_order_seq_cst) + 1 == count &&
          caller_waiting.load(std::memory_order_seq_cst)) {
        { std::lock_guard<std::mutex> lock(mutex); }
        finished.notify_one();
      }
    }
  }

  // The next open epoch other than `seen`, or 0 with stop set.
  std::uint64_t wait_for_epoch(std::uint64_t seen) {
    std::uint64_t e = seen;
    auto fresh = [&] {
      e = epoch.load(std::memory_order_seq_cst);
      return (e % 2 == 0 && e != seen) || stop.load(std::memory_order_relaxed);
    };
    if (!spin_until(fresh, options.worker_spin)) {
      std::unique_lock<std::mutex> lock(mutex);
      sleepers.fetch_add(1, std::memory_order_seq_cst);
      wake.wait(lock, fresh);
      sleepers.fetch_sub(1, std::memory_order_relaxed);
    }
    return stop.load(std::memory_order_relaxed) ? 0 : e;
  }

  void worker_main(unsigned worker) {
    std::uint64_t seen = 0;
    for (;;) {
      const std::uint64_t e = wait_for_epoch(seen);
      if (e == 0) return;
      active.fetch_add(1, std::memory_order_seq_cst);
      if (epoch.load(std::memory_order_seq_cst) == e) {
        run_tasks(worker);
        seen = e;
      }  // else the caller has closed e already: look again
      active.fetch_sub(1, std::memory_order_release);
    }
  }

  void parallel_for(std::size_t count, const std::function<void(std::size_t, unsigned)>& f) {
    const std::uint64_t e = epoch.load(std::memory_order_relaxed);  // even: only we write it
    // Close, and wait out workers still registered in the previous call (they only have to
    // find that nothing is left to claim).
    epoch.store(e + 1, std::memory_order_seq_cst);
    if (active.load(std::memory_order_seq_cst) != 0)
      while (!spin_until([&] { return active.load(std::memory_order_seq_cst) == 0; },
                         options.caller_spin))
        std::this_thread::yield();
    task = &f;
    n = count;
    next.store(0, std::memory_order_relaxed);
    done.store(0, std::memory_order_relaxed);
    first_failure.store(no_failure, std::memory_order_relaxed);
    error = nullptr;
    // Open (release: publishes the description above).
    epoch.store(e + 2, std::memory_order_seq_cst);
    if (sleepers.load(std::memory_order_seq_cst) != 0) {
      { std::lock_guard<std::mutex> lock(mutex); }
      wake.notify_all();
    }

    run_tasks(0);

    auto all_done = [&] { return done.load(std::memory_order_seq_cst) == count; };
    if (!spin_until(all_done, options.caller_spin)) {
      std::unique_lock<std::mutex> lock(mutex);
      caller_waiting.store(true, std::memory_order_seq_cst);
      finished.wait(lock, all_done);
      caller_waiting.store(false, std::memory_order_relaxed);
    }
    task = nullptr;  // workers only dereference it after claiming an index < n
    if (first_failure.load(std::memory_order_relaxed) != no_failure) {
      std::exception_ptr ex;
      {
        std::lock_guard<std::mutex> lock(mutex);
        ex = std::move(error);
        error = nullptr;
      }
      std::rethrow_exception(ex);
    }
  }

  void shutdown() {
    stop.store(true, std::memory_order_seq_cst);
    { std::lock_guard<std::mutex> lock(mutex); }
    wake.notify_all();
    for (auto& t : threads)
      if (t.joinable()) t.join();
    threads.clear();
  }
};

ThreadPool::ThreadPool(unsigned threads, ThreadPoolOptions options) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  size_ = threads;
  if (size_ == 1) return;
  shared_ = std::make_unique<Shared>(options);
  shared_->threads.reserve(size_ - 1);
  try {
    for (unsigned w = 1; w < size_; ++w)
      shared_->threads.emplace_back([s = shared_.get(), w] { s->worker_main(w); });
  } catch (...) {
    shared_->shutdown();
    throw;
  }
}

ThreadPool::~ThreadPool() {
  if (shared_) shared_->shutdown();
}

void ThreadPool::parallel_for(std::size_t n,
                              const std::function<void(std::size_t i, unsigned worker)>& task) {
#ifndef NDEBUG
  std::atomic<bool>* in_call = shared_ ? &shared_->in_call : nullptr;
  if (in_call) {
    const bool nested = in_call->exchange(true, std::memory_order_acquire);
    assert(!nested && "ThreadPool::parallel_for: re-entrant or concurrent call");
    (void)nested;
  }
  struct Leave {
    std::atomic<bool>* flag;
    ~Leave() {
      if (flag) flag->store(false, std::memory_order_release);
    }
  } leave{in_call};
#endif
  if (n == 0) return;
  if (!shared_ || n == 1) {
    // Inline, with the same exception rule: the first throw is the lowest i; skip the rest.
    for (std::size_t i = 0; i < n; ++i) task(i, 0);
    return;
  }
  shared_->parallel_for(n, task);
}

// ---------------------------------------------------------------------------------------
// Benchmark helper.

namespace {

void busy_wait(double us) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double, std::micro>(us));
  while (Clock::now() < end) {
  }
}

double median_us(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace

PoolOverhead measure_pool_overhead(unsigned threads, std::size_t tasks, double task_us, int reps) {
  ThreadPool pool(threads);
  PoolOverhead r;
  r.threads = pool.size();
  r.tasks = tasks;
  r.task_us = task_us;
  r.reps = std::max(1, reps);

  std::atomic<long> on_workers{0};
  const std::function<void(std::size_t, unsigned)> task = [task_us, &on_workers](std::size_t, unsigned worker) {
    busy_wait(task_us);
    if (worker != 0) on_workers.fetch_add(1, std::memory_order_relaxed);
  };
  auto run_inline = [&] {
    for (std::size_t i = 0; i < tasks; ++i) task(i, 0);
  };
  auto time_us = [](auto&& f) {
    const auto start = Clock::now();
    f();
    return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  };

  std::vector<double> pool_t, inline_t;
  pool_t.reserve(static_cast<std::size_t>(r.reps));
  inline_t.reserve(static_cast<std::size_t>(r.reps));
  // Alternating blocks, so that slow drifts of the machine affect both kinds alike; within a
  // block the pool calls run back to back, as the optimiser makes them.
  const int blocks = std::min(r.reps, 5);
  long worker_tasks = 0;
  for (int b = 0; b < blocks; ++b) {
    const int in_block = r.reps / blocks + (b < r.reps % blocks ? 1 : 0);
    pool.parallel_for(tasks, task);  // warm-up: the workers may have gone to sleep
    const long before = on_workers.load(std::memory_order_relaxed);
    for (int k = 0; k < in_block; ++k) pool_t.push_back(time_us([&] { pool.parallel_for(tasks, task); }));
    worker_tasks += on_workers.load(std::memory_order_relaxed) - before;
    run_inline();
    for (int k = 0; k < in_block; ++k) inline_t.push_back(time_us(run_inline));
  }
  r.pool_us = median_us(pool_t);
  r.inline_us = median_us(inline_t);
  const std::size_t per_thread = tasks == 0 ? 0 : (tasks + r.threads - 1) / r.threads;
  if (tasks > 0)
    r.worker_share = static_cast<double>(worker_tasks) / (static_cast<double>(tasks) * r.reps);
  r.ideal_us = tasks == 0 ? 0 : r.inline_us * static_cast<double>(per_thread) / static_cast<double>(tasks);
  return r;
}

}  // namespace armfit
