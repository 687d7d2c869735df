#pragma once
// Building the original package's cart-pole / pendulum pipelines from reference cases.
#include <memory>

#include "gp/gp_fixtures.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/propagation/propagate.hpp"
#include "support/reference.hpp"

namespace pilco::test {

/// The plant's index sets (angi, poli, dyni, difi, dyno) as a StateLayout.
inline StateLayout layoutFromReference(const YAML::Node& plant) {
  StateLayout layout;
  layout.stateDim = static_cast<Index>(indices(plant["dyno"]).size());
  layout.angles = indices(plant["angi"]);
  layout.policyInputs = indices(plant["poli"]);
  layout.dynamicsInputs = indices(plant["dyni"]);
  layout.differenceTargets = indices(plant["difi"]);
  return layout;
}

/// conCat(congp, gSat) with the policy struct's p = {inputs, targets, hyp} and maxU.
inline std::unique_ptr<Policy> squashedRbfFromReference(const YAML::Node& p, const YAML::Node& maxU) {
  Mat targets = matrix(p["targets"]);
  const Mat inputs = matrix(p["inputs"]);
  if (targets.rows() != inputs.rows()) targets.transposeInPlace();
  auto rbf = std::make_unique<RbfPolicy>(inputs, targets, matrix(p["hyp"]));
  return std::make_unique<SquashedPolicy>(std::move(rbf), vector(maxU));
}

/// loss_cp or loss_pendulum from the settings' cost struct.
inline std::unique_ptr<Cost> distanceCostFromReference(const YAML::Node& cost) {
  const std::string fcn = cost["fcn"].as<std::string>();
  const double length = number(cost["p"]);
  std::vector<double> widths;
  const Vec w = vector(cost["width"]);
  for (Index i = 0; i < w.size(); ++i) widths.push_back(w(i));
  const Mat Q = fcn == "loss_cp" ? DistanceCost::cartPoleQ(length) : DistanceCost::pendulumQ(length);
  return std::make_unique<DistanceCost>(vector(cost["target"]), indices(cost["angle"]), Q, widths,
                                        number(cost["expl"]));
}

inline GpKind kindFromReference(const YAML::Node& dynmodel) {
  return dynmodel["fcn"].as<std::string>().rfind("gp1", 0) == 0 ? GpKind::Sparse : GpKind::Full;
}

}  // namespace pilco::test
