// minimise: convergence on standard problems, bounds, iteration limits, failed evaluations,
// best-point tracking, exceptions, validation and silence on stdout.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "opt/problems.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/opt/minimise.hpp"

using namespace pilco;
using pilco::test::rosenbrock;
using pilco::test::rosenbrockStart;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Wraps an objective and records every call, to check what minimise reports against what
/// really happened.
struct Recorder {
  explicit Recorder(ObjectiveFunction objective) : f(std::move(objective)) {}

  ObjectiveFunction f;
  std::vector<Vec> points;
  Index calls = 0, failures = 0;
  double bestValue = kInf;
  Vec bestX;

  ObjectiveFunction objective() {
    return [this](const Vec& x, Vec* g) {
      ++calls;
      points.push_back(x);
      double v = 0;
      try {
        v = f(x, g);
      } catch (const NumericalError&) {
        ++failures;
        throw;
      }
      if (!std::isfinite(v) || (g && !g->allFinite())) {
        ++failures;
      } else if (v < bestValue) {
        bestValue = v;
        bestX = x;
      }
      return v;
    };
  }
};

/// A separable quadratic sum_i w_i (x_i - c_i)^2: its box-constrained minimum is clamp(c).
ObjectiveFunction separable(const Vec& w, const Vec& c) {
  return [w, c](const Vec& x, Vec* g) {
    const Vec d = x - c;
    if (g) *g = 2.0 * w.cwiseProduct(d);
    return w.dot(d.cwiseProduct(d));
  };
}

}  // namespace

TEST_CASE("Rosenbrock in 2 dimensions converges from (-1.2, 1)", "[opt]") {
  const Vec x0 = rosenbrockStart(2);
  const MinimiseResult r = minimise(rosenbrock, x0);
  CHECK(r.converged);
  CHECK(r.status == OptimiserStatus::SolveSucceeded);
  CHECK((r.x - Vec::Ones(2)).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(r.value < 1e-12);
  CHECK(r.initialValue == Approx(24.2).epsilon(1e-14));
  CHECK(r.iterations > 0);
  CHECK(r.evaluations > r.iterations);
  CHECK(r.failedEvaluations == 0);
}

TEST_CASE("Rosenbrock in 10 dimensions converges from (-1.2, 1, -1.2, 1, ...)", "[opt]") {
  const Vec x0 = rosenbrockStart(10);
  MinimiseSettings settings;
  settings.maxIterations = 500;
  const MinimiseResult r = minimise(rosenbrock, x0, settings);
  CHECK(r.converged);
  CHECK((r.x - Vec::Ones(10)).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(r.value < 1e-12);
}

TEST_CASE("a convex quadratic reaches its known minimiser", "[opt]") {
  Rng rng(11);
  const Index n = 8;
  const Mat a = rng.spdMatrix(n);
  const Vec b = rng.normalVector(n);
  const Vec xStar = a.llt().solve(b);
  const double fStar = -0.5 * b.dot(xStar);
  const auto f = [&](const Vec& x, Vec* g) {
    if (g) *g = a * x - b;
    return 0.5 * x.dot(a * x) - b.dot(x);
  };
  MinimiseSettings settings;
  settings.tolerance = 1e-10;
  const MinimiseResult r = minimise(f, Vec::Zero(n), settings);
  CHECK(r.converged);
  // |f*| is about 24, so rounding in f (~1e-14) decides between the last few iterates: the best
  // point is within sqrt(2e-14 / lambda_min = 0.1) ~ 5e-7 of the minimiser (see the header).
  CHECK((r.x - xStar).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(r.value == Approx(fStar).epsilon(1e-12));
  CHECK(r.initialValue == 0.0);
}

TEST_CASE("with over a thousand parameters (SCOTCH-ordered steps) a coupled quadratic reaches its minimiser, "
          "by the same path every time",
          "[opt]") {
  // 0.5 x'(D + U U')x - b'x: the low-rank coupling makes every step depend on all parameters.
  Rng rng(5);
  const Index n = 1200;
  const Vec d = (rng.normalVector(n).array().abs() + 0.5).matrix();
  const Mat u = rng.normalMatrix(n, 3) / std::sqrt(static_cast<double>(n));
  const Vec b = rng.normalVector(n);
  const Mat a = Mat(d.asDiagonal()) + u * u.transpose();
  const Vec xStar = a.ldlt().solve(b);
  const auto f = [&](const Vec& x, Vec* g) {
    const Vec ax = d.cwiseProduct(x) + u * (u.transpose() * x);
    if (g) *g = ax - b;
    return 0.5 * x.dot(ax) - b.dot(x);
  };
  MinimiseSettings settings;
  settings.memory = 20;
  settings.maxIterations = 400;
  settings.tolerance = 1e-9;
  const MinimiseResult first = minimise(f, Vec::Zero(n), settings);
  const MinimiseResult second = minimise(f, Vec::Zero(n), settings);
  CHECK(first.converged);
  CHECK((first.x - xStar).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(first.iterations > 5);
  CHECK(second.x == first.x);
  CHECK(second.evaluations == first.evaluations);
  CHECK(second.iterations == first.iterations);
}

TEST_CASE("bounds are respected by every evaluation and active bounds are found", "[opt]") {
  // Unconstrained minimum c; the box cuts it off in components 0 (above), 1 (below) and 3
  // (a one-sided bound); component 2 is free inside, component 4 is fixed.
  Vec w(5), c(5), lower(5), upper(5), x0(5);
  w << 1, 3, 0.5, 2, 1;
  c << 2, -3, 0.25, 5, 0;
  lower << -1, -1, -1, -kInf, 0.5;
  upper << 1, 1, 1, 4, 0.5;
  x0 << 0, 0, 0, 0, 0.5;
  Recorder rec{separable(w, c)};
  MinimiseSettings settings;
  settings.lower = lower;
  settings.upper = upper;
  settings.tolerance = 1e-9;
  const MinimiseResult r = minimise(rec.objective(), x0, settings);
  CHECK(r.converged);
  for (const Vec& p : rec.points) {
    CHECK((p.array() >= lower.array()).all());
    CHECK((p.array() <= upper.array()).all());
  }
  const Vec expected = c.cwiseMax(lower).cwiseMin(upper);
  // An interior-point method approaches an active bound to about the square root of its
  // tolerance in x; the free component is found to the tolerance itself.
  CHECK((r.x - expected).cwiseAbs().maxCoeff() < 1e-4);
  CHECK(std::abs(r.x(2) - 0.25) < 1e-8);
  CHECK(r.x(4) == 0.5);
}

TEST_CASE("only an upper or only a lower bound vector may be given", "[opt]") {
  MinimiseSettings settings;
  settings.upper = Vec::Constant(2, 0.5);
  const MinimiseResult r = minimise(rosenbrock, Vec::Zero(2), settings);
  CHECK(r.converged);
  CHECK(r.x(0) <= 0.5);
  CHECK(r.x(1) <= 0.5);
  CHECK(r.x(0) == Approx(0.5).margin(1e-4));  // the constrained minimum lies on x0 = 0.5
  CHECK(r.x(1) == Approx(0.25).margin(1e-4));

  MinimiseSettings below;
  below.lower = Vec::Constant(2, 1.5);
  const MinimiseResult s = minimise(rosenbrock, Vec::Constant(2, 2.0), below);
  CHECK(s.converged);
  CHECK(s.x(0) == Approx(1.5).margin(1e-4));
  CHECK(s.x(1) == Approx(2.25).margin(1e-4));
}

TEST_CASE("maxIterations is respected and reported", "[opt]") {
  MinimiseSettings settings;
  settings.maxIterations = 3;
  const MinimiseResult r = minimise(rosenbrock, rosenbrockStart(2), settings);
  CHECK(r.status == OptimiserStatus::MaximumIterationsExceeded);
  CHECK_FALSE(r.converged);
  CHECK(r.iterations == 3);
  CHECK(r.value <= r.initialValue);

  settings.maxIterations = 0;
  const MinimiseResult zero = minimise(rosenbrock, rosenbrockStart(2), settings);
  CHECK(zero.status == OptimiserStatus::MaximumIterationsExceeded);
  CHECK(zero.iterations == 0);
  CHECK(zero.x == rosenbrockStart(2));
  CHECK(zero.value == zero.initialValue);
}

TEST_CASE("maxEvaluations bounds the calls of the objective", "[opt]") {
  Index calls = 0;
  const ObjectiveFunction counted = [&](const Vec& x, Vec* g) {
    ++calls;
    return rosenbrock(x, g);
  };
  MinimiseSettings settings;
  settings.maxEvaluations = 30;
  const MinimiseResult r = minimise(counted, rosenbrockStart(4), settings);
  CHECK(r.status == OptimiserStatus::MaximumEvaluationsExceeded);
  CHECK_FALSE(r.converged);
  CHECK(calls == 30);
  CHECK(r.evaluations == 30);
  CHECK(r.value <= r.initialValue);
  CHECK(r.value < r.initialValue);  // 29 points on Rosenbrock do make progress
}

TEST_CASE("maxEvaluationsPerIteration ends a line search that cannot find a lower point", "[opt]") {
  // From the 9th call on every point fails, so each iteration's line search only cuts back.
  for (const Index cap : {Index{0}, Index{5}}) {
    CAPTURE(cap);
    Index calls = 0;
    double bestSeen = kInf;
    const ObjectiveFunction failing = [&](const Vec& x, Vec* g) {
      ++calls;
      if (calls > 8) return std::numeric_limits<double>::quiet_NaN();
      const double v = rosenbrock(x, g);
      bestSeen = std::min(bestSeen, v);
      return v;
    };
    MinimiseSettings settings;
    settings.maxIterations = 50;
    settings.maxEvaluationsPerIteration = cap;
    const MinimiseResult r = minimise(failing, rosenbrockStart(4), settings);
    CHECK(r.value == bestSeen);
    if (cap == 0) {
      CHECK(r.status != OptimiserStatus::LineSearchStalled);
      CHECK(calls > 8 + 5);  // without the cap Ipopt keeps cutting the step back
    } else {
      CHECK(r.status == OptimiserStatus::LineSearchStalled);
      CHECK_FALSE(r.converged);
      CHECK(calls <= 8 + cap);
    }
  }
  MinimiseSettings bad;
  bad.maxEvaluationsPerIteration = -1;
  CHECK_THROWS_AS(minimise(rosenbrock, rosenbrockStart(2), bad), InvalidArgument);
}

TEST_CASE("maxStep keeps every evaluated point within the limit of an earlier one", "[opt]") {
  // A quadratic whose minimiser lies 10 units away along x0: without a limit the first
  // quasi-Newton step goes most of the way at once.
  const Vec w = (Vec(2) << 1.0, 4.0).finished();
  const Vec c = (Vec(2) << 10.0, 0.5).finished();
  const auto farthestJump = [](const std::vector<Vec>& points) {
    // The distance of each point from the nearest earlier one; the largest of these.
    double jump = 0;
    for (std::size_t k = 1; k < points.size(); ++k) {
      double nearest = kInf;
      for (std::size_t j = 0; j < k; ++j)
        nearest = std::min(nearest, (points[k] - points[j]).lpNorm<Eigen::Infinity>());
      jump = std::max(jump, nearest);
    }
    return jump;
  };
  for (const double limit : {0.0, 1.0, 2.5}) {
    CAPTURE(limit);
    Recorder rec(separable(w, c));
    MinimiseSettings settings;
    settings.maxIterations = 100;
    settings.maxStep = limit;
    const MinimiseResult r = minimise(rec.objective(), Vec::Zero(2), settings);
    CHECK(r.converged);
    CHECK((r.x - c).norm() < 1e-5);
    CHECK(r.evaluations == rec.calls);  // refused points are not evaluated
    if (limit == 0) {
      CHECK(farthestJump(rec.points) > 5.0);
      CHECK(r.limitedSteps == 0);
    } else {
      CHECK(farthestJump(rec.points) <= limit * (1 + 1e-12));
      CHECK(r.limitedSteps > 0);
      CHECK(r.iterations >= static_cast<Index>(std::floor(10.0 / limit)));
    }
  }
  MinimiseSettings bad;
  bad.maxStep = -1;
  CHECK_THROWS_AS(minimise(rosenbrock, rosenbrockStart(2), bad), InvalidArgument);
}

TEST_CASE("skipPredictedRejections refuses only trial points that would be rejected", "[opt]") {
  // On a quadratic the line search's quadratic model is exact, so a refused point is one whose
  // value is not below the iterate's: Ipopt would have rejected it. The search must then accept
  // the same points as without the rule, and evaluate a subset of its points.
  const Vec w = (Vec(4) << 1.0, 30.0, 400.0, 5000.0).finished();
  const Vec c = (Vec(4) << 1.0, -2.0, 0.5, 0.1).finished();
  Recorder plain(separable(w, c)), skipping(separable(w, c));
  MinimiseSettings settings;
  settings.maxIterations = 200;
  const MinimiseResult p = minimise(plain.objective(), Vec::Zero(4), settings);
  settings.skipPredictedRejections = true;
  const MinimiseResult s = minimise(skipping.objective(), Vec::Zero(4), settings);
  CHECK(p.converged);
  CHECK(s.converged);
  CHECK((s.x - c).norm() < 1e-6);
  CHECK(s.iterations == p.iterations);
  CHECK(s.x == p.x);
  CHECK(p.predictedRejections == 0);
  CHECK(s.predictedRejections > 0);
  CHECK(s.evaluations == skipping.calls);  // refused points are not evaluated
  CHECK(s.evaluations + s.predictedRejections == p.evaluations);
  for (const Vec& x : skipping.points)
    CHECK(std::find(plain.points.begin(), plain.points.end(), x) != plain.points.end());
}

TEST_CASE("skipPredictedRejections saves evaluations on Rosenbrock and still converges", "[opt]") {
  // Not a quadratic: the model may refuse a point Ipopt would have accepted, so the path can
  // differ; the minimum must not.
  Recorder plain{rosenbrock}, skipping{rosenbrock};
  MinimiseSettings settings;
  settings.maxIterations = 500;
  const MinimiseResult p = minimise(plain.objective(), rosenbrockStart(10), settings);
  settings.skipPredictedRejections = true;
  const MinimiseResult s = minimise(skipping.objective(), rosenbrockStart(10), settings);
  CHECK(p.converged);
  CHECK(s.converged);
  CHECK((s.x - Vec::Ones(10)).norm() < 1e-4);
  CHECK(s.predictedRejections > 0);
  CHECK(s.evaluations == skipping.calls);
  CHECK(s.evaluations < p.evaluations);
}

TEST_CASE("skipPredictedRejections does nothing with bounds", "[opt]") {
  // With bounds Ipopt's line search tests its barrier function, not f.
  const Vec w = (Vec(2) << 1.0, 4000.0).finished();
  const Vec c = (Vec(2) << 1.0, 0.5).finished();
  MinimiseSettings settings;
  settings.lower = Vec::Constant(2, -10.0);
  settings.upper = Vec::Constant(2, 10.0);
  settings.skipPredictedRejections = true;
  const MinimiseResult r = minimise(separable(w, c), Vec::Zero(2), settings);
  CHECK(r.converged);
  CHECK(r.predictedRejections == 0);
}

TEST_CASE("the progress callback sees every iteration and can stop the optimisation", "[opt]") {
  std::vector<MinimiseProgress> seen;
  MinimiseSettings settings;
  settings.progress = [&](const MinimiseProgress& p) {
    seen.push_back(p);
    return p.iteration < 5;
  };
  const MinimiseResult r = minimise(rosenbrock, rosenbrockStart(2), settings);
  CHECK(r.status == OptimiserStatus::StoppedByCaller);
  REQUIRE(seen.size() == 6);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    CHECK(seen[k].iteration == static_cast<Index>(k));
    CHECK(seen[k].bestValue <= seen[k].value + 1e-12);
    if (k > 0) CHECK(seen[k].evaluations >= seen[k - 1].evaluations);
  }
  CHECK(seen.front().value == r.initialValue);
  CHECK(r.value == Approx(seen.back().bestValue));
  CHECK(r.value < r.initialValue);
}

TEST_CASE("an objective that throws NumericalError in a region still converges outside it",
          "[opt]") {
  // Minimum at 0.5 in every component; f is undefined for x_0 > 1. From -3 the first
  // quasi-Newton steps overshoot far into the undefined region, so Ipopt must cut back.
  Recorder rec{[](const Vec& x, Vec* g) {
    if (x(0) > 1) throw NumericalError("undefined for x_0 > 1");
    const Vec d = x.array() - 0.5;
    if (g) *g = 20.0 * d;
    return 10.0 * d.squaredNorm();
  }};
  const MinimiseResult r = minimise(rec.objective(), Vec::Constant(3, -3.0));
  CHECK(r.converged);
  CHECK((r.x.array() - 0.5).abs().maxCoeff() < 1e-6);
  CHECK(rec.failures > 0);
  CHECK(r.failedEvaluations == rec.failures);
  CHECK(r.evaluations == rec.calls);
  CHECK(r.x(0) <= 1);
}

TEST_CASE("an objective that returns NaN in a region still converges outside it", "[opt]") {
  Recorder rec{[](const Vec& x, Vec* g) {
    const Vec d = x.array() - 0.5;
    if (g) *g = 20.0 * d;
    return x(0) > 1 ? std::numeric_limits<double>::quiet_NaN() : 10.0 * d.squaredNorm();
  }};
  const MinimiseResult r = minimise(rec.objective(), Vec::Constant(3, -3.0));
  CHECK(r.converged);
  CHECK((r.x.array() - 0.5).abs().maxCoeff() < 1e-6);
  CHECK(rec.failures > 0);
  CHECK(r.failedEvaluations == rec.failures);
  CHECK(std::isfinite(r.value));
}

TEST_CASE("a non-finite gradient alone also fails the point", "[opt]") {
  Recorder rec{[](const Vec& x, Vec* g) {
    const Vec d = x.array() - 0.5;
    if (g) {
      *g = 20.0 * d;
      if (x(0) > 1) (*g)(1) = kInf;
    }
    return 10.0 * d.squaredNorm();
  }};
  const MinimiseResult r = minimise(rec.objective(), Vec::Constant(3, -3.0));
  CHECK(r.converged);
  CHECK(rec.failures > 0);
  CHECK(r.failedEvaluations == rec.failures);
  CHECK(r.x(0) <= 1);  // a failed point never becomes the result, even with a finite value
}

TEST_CASE("the result is the best point evaluated, whatever the status", "[opt]") {
  // Stopped early and on a hard problem, Ipopt's last iterate need not be the best point seen.
  for (const Index iterations : {1, 2, 5, 17, 200}) {
    Recorder rec{rosenbrock};
    MinimiseSettings settings;
    settings.maxIterations = iterations;
    const MinimiseResult r = minimise(rec.objective(), rosenbrockStart(6), settings);
    CAPTURE(iterations, r.status);
    CHECK(r.value == rec.bestValue);
    CHECK(r.x == rec.bestX);
    CHECK(r.evaluations == rec.calls);
    CHECK(r.initialValue == rosenbrock(rosenbrockStart(6), nullptr));
    Vec g(6);
    CHECK(rosenbrock(r.x, &g) == r.value);  // value is f(x) exactly
  }
}

TEST_CASE("value and gradient are computed once per point", "[opt]") {
  Recorder rec{rosenbrock};
  minimise(rec.objective(), rosenbrockStart(4));
  for (std::size_t i = 1; i < rec.points.size(); ++i) CHECK(rec.points[i] != rec.points[i - 1]);
}

TEST_CASE("with lazyGradient, trial points are evaluated without the gradient and the path is the same",
          "[opt]") {
  // Rosenbrock's value is the same with and without the gradient, so the lazy search must visit
  // exactly the eager search's points, ask for the gradient only at the points it accepts, and
  // end at the same result.
  Recorder eager{rosenbrock};
  const MinimiseResult e = minimise(eager.objective(), rosenbrockStart(6));
  std::vector<Vec> valueOnly, withGradient;
  const ObjectiveFunction lazyObjective = [&](const Vec& x, Vec* g) {
    (g ? withGradient : valueOnly).push_back(x);
    return rosenbrock(x, g);
  };
  MinimiseSettings settings;
  settings.lazyGradient = true;
  const MinimiseResult l = minimise(lazyObjective, rosenbrockStart(6), settings);
  CHECK(l.x == e.x);
  CHECK(l.value == e.value);
  CHECK(l.iterations == e.iterations);
  CHECK(l.evaluations == e.evaluations);
  CHECK(e.gradientEvaluations == e.evaluations);
  // The start with its gradient, then each accepted point once more with it.
  CHECK(static_cast<Index>(withGradient.size()) == l.gradientEvaluations);
  CHECK(static_cast<Index>(valueOnly.size()) + 1 == l.evaluations);
  CHECK(l.gradientEvaluations < l.evaluations);  // some line searches backtracked
  CHECK(l.gradientEvaluations <= l.iterations + 2);
  for (std::size_t i = 1; i < withGradient.size(); ++i) {
    // every gradient is asked at a point whose value was computed just before
    CHECK(std::find(valueOnly.begin(), valueOnly.end(), withGradient[i]) != valueOnly.end());
  }
  // The distinct points, in order, are the eager search's.
  std::vector<Vec> lazyPoints{withGradient.front()};
  for (const Vec& x : valueOnly) lazyPoints.push_back(x);
  REQUIRE(lazyPoints.size() == eager.points.size());
  for (std::size_t i = 0; i < lazyPoints.size(); ++i) CHECK(lazyPoints[i] == eager.points[i]);
}

TEST_CASE("with lazyGradient, a search whose gradient fails at an accepted point goes on to the minimum",
          "[opt]") {
  // Ipopt accepts trial points on their value; when the gradient then fails there, the search
  // must go on (with the gradient at every point, from the last point whose gradient it has)
  // instead of ending with Ipopt's Invalid_Number_Detected.
  std::vector<Vec> accepted;
  const ObjectiveFunction record = [&](const Vec& x, Vec* g) {
    if (g) accepted.push_back(x);
    return rosenbrock(x, g);
  };
  MinimiseSettings settings;
  settings.lazyGradient = true;
  settings.maxIterations = 500;
  minimise(record, rosenbrockStart(4), settings);
  REQUIRE(accepted.size() > 10);
  const Vec trap = accepted[6];  // the gradient fails there, the value does not
  const ObjectiveFunction trapped = [&](const Vec& x, Vec* g) {
    const double v = rosenbrock(x, g);
    if (g && (x - trap).norm() < 1e-12) (*g)(0) = std::numeric_limits<double>::quiet_NaN();
    return v;
  };
  std::vector<Index> iterations;
  settings.progress = [&](const MinimiseProgress& p) {
    iterations.push_back(p.iteration);
    return true;
  };
  const MinimiseResult r = minimise(trapped, rosenbrockStart(4), settings);
  CHECK(r.failedEvaluations == 1);
  CHECK(r.converged);
  CHECK((r.x - Vec::Ones(4)).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(r.iterations > 6);
  CHECK(r.iterations <= settings.maxIterations);
  // The iterations of the second run continue the first's numbering.
  for (std::size_t i = 1; i < iterations.size(); ++i) CHECK(iterations[i] > iterations[i - 1]);
}

TEST_CASE("with lazyGradient, a point whose gradient fails is a failed evaluation", "[opt]") {
  // The gradient is not finite right of x0 = 0.5 while the value is: the search must not
  // accept a point there without failing it, and still end at the best point it could use.
  const ObjectiveFunction f = [](const Vec& x, Vec* g) {
    const double v = (x(0) - 2.0) * (x(0) - 2.0) + x(1) * x(1);
    if (g) {
      *g << 2.0 * (x(0) - 2.0), 2.0 * x(1);
      if (x(0) > 0.5) (*g)(0) = std::numeric_limits<double>::quiet_NaN();
    }
    return v;
  };
  MinimiseSettings settings;
  settings.lazyGradient = true;
  settings.maxIterations = 50;
  const MinimiseResult r = minimise(f, Vec::Zero(2), settings);
  CHECK(r.failedEvaluations >= 1);
  CHECK(r.value <= r.initialValue);
  CHECK(std::isfinite(r.value));
}

TEST_CASE("an exception other than NumericalError is rethrown and stops the optimisation",
          "[opt]") {
  Index calls = 0;
  const auto f = [&](const Vec& x, Vec* g) {
    if (++calls == 5) throw std::runtime_error("objective broke");
    return rosenbrock(x, g);
  };
  CHECK_THROWS_MATCHES(minimise(f, rosenbrockStart(2)), std::runtime_error,
                       Catch::Matchers::Message("objective broke"));
  CHECK(calls == 5);  // not called again after the exception

  // At the start point it propagates directly.
  const auto atStart = [](const Vec&, Vec*) -> double { throw std::logic_error("at start"); };
  CHECK_THROWS_MATCHES(minimise(atStart, Vec::Zero(2)), std::logic_error,
                       Catch::Matchers::Message("at start"));

  // A gradient resized by the objective is a programming error of the caller.
  const auto resizes = [&](const Vec& x, Vec* g) {
    const double v = rosenbrock(x, g);
    if (g && x(0) != -1.2) g->resize(1);
    return v;
  };
  CHECK_THROWS_AS(minimise(resizes, rosenbrockStart(2)), InvalidArgument);

  // minimise is usable afterwards (the internal lock was released).
  CHECK(minimise(rosenbrock, rosenbrockStart(2)).converged);
}

TEST_CASE("an objective that is not finite at the start point is a NumericalError", "[opt]") {
  const auto throws = [](const Vec&, Vec*) -> double { throw NumericalError("no"); };
  const auto nan = [](const Vec&, Vec*) { return std::numeric_limits<double>::quiet_NaN(); };
  const auto badGradient = [](const Vec&, Vec* g) {
    if (g) g->setConstant(std::numeric_limits<double>::quiet_NaN());
    return 1.0;
  };
  for (const ObjectiveFunction& f : {ObjectiveFunction(throws), ObjectiveFunction(nan),
                                     ObjectiveFunction(badGradient)}) {
    CHECK_THROWS_MATCHES(
        minimise(f, Vec::Zero(2)), NumericalError,
        Catch::Matchers::Message("minimise: the objective is not finite at the start point"));
  }
}

TEST_CASE("invalid arguments and settings throw InvalidArgument", "[opt]") {
  const Vec x0 = Vec::Zero(2);
  const auto bad = [&](auto change, const Vec& start) {
    MinimiseSettings s;
    change(s);
    CHECK_THROWS_AS(minimise(rosenbrock, start, s), InvalidArgument);
  };
  const auto none = [](MinimiseSettings&) {};
  bad(none, Vec());
  bad(none, Vec::Constant(2, std::numeric_limits<double>::quiet_NaN()));
  bad(none, Vec::Constant(2, kInf));
  bad([](MinimiseSettings& s) { s.maxIterations = -1; }, x0);
  bad([](MinimiseSettings& s) { s.tolerance = 0; }, x0);
  bad([](MinimiseSettings& s) { s.tolerance = -1e-6; }, x0);
  bad([](MinimiseSettings& s) { s.tolerance = std::numeric_limits<double>::quiet_NaN(); }, x0);
  bad([](MinimiseSettings& s) { s.memory = 0; }, x0);
  bad([](MinimiseSettings& s) { s.maxCpuSeconds = -1; }, x0);
  bad([](MinimiseSettings& s) { s.maxCpuSeconds = kInf; }, x0);
  bad([](MinimiseSettings& s) { s.logLevel = 13; }, x0);
  bad([](MinimiseSettings& s) { s.lower = Vec::Zero(3); }, x0);
  bad([](MinimiseSettings& s) { s.upper = Vec::Zero(1); }, x0);
  bad([](MinimiseSettings& s) { s.lower = Vec::Constant(2, std::numeric_limits<double>::quiet_NaN()); },
      x0);
  bad([](MinimiseSettings& s) { s.lower = Vec::Constant(2, 1); s.upper = Vec::Constant(2, -1); },
      x0);
  bad([](MinimiseSettings& s) { s.lower = Vec::Constant(2, kInf); }, x0);
  bad([](MinimiseSettings& s) { s.upper = Vec::Constant(2, -kInf); }, x0);
  bad([](MinimiseSettings& s) { s.lower = Vec::Constant(2, 0.5); }, x0);  // x0 below its bound
  bad([](MinimiseSettings& s) { s.upper = Vec::Constant(2, -0.5); }, x0);  // x0 above its bound
  CHECK_THROWS_AS(minimise(ObjectiveFunction(), x0), InvalidArgument);
  // The message says what is wrong.
  MinimiseSettings s;
  s.lower = Vec::Constant(2, 0.5);
  CHECK_THROWS_WITH(minimise(rosenbrock, x0, s), Catch::Matchers::Contains("outside its bounds"));
}

TEST_CASE("maxCpuSeconds stops a long optimisation", "[opt]") {
  // A slow objective (about 2 ms of CPU per evaluation) that would need many iterations.
  const auto slow = [](const Vec& x, Vec* g) {
    volatile double sink = 0;
    for (int k = 0; k < 2'000'000; ++k) sink = sink + 1e-9 * k;
    return rosenbrock(x, g) + 0 * sink;
  };
  MinimiseSettings settings;
  settings.maxCpuSeconds = 0.05;
  settings.maxIterations = 100000;
  settings.tolerance = 1e-14;
  const MinimiseResult r = minimise(slow, rosenbrockStart(10), settings);
  CHECK(r.status == OptimiserStatus::MaximumCpuTimeExceeded);
  CHECK_FALSE(r.converged);
  CHECK(r.value < r.initialValue);
}

TEST_CASE("nothing is printed on stdout; Ipopt's output goes to the log only when asked",
          "[opt]") {
  // Point file descriptor 1 at a temporary file for the duration of the calls.
  std::fflush(stdout);
  std::cout.flush();
  std::FILE* capture = std::tmpfile();
  REQUIRE(capture != nullptr);
  const int savedStdout = ::dup(STDOUT_FILENO);
  REQUIRE(savedStdout >= 0);
  REQUIRE(::dup2(::fileno(capture), STDOUT_FILENO) >= 0);

  MinimiseSettings settings;
  settings.derivativeTest = true;  // the derivative checker's report, too, needs a log
  const MinimiseResult quiet = minimise(rosenbrock, rosenbrockStart(2), settings);
  MinimiseSettings failing;
  failing.maxIterations = 2;
  minimise(rosenbrock, rosenbrockStart(3), failing);
  std::ostringstream log;
  MinimiseSettings logged;
  logged.log = &log;
  minimise(rosenbrock, rosenbrockStart(2), logged);

  std::fflush(stdout);
  std::cout.flush();
  REQUIRE(::dup2(savedStdout, STDOUT_FILENO) >= 0);
  ::close(savedStdout);
  std::fseek(capture, 0, SEEK_END);
  const long printed = std::ftell(capture);
  std::fclose(capture);

  CHECK(printed == 0);
  CHECK(quiet.converged);
  CHECK_THAT(log.str(), Catch::Matchers::Contains("iter    objective"));
  CHECK_THAT(log.str(), Catch::Matchers::Contains("EXIT: Optimal Solution Found."));
  CHECK_THAT(log.str(), !Catch::Matchers::Contains("Ipopt is released as open source"));  // sb yes
}

TEST_CASE("the derivative test reports a wrong gradient in the log", "[opt]") {
  const auto wrong = [](const Vec& x, Vec* g) {
    if (g) *g = 3.0 * x;  // should be 2x
    return x.squaredNorm();
  };
  const auto right = [](const Vec& x, Vec* g) {
    if (g) *g = 2.0 * x;
    return x.squaredNorm();
  };
  MinimiseSettings settings;
  settings.derivativeTest = true;
  settings.maxIterations = 0;
  std::ostringstream wrongLog, rightLog;
  settings.log = &wrongLog;
  minimise(wrong, Vec::Ones(2), settings);
  settings.log = &rightLog;
  minimise(right, Vec::Ones(2), settings);
  CHECK_THAT(wrongLog.str(), Catch::Matchers::Contains("Derivative checker detected 2 error(s)"));
  CHECK_THAT(rightLog.str(), Catch::Matchers::Contains("No errors detected by derivative checker"));
}

TEST_CASE("an ipopt.opt file in the working directory is not read", "[opt]") {
  namespace fs = std::filesystem;
  const fs::path previous = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / ("pilco_opt_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\nprint_level 12\n";
  fs::current_path(dir);
  MinimiseResult r;
  try {
    r = minimise(rosenbrock, rosenbrockStart(2));
  } catch (...) {
    fs::current_path(previous);
    fs::remove_all(dir);
    throw;
  }
  fs::current_path(previous);
  fs::remove_all(dir);
  CHECK(r.converged);
  CHECK(r.iterations > 1);
}
