// minimise from several threads at once: the same results as serial calls, and the objectives
// of concurrent calls really run concurrently (the Ipopt mutex is released while f runs).
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "opt/problems.hpp"
#include "pilco/core/random.hpp"
#include "pilco/opt/minimise.hpp"

using namespace pilco;
using pilco::test::rosenbrock;
using pilco::test::rosenbrockStart;

namespace {

struct Problem {
  ObjectiveFunction f;
  Vec x0;
  MinimiseSettings settings;
};

void requireSame(const MinimiseResult& a, const MinimiseResult& b) {
  // Ipopt is deterministic: any interference between the calls shows up as a difference.
  REQUIRE(a.status == b.status);
  REQUIRE(a.iterations == b.iterations);
  REQUIRE(a.evaluations == b.evaluations);
  REQUIRE(a.failedEvaluations == b.failedEvaluations);
  REQUIRE(a.value == b.value);
  REQUIRE(a.x == b.x);
}

}  // namespace

TEST_CASE("concurrent calls on different problems give the serial results", "[opt][threads]") {
  Rng rng(5);
  const Index n = 30;
  const Mat a = rng.spdMatrix(n);
  const Vec b = rng.normalVector(n);
  Problem quadratic{[a, b](const Vec& x, Vec* g) {
                      if (g) *g = a * x - b;
                      return 0.5 * x.dot(a * x) - b.dot(x);
                    },
                    Vec::Zero(n),
                    {}};
  quadratic.settings.lower = Vec::Constant(n, -0.5);  // bounds exercise more of Ipopt
  quadratic.settings.upper = Vec::Constant(n, 0.5);
  quadratic.settings.tolerance = 1e-9;
  Problem banana{rosenbrock, rosenbrockStart(4), {}};
  banana.settings.maxIterations = 500;
  banana.settings.memory = 6;

  const MinimiseResult serialQuadratic = minimise(quadratic.f, quadratic.x0, quadratic.settings);
  const MinimiseResult serialBanana = minimise(banana.f, banana.x0, banana.settings);
  REQUIRE(serialQuadratic.converged);
  REQUIRE(serialBanana.converged);

  for (int repetition = 0; repetition < 20; ++repetition) {
    CAPTURE(repetition);
    MinimiseResult q, r;
    std::thread first([&] { q = minimise(quadratic.f, quadratic.x0, quadratic.settings); });
    std::thread second([&] { r = minimise(banana.f, banana.x0, banana.settings); });
    first.join();
    second.join();
    requireSame(q, serialQuadratic);
    requireSame(r, serialBanana);
  }
}

TEST_CASE("the objectives of concurrent calls run at the same time", "[opt][threads]") {
  // Each objective, when first called from inside Ipopt (its second call), waits until the other
  // one is inside its objective too. If the Ipopt mutex were held while the objective runs, the
  // other call could never get there and the wait would time out.
  std::atomic<int> inside{0};
  std::atomic<bool> overlapped[2] = {false, false};
  const auto make = [&](int k) {
    return [&, k, calls = 0](const Vec& x, Vec* g) mutable {
      if (++calls == 2) {
        ++inside;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (inside.load() < 2 && std::chrono::steady_clock::now() < deadline)
          std::this_thread::yield();
        overlapped[k] = inside.load() == 2;
      }
      return rosenbrock(x, g);
    };
  };
  MinimiseResult r0, r1;
  std::thread first([&] { r0 = minimise(make(0), rosenbrockStart(4)); });
  std::thread second([&] { r1 = minimise(make(1), rosenbrockStart(6)); });
  first.join();
  second.join();
  CHECK(overlapped[0].load());
  CHECK(overlapped[1].load());
  CHECK(r0.converged);
  CHECK(r1.converged);
}

TEST_CASE("minimise can be called from inside an objective", "[opt][threads]") {
  // The outer call's mutex is released while its objective runs, so a nested call does not
  // deadlock. f(x) = min_y (y - x_0)^2 + y^2 + (x_1 - 1)^2 = x_0^2 / 2 + (x_1 - 1)^2.
  const auto outer = [](const Vec& x, Vec* g) {
    const auto inner = [&](const Vec& y, Vec* gy) {
      if (gy) (*gy)(0) = 2 * (y(0) - x(0)) + 2 * y(0);
      return (y(0) - x(0)) * (y(0) - x(0)) + y(0) * y(0);
    };
    MinimiseSettings s;
    s.tolerance = 1e-12;
    const MinimiseResult r = minimise(inner, Vec::Zero(1), s);
    if (g) {
      (*g)(0) = x(0);
      (*g)(1) = 2 * (x(1) - 1);
    }
    return r.value + (x(1) - 1) * (x(1) - 1);
  };
  Vec x0(2);
  x0 << 2, -1;
  const MinimiseResult r = minimise(outer, x0);
  CHECK(r.converged);
  CHECK(std::abs(r.x(0)) < 1e-5);
  CHECK(std::abs(r.x(1) - 1) < 1e-5);
}
