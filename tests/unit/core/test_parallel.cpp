// The task pool: every task runs once, also in loops started back to back, exceptions reach
// the caller, nested loops work.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "pilco/core/parallel.hpp"

using namespace pilco;

TEST_CASE("parallelFor runs every task exactly once", "[core]") {
  std::vector<std::atomic<int>> hits(1000);
  parallelFor(1000, [&](Index k) { hits[static_cast<std::size_t>(k)]++; });
  for (const auto& h : hits) CHECK(h.load() == 1);
}

TEST_CASE("back-to-back parallel loops of growing size run each task of each loop exactly once",
          "[core][threads]") {
  // A worker still leaving one loop must not take an index of the next (a GP prediction runs
  // a loop over its outputs and then one over their pairs, 2 then 3 tasks for two outputs).
  std::atomic<int> wrong{0};
  for (int round = 0; round < 20000; ++round) {
    std::atomic<int> first[2] = {0, 0}, second[3] = {0, 0, 0};
    const std::function<void(Index)> a = [&](Index k) { first[k]++; };
    parallelFor(2, a);
    const std::function<void(Index)> b = [&](Index k) { second[k]++; };
    parallelFor(3, b);
    for (const auto& h : first) wrong += h.load() != 1;
    for (const auto& h : second) wrong += h.load() != 1;
  }
  CHECK(wrong.load() == 0);
}

TEST_CASE("loops further apart than the threads wait awake still run every task once",
          "[core][threads]") {
  // The threads poll for 200 us after a loop, then sleep: loops that follow after a pause must
  // wake them, and loops that follow at once must find them awake.
  std::atomic<int> wrong{0};
  for (int round = 0; round < 40; ++round) {
    std::vector<std::atomic<int>> hits(7);
    parallelFor(7, [&](Index k) { hits[static_cast<std::size_t>(k)]++; });
    for (const auto& h : hits) wrong += h.load() != 1;
    std::this_thread::sleep_for(std::chrono::microseconds(round % 2 == 0 ? 50 : 400));
  }
  CHECK(wrong.load() == 0);
}

TEST_CASE("parallelFor rethrows a task's exception in the caller", "[core]") {
  CHECK_THROWS_WITH(parallelFor(50, [](Index k) { if (k == 17) throw std::runtime_error("task 17"); }),
                    "task 17");
  std::atomic<int> count{0};
  parallelFor(10, [&](Index) { count++; });  // the pool is usable afterwards
  CHECK(count.load() == 10);
}

TEST_CASE("parallelFor inside a task runs the inner loop serially", "[core]") {
  std::atomic<int> count{0};
  parallelFor(4, [&](Index) { parallelFor(5, [&](Index) { count++; }); });
  CHECK(count.load() == 20);
}
