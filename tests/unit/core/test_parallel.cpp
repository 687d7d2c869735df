// The task pool: every task runs once, exceptions reach the caller, nested loops work.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "pilco/core/parallel.hpp"

using namespace pilco;

TEST_CASE("parallelFor runs every task exactly once", "[core]") {
  std::vector<std::atomic<int>> hits(1000);
  parallelFor(1000, [&](Index k) { hits[static_cast<std::size_t>(k)]++; });
  for (const auto& h : hits) CHECK(h.load() == 1);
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
