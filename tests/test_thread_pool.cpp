// The fork-join pool of the objective (fit/thread_pool.hpp). Nothing here is timed: speed is
// measured by armfit_bench (measure_pool_overhead).
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "fit/thread_pool.hpp"

namespace {

// A few microseconds of work that the optimiser cannot drop, so tasks overlap in time.
double work(std::size_t i, int rounds) {
  double x = 1.0 + static_cast<double>(i) * 1e-3;
  for (int k = 0; k < rounds; ++k) x = std::sqrt(x + std::sin(x) * 0.5 + static_cast<double>(k));
  return x;
}

// Spin budgets of zero: every wait blocks on its condition variable at once, which exercises
// the sleep/wake paths (lost wake-ups would hang) rather than the spinning ones.
const armfit::ThreadPoolOptions no_spin{std::chrono::microseconds(0), std::chrono::microseconds(0)};

}  // namespace

TEST_CASE("thread pool: size counts the caller; 0 means the hardware's threads") {
  CHECK(armfit::ThreadPool(1).size() == 1);
  CHECK(armfit::ThreadPool(2).size() == 2);
  CHECK(armfit::ThreadPool(4).size() == 4);
  const unsigned hw = std::thread::hardware_concurrency();
  CHECK(armfit::ThreadPool(0).size() == (hw == 0 ? 1u : hw));
  CHECK(armfit::ThreadPool().size() >= 1);
}

TEST_CASE("thread pool: every index runs exactly once, on a valid worker") {
  for (unsigned threads : {1u, 2u, 4u}) {
    for (bool spin : {true, false}) {
      armfit::ThreadPool pool(threads, spin ? armfit::ThreadPoolOptions{} : no_spin);
      REQUIRE(pool.size() == threads);
      for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{6}, std::size_t{1000}}) {
        INFO("threads " << threads << ", n " << n << (spin ? ", spinning" : ", blocking"));
        std::vector<std::atomic<int>> runs(n);
        for (auto& r : runs) r.store(0);
        std::atomic<int> bad_worker{0};
        for (int rep = 0; rep < 3; ++rep) {
          pool.parallel_for(n, [&](std::size_t i, unsigned worker) {
            runs[i].fetch_add(1);
            if (worker >= pool.size()) bad_worker.fetch_add(1);
          });
        }
        int wrong = 0;
        for (auto& r : runs) wrong += r.load() != 3;
        CHECK(wrong == 0);
        CHECK(bad_worker.load() == 0);
      }
    }
  }
}

TEST_CASE("thread pool: one worker id never runs two tasks at once; the caller is worker 0") {
  for (unsigned threads : {2u, 4u}) {
    armfit::ThreadPool pool(threads);
    std::vector<std::atomic<bool>> busy(threads);
    std::vector<std::atomic<int>> used(threads);
    for (unsigned w = 0; w < threads; ++w) {
      busy[w].store(false);
      used[w].store(0);
    }
    std::atomic<int> overlaps{0}, bad_worker{0};
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> caller_not_zero{0}, zero_not_caller{0};
    for (int rep = 0; rep < 200; ++rep) {
      pool.parallel_for(24, [&](std::size_t i, unsigned worker) {
        if (worker >= threads) {
          bad_worker.fetch_add(1);
          return;
        }
        if (busy[worker].exchange(true)) overlaps.fetch_add(1);
        const bool on_caller = std::this_thread::get_id() == caller;
        if (on_caller && worker != 0) caller_not_zero.fetch_add(1);
        if (!on_caller && worker == 0) zero_not_caller.fetch_add(1);
        volatile double sink = work(i, 200);
        (void)sink;
        used[worker].fetch_add(1);
        busy[worker].store(false);
      });
    }
    INFO("threads " << threads);
    CHECK(overlaps.load() == 0);
    CHECK(bad_worker.load() == 0);
    CHECK(caller_not_zero.load() == 0);
    CHECK(zero_not_caller.load() == 0);
    int total = 0;
    for (auto& u : used) total += u.load();
    CHECK(total == 200 * 24);
    CHECK(used[0].load() > 0);  // the caller takes part
  }
}

TEST_CASE("thread pool: the exception of the lowest index is rethrown; the pool stays usable") {
  for (unsigned threads : {1u, 2u, 4u}) {
    for (bool spin : {true, false}) {
      INFO("threads " << threads << (spin ? ", spinning" : ", blocking"));
      armfit::ThreadPool pool(threads, spin ? armfit::ThreadPoolOptions{} : no_spin);
      for (int rep = 0; rep < 20; ++rep) {
        // Indices 7, 13 and 40 throw; 7 must win however the tasks were spread.
        std::vector<std::atomic<int>> ran(64);
        for (auto& r : ran) r.store(0);
        std::string what;
        try {
          pool.parallel_for(64, [&](std::size_t i, unsigned) {
            ran[i].fetch_add(1);
            volatile double sink = work(i, 50);
            (void)sink;
            if (i == 40 || i == 13 || i == 7) throw std::runtime_error("task " + std::to_string(i));
          });
        } catch (const std::runtime_error& e) {
          what = e.what();
        }
        CHECK(what == "task 7");
        // Every task below the lowest failure ran, exactly once; none ran twice.
        int below = 0, twice = 0;
        for (std::size_t i = 0; i < 64; ++i) {
          if (i <= 7) below += ran[i].load() == 1;
          twice += ran[i].load() > 1;
        }
        CHECK(below == 8);
        CHECK(twice == 0);

        // Usable afterwards, with no stale error.
        std::vector<int> out(100, 0);
        REQUIRE_NOTHROW(pool.parallel_for(out.size(), [&](std::size_t i, unsigned) { out[i] = static_cast<int>(i); }));
        int wrong = 0;
        for (std::size_t i = 0; i < out.size(); ++i) wrong += out[i] != static_cast<int>(i);
        CHECK(wrong == 0);
      }
      // A single task throws inline too, and an exception type survives.
      CHECK_THROWS_AS(pool.parallel_for(1, [](std::size_t, unsigned) { throw std::logic_error("x"); }),
                      std::logic_error);
      CHECK_THROWS_WITH(pool.parallel_for(6, [](std::size_t i, unsigned) {
                          if (i >= 2) throw std::invalid_argument("from " + std::to_string(i));
                        }),
                        "from 2");
    }
  }
}

TEST_CASE("thread pool: many back-to-back calls of tiny tasks complete") {
  // A lost wake-up would hang here (ctest's timeout catches it); the loop bounds the run time.
  for (unsigned threads : {2u, 4u}) {
    for (bool spin : {true, false}) {
      INFO("threads " << threads << (spin ? ", spinning" : ", blocking"));
      armfit::ThreadPool pool(threads, spin ? armfit::ThreadPoolOptions{} : no_spin);
      const int calls = spin ? 20000 : 5000;
      std::vector<std::uint64_t> slot(6, 0);
      std::uint64_t sum = 0;
      for (int c = 0; c < calls; ++c) {
        pool.parallel_for(6, [&](std::size_t i, unsigned) {
          volatile double sink = work(i, 20);  // ~1 us: long enough for the workers to take part
          (void)sink;
          slot[i] = static_cast<std::uint64_t>(c) * 6 + i;
        });
        for (auto v : slot) sum += v;
      }
      const std::uint64_t total = static_cast<std::uint64_t>(calls) * 6;
      CHECK(sum == total * (total - 1) / 2);
    }
  }
}

TEST_CASE("thread pool: calls after the workers have gone to sleep still run on all of them") {
  armfit::ThreadPoolOptions short_spin{std::chrono::microseconds(20), std::chrono::microseconds(20)};
  armfit::ThreadPool pool(2, short_spin);
  std::atomic<int> count{0};
  for (int c = 0; c < 30; ++c) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // past the spin budget
    pool.parallel_for(6, [&](std::size_t i, unsigned) {
      volatile double sink = work(i, 2000);
      (void)sink;
      count.fetch_add(1);
    });
  }
  CHECK(count.load() == 30 * 6);
}

TEST_CASE("thread pool: destruction joins cleanly, idle or just created") {
  for (unsigned threads : {2u, 4u}) {
    { armfit::ThreadPool pool(threads); }  // workers may not even have started
    { armfit::ThreadPool pool(threads, no_spin); }
    {
      armfit::ThreadPool pool(threads);
      std::atomic<int> count{0};
      pool.parallel_for(10, [&](std::size_t, unsigned) { count.fetch_add(1); });
      CHECK(count.load() == 10);
    }  // right after a call: workers may still be spinning
    {
      armfit::ThreadPool pool(threads);
      pool.parallel_for(10, [](std::size_t, unsigned) {});
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // workers asleep
    }
    // Many pools in a row (a leak of threads or a hang in the destructor would show).
    for (int k = 0; k < 50; ++k) {
      auto pool = std::make_unique<armfit::ThreadPool>(threads, k % 2 ? no_spin : armfit::ThreadPoolOptions{});
      pool->parallel_for(3, [](std::size_t, unsigned) {});
    }
  }
  SUCCEED();
}

TEST_CASE("thread pool: a per-index reduction is bit-identical for 1, 2 and 4 threads") {
  auto reduce = [](unsigned threads) {
    armfit::ThreadPool pool(threads);
    std::vector<double> part(257);
    double total = 0;
    for (int rep = 0; rep < 10; ++rep) {
      pool.parallel_for(part.size(), [&](std::size_t i, unsigned) {
        double s = 0;
        for (int k = 0; k < 100 + static_cast<int>(i % 7) * 50; ++k)
          s += std::sin(static_cast<double>(i) * 0.37 + k * 1e-2) / (1.0 + k);
        part[i] = s * (rep + 1);
      });
      for (double p : part) total += p;  // in index order, on the caller
    }
    return total;
  };
  const double one = reduce(1), two = reduce(2), four = reduce(4);
  CHECK(std::memcmp(&one, &two, sizeof one) == 0);
  CHECK(std::memcmp(&one, &four, sizeof one) == 0);
  CHECK(std::isfinite(one));
}

TEST_CASE("thread pool: distinct pools run independently from different threads") {
  armfit::ThreadPool a(2), b(2);
  std::atomic<long> sa{0}, sb{0};
  std::thread other([&] {
    for (int c = 0; c < 2000; ++c) b.parallel_for(6, [&](std::size_t i, unsigned) { sb.fetch_add(static_cast<long>(i)); });
  });
  for (int c = 0; c < 2000; ++c) a.parallel_for(6, [&](std::size_t i, unsigned) { sa.fetch_add(static_cast<long>(i)); });
  other.join();
  CHECK(sa.load() == 2000L * 15);
  CHECK(sb.load() == 2000L * 15);
}

TEST_CASE("thread pool: measure_pool_overhead fills its result") {
  const armfit::PoolOverhead r = armfit::measure_pool_overhead(2, 6, 5.0, 10);
  CHECK(r.threads == 2);
  CHECK(r.tasks == 6);
  CHECK(r.reps == 10);
  CHECK(r.pool_us > 0);
  CHECK(r.inline_us > 0);
  CHECK(r.ideal_us == Approx(r.inline_us / 2));
  CHECK(r.speedup() > 0);
}
