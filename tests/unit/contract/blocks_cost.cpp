// Blocks of the cost module for the finite-difference contract: every cost as a block with
// M = [L], S = [[V]], C (empty for DistanceCost) at random Gaussian states (seeded).
#include "contract/blocks.hpp"

#include <limits>
#include <memory>
#include <numbers>

#include "cost/cost_testing.hpp"
#include "pilco/core/random.hpp"
#include "pilco/cost/basic_costs.hpp"
#include "pilco/cost/composite_costs.hpp"
#include "pilco/cost/distance_cost.hpp"

namespace pilco::test {
namespace {

BlockCase costCase(const std::string& name, std::shared_ptr<const Cost> cost, Vec m, Mat s) {
  return {name, costBlock(std::move(cost)), std::move(m), std::move(s), Vec()};
}

}  // namespace

std::vector<BlockCase> costBlocks() {
  Rng rng(777);
  const double pi = std::numbers::pi;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<BlockCase> out;

  out.push_back(costCase("lossSat D4",
                         std::make_shared<SaturatingCost>(rng.spdMatrix(4), rng.normalVector(4)),
                         0.5 * rng.normalVector(4), rng.spdMatrix(4, 0.3)));
  Mat singular = Mat::Zero(4, 4);
  singular.topLeftCorner(2, 2) = rng.spdMatrix(2);
  out.push_back(costCase("lossSat D4 singular W",
                         std::make_shared<SaturatingCost>(singular, rng.normalVector(4)),
                         0.5 * rng.normalVector(4), rng.spdMatrix(4, 0.3)));
  out.push_back(costCase("lossQuad D3 non-symmetric W",
                         std::make_shared<QuadraticCost>(rng.normalMatrix(3, 3), rng.normalVector(3)),
                         rng.normalVector(3), rng.spdMatrix(3, 0.5)));
  out.push_back(costCase("lossHinge two corners", std::make_shared<HingeCost>(1.2, -0.5, 0.7),
                         Vec::Constant(1, 0.1), Mat::Constant(1, 1, 0.4)));
  out.push_back(costCase("lossHinge one-sided", std::make_shared<HingeCost>(0.8, -inf, 0.2),
                         Vec::Constant(1, 0.5), Mat::Constant(1, 1, 0.3)));
  out.push_back(costCase("lossLin D3",
                         std::make_shared<LinearCost>(rng.normalVector(3), rng.normalVector(3)),
                         rng.normalVector(3), rng.spdMatrix(3)));
  out.push_back(costCase("loss_cp",
                         std::make_shared<DistanceCost>((Vec(4) << 0.0, 0.0, 0.0, pi).finished(),
                                                        std::vector<Index>{3},
                                                        DistanceCost::cartPoleQ(0.5),
                                                        std::vector<double>{0.25}),
                         (Vec(4) << 0.1, -0.2, 0.3, 2.8).finished(), rng.spdMatrix(4, 0.02)));
  out.push_back(costCase("loss_cp widths and exploration",
                         std::make_shared<DistanceCost>((Vec(4) << 0.0, 0.0, 0.0, pi).finished(),
                                                        std::vector<Index>{3},
                                                        DistanceCost::cartPoleQ(0.5),
                                                        std::vector<double>{0.25, 0.8}, -0.3),
                         0.5 * rng.normalVector(4), rng.spdMatrix(4, 0.1)));
  out.push_back(costCase("loss_pendulum",
                         std::make_shared<DistanceCost>((Vec(2) << 0.0, pi).finished(),
                                                        std::vector<Index>{1},
                                                        DistanceCost::pendulumQ(1.0),
                                                        std::vector<double>{0.5}),
                         (Vec(2) << 0.7, 2.4).finished(), rng.spdMatrix(2, 0.1)));
  out.push_back(costCase("loss_pendubot / loss_dp",
                         std::make_shared<DistanceCost>(Vec::Zero(4), std::vector<Index>{2, 3},
                                                        DistanceCost::doublePendulumQ(0.5, 0.5),
                                                        std::vector<double>{0.25, 0.5}, -0.2),
                         (Vec(4) << 0.3, -0.5, 0.4, -0.2).finished(), rng.spdMatrix(4, 0.05)));
  out.push_back(costCase("loss_cdp",
                         std::make_shared<DistanceCost>(Vec::Zero(6), std::vector<Index>{4, 5},
                                                        DistanceCost::cartDoublePendulumQ(1.0, 1.0),
                                                        std::vector<double>{0.5}),
                         (Vec(6) << 0.2, 0.1, -0.3, 0.4, 0.5, -0.4).finished(),
                         rng.spdMatrix(6, 0.05)));
  out.push_back(costCase("loss_unicycle",
                         std::make_shared<const DistanceCost>(DistanceCost::unicycle(0.22, 0.81)),
                         0.4 * rng.normalVector(10), rng.spdMatrix(10, 0.05)));
  // Composite costs, with their own draws (the points above stay as they were).
  Rng own(778);
  out.push_back(costCase("hinge of variable 3 of 4 (SelectedCost)",
                         std::make_shared<SelectedCost>(std::make_shared<HingeCost>(0.9, -0.4, 0.3),
                                                        std::vector<Index>{2}, 4),
                         0.5 * own.normalVector(4), own.spdMatrix(4, 0.3)));
  out.push_back(costCase("lossQuad of variables 4, 1 of 5 (SelectedCost)",
                         std::make_shared<SelectedCost>(
                             std::make_shared<QuadraticCost>(own.normalMatrix(2, 2), own.normalVector(2)),
                             std::vector<Index>{3, 0}, 5),
                         own.normalVector(5), own.spdMatrix(5, 0.4)));
  out.push_back(costCase("lossQuad with exploration (ExploringCost)",
                         std::make_shared<ExploringCost>(
                             std::make_shared<QuadraticCost>(own.spdMatrix(3), own.normalVector(3)), -0.4),
                         own.normalVector(3), own.spdMatrix(3, 0.5)));
  out.push_back(costCase("lossAdd of quadratic, hinge and linear (SumCost)",
                         std::make_shared<SumCost>(std::vector<std::shared_ptr<const Cost>>{
                             std::make_shared<QuadraticCost>(own.spdMatrix(3), own.normalVector(3)),
                             std::make_shared<SelectedCost>(std::make_shared<HingeCost>(0.7, -0.3, 0.2),
                                                            std::vector<Index>{1}, 3),
                             std::make_shared<LinearCost>(own.normalVector(3), own.normalVector(3))}),
                         0.5 * own.normalVector(3), own.spdMatrix(3, 0.4)));
  return out;
}

}  // namespace pilco::test
