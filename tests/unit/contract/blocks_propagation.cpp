// One propagation step and the horizon value for the finite-difference contract, on random
// cart-pole-sized problems (angle augmentation, squashed RBF policy, GP dynamics).
#include <memory>

#include "contract/blocks.hpp"
#include "gp/gp_fixtures.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/propagation/value.hpp"

namespace pilco::test {

namespace {

struct Pipeline {
  StateLayout layout;
  std::shared_ptr<GpPredictor> gp;
  std::shared_ptr<Policy> policy;
  std::shared_ptr<Cost> cost;
};

// State (x, v, dtheta, theta) with theta an angle, as the cart-pole.
Pipeline randomPipeline(Rng& rng, Index n, Index basis, GpKind kind, Index inducing) {
  Pipeline p;
  p.layout.stateDim = 4;
  p.layout.angles = {3};
  p.layout.policyInputs = {0, 1, 2, 4, 5};
  p.layout.dynamicsInputs = {0, 1, 2, 4, 5};
  p.layout.differenceTargets = {0, 1, 2, 3};
  GpModel model = randomGpModel(rng, n, 6, 4, inducing);
  model.targets *= 0.3;
  p.gp = std::make_shared<GpPredictor>(model, kind);
  Mat hyp = Mat::Zero(7, 1);
  for (Index i = 0; i < 5; ++i) hyp(i) = std::log(0.7 + 0.5 * rng.uniform());
  p.policy = std::make_shared<SquashedPolicy>(
      std::make_unique<RbfPolicy>(0.5 * rng.normalMatrix(basis, 5), rng.normalMatrix(basis, 1), hyp),
      Vec::Constant(1, 3.0));
  p.cost = std::make_shared<DistanceCost>((Vec(4) << 0, 0, 0, M_PI).finished(), std::vector<Index>{3},
                                          DistanceCost::cartPoleQ(0.5), std::vector<double>{0.25, 1.0}, -0.2);
  return p;
}

BlockCase stepBlock(const std::string& name, const Pipeline& p, Rng& rng) {
  BlockCase b;
  b.name = name;
  b.m = 0.3 * rng.normalVector(4);
  b.s = rng.spdMatrix(4, 0.05);
  b.p = p.policy->params();
  b.eval = [p](const Vec& m, const Mat& s, const Vec& params, bool d) {
    auto policy = p.policy->clone();
    policy->setParams(params);
    return asGaussianMap(propagate(m, s, p.layout, *p.gp, *policy, d ? Derivatives::All : Derivatives::None));
  };
  return b;
}

// The value has no input distribution of its own here: J as a function of the parameters.
BlockCase valueBlock(const std::string& name, const Pipeline& p, Rng& rng, int horizon, double gamma) {
  const Vec m0 = 0.1 * rng.normalVector(4);
  const Mat S0 = rng.spdMatrix(4, 0.01);
  BlockCase b;
  b.name = name;
  b.m = Vec(0);
  b.s = Mat(0, 0);
  b.p = p.policy->params();
  b.tolerance = 1e-5;
  b.eval = [p, m0, S0, horizon, gamma](const Vec&, const Mat&, const Vec& params, bool d) {
    auto policy = p.policy->clone();
    policy->setParams(params);
    const ValueResult r = value(m0, S0, p.layout, *p.gp, *policy, *p.cost, horizon, gamma, d);
    GaussianMap g;
    g.M = Vec::Constant(1, r.J);
    if (d) g.dMdp = r.dJdp.transpose();
    return g;
  };
  return b;
}

}  // namespace

std::vector<BlockCase> propagationBlocks() {
  Rng rng(99);
  std::vector<BlockCase> out;
  const Pipeline full = randomPipeline(rng, 20, 4, GpKind::Full, 0);
  const Pipeline sparse = randomPipeline(rng, 30, 4, GpKind::Sparse, 8);
  out.push_back(stepBlock("propagate one step (full GP, squashed RBF policy)", full, rng));
  out.push_back(stepBlock("propagate one step (FITC GP, squashed RBF policy)", sparse, rng));
  out.push_back(valueBlock("value over H = 3 (full GP, UCB cost, gamma 0.9)", full, rng, 3, 0.9));
  out.push_back(valueBlock("value over H = 3 (FITC GP)", sparse, rng, 3, 1.0));
  return out;
}

std::vector<BlockCase> allBlocks() {
  std::vector<BlockCase> all;
  for (auto list : {momentBlocks, costBlocks, gpBlocks, policyBlocks, propagationBlocks}) {
    auto part = list();
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

}  // namespace pilco::test
