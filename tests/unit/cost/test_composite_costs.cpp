// Costs built from costs: a cost of some of the state's variables and the UCB exploration
// term, against Monte-Carlo sampling and the inner costs. (Their derivatives are in the
// finite-difference contract, tests/unit/contract/blocks_cost.cpp.)
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "cost/cost_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/cost/basic_costs.hpp"
#include "pilco/cost/composite_costs.hpp"

using namespace pilco;
using namespace pilco::test;

TEST_CASE("a cost of some variables has the moments and C of Monte-Carlo sampling", "[cost][composite]") {
  Rng rng(41);
  auto hinge = std::make_shared<HingeCost>(1.3, -0.2, 0.4);
  const SelectedCost selected(hinge, {1}, 3);
  const Vec m = 0.4 * rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.5);
  const CostMoments c = selected.evaluate(m, s);
  // The same as the inner cost at the variable's marginal.
  const CostMoments inner = hinge->evaluate(Vec::Constant(1, m(1)), Mat::Constant(1, 1, s(1, 1)));
  CHECK(c.L == inner.L);
  CHECK(c.S == inner.S);
  // C = s^{-1} cov(x, c) over all three variables, by sampling.
  const CostSamples mc = sampleCost([&](const Vec& x) { return selected.pointCost(x); }, m, s, 400000, 7);
  CHECK(c.L == Approx(mc.mean).margin(5 * mc.meanSe));
  CHECK(c.S == Approx(mc.var).margin(5 * mc.varSe));
  REQUIRE(c.C.size() == 3);
  for (Index i = 0; i < 3; ++i) {
    INFO("C(" << i << ") = " << c.C(i) << ", sampled " << mc.c(i) << " +- " << mc.cSe(i));
    CHECK(c.C(i) == Approx(mc.c(i)).margin(5 * mc.cSe(i)));
  }
  CHECK(c.C(0) == 0.0);  // the hinge does not depend on the other variables
}

TEST_CASE("the exploration term adds kappa sqrt(V[c]) and nothing else", "[cost][composite]") {
  Rng rng(42);
  auto quad = std::make_shared<QuadraticCost>(rng.spdMatrix(2), rng.normalVector(2));
  const Vec m = rng.normalVector(2);
  const Mat s = rng.spdMatrix(2, 0.3);
  const CostMoments plain = quad->evaluate(m, s);
  const CostMoments explore = ExploringCost(quad, -0.5).evaluate(m, s);
  CHECK(explore.L == Approx(plain.L - 0.5 * std::sqrt(plain.S)).epsilon(1e-14));
  CHECK(explore.S == plain.S);
  CHECK(explore.C == plain.C);
  // A known state has no spread: the term vanishes.
  CHECK(ExploringCost(quad, -0.5).pointCost(m) == quad->pointCost(m));
}

TEST_CASE("a sum of costs adds their moments; for linear parts its variance is exact", "[cost][composite]") {
  Rng rng(43);
  auto a = std::make_shared<LinearCost>(rng.normalVector(3), rng.normalVector(3));
  auto b = std::make_shared<LinearCost>(rng.normalVector(3), rng.normalVector(3));
  auto q = std::make_shared<QuadraticCost>(rng.spdMatrix(3), rng.normalVector(3));
  const Vec m = rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.5);
  const SumCost linear({a, b});
  const CostMoments c = linear.evaluate(m, s);
  const CostSamples mc = sampleCost([&](const Vec& x) { return linear.pointCost(x); }, m, s, 200000, 9);
  CHECK(c.L == Approx(a->evaluate(m, s).L + b->evaluate(m, s).L).epsilon(1e-14));
  CHECK(c.L == Approx(mc.mean).margin(5 * mc.meanSe));
  CHECK(c.S == Approx(mc.var).margin(5 * mc.varSe));
  for (Index i = 0; i < 3; ++i) CHECK(c.C(i) == Approx(mc.c(i)).margin(5 * mc.cSe(i)));
  // With a non-linear part the expected cost is still the exact sum.
  const SumCost mixed({a, q});
  CHECK(mixed.evaluate(m, s).L == Approx(a->evaluate(m, s).L + q->evaluate(m, s).L).epsilon(1e-14));
  CHECK(mixed.evaluate(m, s).S >= 0.0);
  CHECK(mixed.pointCost(m) == Approx(a->pointCost(m) + q->pointCost(m)).epsilon(1e-14));
}

TEST_CASE("composite costs refuse what they cannot be", "[cost][composite][invalid]") {
  auto hinge = std::make_shared<HingeCost>(1.0, 0.0, 1.0);
  CHECK_THROWS_AS(SelectedCost(hinge, {0, 1}, 3), InvalidArgument);  // 2 indices, a 1-variable cost
  CHECK_THROWS_AS(SelectedCost(hinge, {3}, 3), InvalidArgument);
  CHECK_THROWS_AS(SelectedCost(nullptr, {0}, 3), InvalidArgument);
  CHECK_THROWS_AS(ExploringCost(hinge, std::nan("")), InvalidArgument);
  CHECK_THROWS_AS(SumCost({}), InvalidArgument);
  CHECK_THROWS_AS(SumCost({hinge, std::make_shared<LinearCost>(Vec::Ones(2), Vec::Zero(2))}), InvalidArgument);
}
