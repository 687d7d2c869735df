// Blocks of the policy module for the finite-difference contract: the linear policy, the RBF
// policy and both squashed by the saturation, each as a function of (m, s, p) with p the
// policy parameters in their documented order.
#include "contract/blocks.hpp"

#include "pilco/core/random.hpp"
#include "policy/policy_testing.hpp"

namespace pilco::test {
namespace {

BlockCase policyCase(const std::string& name, Rng& rng, const Policy& policy, double spread) {
  const Index D = policy.inputDim();
  return {name, policyBlock(policy), 0.5 * rng.normalVector(D), rng.spdMatrix(D, spread),
          policy.params()};
}

}  // namespace

std::vector<BlockCase> policyBlocks() {
  Rng rng(20240612);
  std::vector<BlockCase> out;
  out.push_back(policyCase("conlin D4 E2", rng, *randomLinear(rng, 4, 2), 0.5));
  out.push_back(policyCase("congp D3 E2 n8", rng, *randomRbf(rng, 3, 2, 8), 0.3));
  out.push_back(policyCase("conCat(conlin, gSat) D3 E2", rng,
                           SquashedPolicy(randomLinear(rng, 3, 2), (Vec(2) << 2.0, 0.5).finished()),
                           0.2));
  out.push_back(policyCase("conCat(congp, gSat) D5 E1 n10", rng,
                           SquashedPolicy(randomRbf(rng, 5, 1, 10), Vec::Constant(1, 10.0)), 0.2));
  out.push_back(policyCase("conCat(congp, gSat) D4 E3 n9", rng,
                           SquashedPolicy(randomRbf(rng, 4, 3, 9), (Vec(3) << 1.0, 2.5, 4.0).finished()),
                           0.2));
  return out;
}

}  // namespace pilco::test
