// Policy::parameterGradient, the contracted parameter derivatives the reverse-mode gradient of J
// uses, against the contraction of the full dXdp of predict(..., Derivatives::All): linear
// (the default implementation), RBF and squashed policies with one and two outputs on both
// sides of the size from which the RBF policy contracts in its pullback, and an RBF policy whose
// short length-scales take the term-by-term pair sums.
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/policy/policy.hpp"
#include "policy/policy_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

Vec contracted(const Policy& policy, const Vec& m, const Mat& s, const Vec& w) {
  const GaussianMap g = policy.predict(m, s, Derivatives::All);
  const Index E = policy.outputDim(), EE = E * E;
  return g.dMdp.transpose() * w.head(E) + g.dSdp.transpose() * w.segment(E, EE) +
         g.dCdp.transpose() * w.tail(w.size() - E - EE);
}

void checkAgainstFullJacobian(const std::string& name, const Policy& policy, Rng& rng) {
  const Index D = policy.inputDim(), E = policy.outputDim();
  const Vec m = 0.4 * rng.normalVector(D);
  const Mat s = rng.spdMatrix(D, 0.05);
  for (int trial = 0; trial < 3; ++trial) {
    Vec w = rng.normalVector(E + E * E + D * E);
    if (trial == 1) w.segment(E, E * E).setZero();  // the covariance's weights alone, then none
    if (trial == 2) w.head(E).setZero();
    const Vec expected = contracted(policy, m, s, w);
    const Vec got = policy.parameterGradient(m, s, w);
    INFO(name << ", weights " << trial << ": |expected| = " << expected.cwiseAbs().maxCoeff());
    REQUIRE(got.size() == policy.numParams());
    CHECK(expected.cwiseAbs().maxCoeff() > 0);
    CHECK((got - expected).cwiseAbs().maxCoeff() <= 1e-11 * expected.cwiseAbs().maxCoeff());
  }
}

}  // namespace

TEST_CASE("policy parameter gradient equals the contracted parameter Jacobian", "[policy][adjoint]") {
  Rng rng(2718);
  SECTION("linear (the default contraction)") {
    checkAgainstFullJacobian("linear", *randomLinear(rng, 3, 2), rng);
  }
  const Index many = RbfPolicy::kPullbackCentres;
  SECTION("RBF, one and two outputs, contracted in the pullback") {
    const auto one = randomRbf(rng, 5, 1, many);
    const auto two = randomRbf(rng, 5, 2, many + 5);
    REQUIRE(one->contractsInPullback());
    checkAgainstFullJacobian("RBF 1 output", *one, rng);
    checkAgainstFullJacobian("RBF 2 outputs", *two, rng);
  }
  SECTION("RBF below that size: the forward Jacobian") {
    const auto few = randomRbf(rng, 3, 2, 12);
    CHECK_FALSE(few->contractsInPullback());
    checkAgainstFullJacobian("RBF 12 centres", *few, rng);
  }
  SECTION("squashed RBF and linear, one and two outputs") {
    const SquashedPolicy one(randomRbf(rng, 5, 1, many + 10), Vec::Constant(1, 3.0));
    REQUIRE(one.contractsInPullback());
    checkAgainstFullJacobian("squashed RBF 1", one, rng);
    checkAgainstFullJacobian("squashed RBF 2",
                             SquashedPolicy(randomRbf(rng, 5, 2, many), Vec::Constant(2, 2.0)), rng);
    checkAgainstFullJacobian("squashed RBF 2, 10 centres",
                             SquashedPolicy(randomRbf(rng, 4, 2, 10), Vec::Constant(2, 2.0)), rng);
    checkAgainstFullJacobian("squashed linear 2",
                             SquashedPolicy(randomLinear(rng, 4, 2), Vec::Constant(2, 2.0)), rng);
  }
  SECTION("RBF at short and overflowing length-scales (term-by-term pair sums)") {
    auto policy = randomRbf(rng, 4, 2, many);
    Mat hyp = policy->hyp();
    hyp(0, 0) = -4.0;   // short: the separable pair sums would cancel their digits
    hyp(2, 1) = 800.0;  // ell^2 overflows: a kernel constant along that input
    const RbfPolicy extreme(policy->centres(), policy->targets(), hyp);
    REQUIRE(extreme.contractsInPullback());
    checkAgainstFullJacobian("RBF extreme", extreme, rng);
  }
}

TEST_CASE("policy parameter gradient rejects weights of the wrong length", "[policy][adjoint][invalid]") {
  Rng rng(5);
  const auto policy = randomRbf(rng, 3, 1, 5);
  const Vec m = Vec::Zero(3);
  const Mat s = 0.1 * Mat::Identity(3, 3);
  CHECK_THROWS_AS(policy->parameterGradient(m, s, Vec::Zero(4)), InvalidArgument);
  CHECK_THROWS_AS(policy->parameterGradient(Vec::Zero(2), s, Vec::Zero(5)), InvalidArgument);
}
