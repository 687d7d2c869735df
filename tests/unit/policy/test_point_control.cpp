// Policies applied at a known state (Policy::control, pointControl): the mean path, which forms
// no covariance, agrees with the moment-matching path at a point input, and never throws for
// the ill-conditioned squashed RBF networks that policy search produces.
#include <cmath>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/moments/saturation.hpp"
#include "policy/policy_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

/// A squashed RBF policy like a learned one: centres in a tight cloud (the kernel matrix is
/// nearly singular, so the weights beta are large and of both signs), targets of the size of
/// the control range, length-scales from short to long.
std::unique_ptr<SquashedPolicy> illConditionedPolicy(Rng& rng, Index D, Index E, Index n) {
  Mat hyp(D + 2, E);
  for (Index a = 0; a < E; ++a) {
    for (Index d = 0; d < D; ++d) hyp(d, a) = std::log(rng.uniform(0.2, 3.0));
    hyp(D, a) = 0.0;
    hyp(D + 1, a) = std::log(0.01);
  }
  const Mat centres = rng.uniform(0.05, 0.6) * rng.normalMatrix(n, D);
  const Mat targets = rng.uniform(0.5, 6.0) * rng.normalMatrix(n, E);
  auto inner = std::make_unique<RbfPolicy>(centres, targets, hyp);
  Vec maxU(E);
  for (Index e = 0; e < E; ++e) maxU(e) = rng.uniform(1.0, 10.0);
  return std::make_unique<SquashedPolicy>(std::move(inner), maxU);
}

std::vector<Index> allOutputs(Index E) {
  std::vector<Index> idx;
  for (Index e = 0; e < E; ++e) idx.push_back(e);
  return idx;
}

}  // namespace

TEST_CASE("point control: random squashed RBF policies never throw at point states", "[policy][point]") {
  Rng rng(20261217);
  const Index D = 6;
  struct Size {
    Index outputs, basisFunctions;
  };
  for (const Size size : {Size{1, 100}, Size{2, 200}}) {
    for (int k = 0; k < 6; ++k) {
      const auto policy = illConditionedPolicy(rng, D, size.outputs, size.basisFunctions);
      const auto& rbf = dynamic_cast<const RbfPolicy&>(policy->inner());
      for (int j = 0; j < 40; ++j) {
        const Vec x = rng.uniform(0.2, 2.0) * rng.normalVector(D);
        INFO(size.outputs << " outputs, " << size.basisFunctions << " basis functions, policy " << k
                          << ", state " << j);
        Policy::PointControl u;
        REQUIRE_NOTHROW(u = policy->pointControl(x));
        REQUIRE(u.mean.allFinite());
        CHECK((u.mean.array().abs() <= policy->maxU().array() + 1e-12).all());
        // The moment-matching path at a point input (covariance zero or tiny) repairs the
        // rounding of its output covariance instead of rejecting it.
        GaussianMap g;
        REQUIRE_NOTHROW(g = policy->predict(x, Mat::Zero(D, D)));
        REQUIRE_NOTHROW(policy->predict(x, 1e-10 * Mat::Identity(D, D), Derivatives::All));
        // Both paths agree: E[sat(v)] for v ~ N(pi(x), 1e-6), up to the rounding of the sum
        // pi(x) = sum_p beta_p k(x, c_p), whose terms are large and cancel.
        const GpPredictor network(rbf.model(), GpKind::MeanOnly);
        double terms = 0;
        for (const auto& o : network.outputs()) {
          Vec h(D + 1);
          h << o.logEll, o.logSf;
          terms = std::max(terms, (seArdKernel(x.transpose(), o.centres, h).cwiseAbs() * o.beta.cwiseAbs())(0, 0));
        }
        CHECK((g.M - u.mean).cwiseAbs().maxCoeff() <= 1e-10 * (1 + terms) * policy->maxU().maxCoeff());
        // The inner network's value is the GP mean at x.
        const Vec v = rbf.pointControl(x).mean;
        const Vec gpMean = network.mean(x.transpose()).row(0).transpose();
        CHECK((v - gpMean).cwiseAbs().maxCoeff() == 0.0);
      }
    }
  }
}

TEST_CASE("point control: the saturated mean and variance are the moments of sat(v) for Gaussian v", "[policy][point]") {
  Rng rng(7);
  for (int k = 0; k < 20; ++k) {
    const Index D = 3, E = 2;
    // A linear inner policy has no variance at a point; the RBF one has 1e-6 per output.
    auto linear = std::make_unique<LinearPolicy>(2.0 * rng.normalMatrix(E, D), rng.normalVector(E));
    const Vec maxU = (Vec(E) << rng.uniform(0.5, 5), rng.uniform(0.5, 5)).finished();
    const Vec x = rng.normalVector(D);
    const Vec v = linear->control(x);
    const SquashedPolicy squashedLinear(linear->clone(), maxU);
    const Policy::PointControl ul = squashedLinear.pointControl(x);
    CHECK((ul.mean - saturatePoint(v, maxU)).cwiseAbs().maxCoeff() <= 1e-13);
    CHECK(ul.variance.cwiseAbs().maxCoeff() <= 1e-12);

    const SquashedPolicy squashedRbf(randomRbf(rng, D, E, 10), maxU);
    const Vec mu = squashedRbf.inner().control(x);
    // The closed form against the moment-matched saturation of N(mu, 1e-6 I).
    const GaussianMap sat = saturate(mu, kMeanOnlyVariance * Mat::Identity(E, E), allOutputs(E), maxU);
    const Policy::PointControl u = squashedRbf.pointControl(x);
    CHECK((u.mean - sat.M).cwiseAbs().maxCoeff() <= 1e-12);
    CHECK((u.variance - sat.S.diagonal()).cwiseAbs().maxCoeff() <= 1e-12);
  }
}
