#include "pilco/scenario/cost_geometry.hpp"

#include <algorithm>
#include <numbers>

#include "pilco/core/error.hpp"
#include "pilco/cost/distance_cost.hpp"

namespace pilco {

namespace {

std::vector<std::string> augmentedNames(const std::vector<std::string>& state,
                                        const std::vector<std::string>& angles) {
  std::vector<std::string> names = state;
  for (const auto& a : angles) {
    names.push_back("sin(" + a + ")");
    names.push_back("cos(" + a + ")");
  }
  return names;
}

Index position(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<Index>(it - names.begin());
}

std::vector<Index> angleIndices(const CostContext& c) {
  std::vector<Index> out;
  for (const auto& a : c.angleNames) {
    const Index i = position(c.stateNames, a);
    if (i < 0) throw InvalidArgument("cost: angle '" + a + "' is not a state variable");
    out.push_back(i);
  }
  return out;
}

}  // namespace

std::unique_ptr<Cost> placeDistanceCost(const CostContext& context, const std::string& costName,
                                        const std::vector<std::string>& stateNames,
                                        const std::vector<std::string>& angleNames, const Mat& Q,
                                        const Vec& target, std::vector<double> widths,
                                        double exploration) {
  const auto canonical = augmentedNames(stateNames, angleNames);
  const auto scenario = augmentedNames(context.stateNames, context.angleNames);
  if (Q.rows() != static_cast<Index>(canonical.size()) || Q.cols() != Q.rows()) {
    throw InvalidArgument("cost '" + costName + "': internal geometry has the wrong size");
  }
  const Index d = static_cast<Index>(context.stateNames.size());
  Mat placedQ = Mat::Zero(static_cast<Index>(scenario.size()), static_cast<Index>(scenario.size()));
  Vec placedTarget = Vec::Zero(d);
  std::vector<Index> where(canonical.size(), -1);
  for (std::size_t i = 0; i < canonical.size(); ++i) {
    if (Q.row(static_cast<Index>(i)).isZero(0.0)) continue;  // the cost does not depend on it
    where[i] = position(scenario, canonical[i]);
    if (where[i] < 0) {
      const std::string& name = canonical[i];
      const bool trig = i >= stateNames.size();
      const std::string variable = trig ? name.substr(4, name.size() - 5) : name;
      throw InvalidArgument("cost '" + costName + "' needs the variable '" + variable + "' in " +
                            (trig ? "indices.angles (and indices.state)" : "indices.state"));
    }
  }
  for (std::size_t i = 0; i < canonical.size(); ++i) {
    for (std::size_t j = 0; j < canonical.size(); ++j) {
      if (where[i] >= 0 && where[j] >= 0) {
        placedQ(where[i], where[j]) = Q(static_cast<Index>(i), static_cast<Index>(j));
      }
    }
  }
  for (std::size_t k = 0; k < stateNames.size(); ++k) {
    const Index p = position(context.stateNames, stateNames[k]);
    if (p >= 0) placedTarget(p) = target(static_cast<Index>(k));
  }
  return std::make_unique<DistanceCost>(placedTarget, angleIndices(context), placedQ,
                                        std::move(widths), exploration);
}

std::unique_ptr<Cost> pendulumDistanceCost(const CostContext& c, double length, std::vector<double> widths,
                                           double exploration) {
  Vec target(2);
  target << 0.0, std::numbers::pi;
  return placeDistanceCost(c, "pendulum_distance", {"dtheta", "theta"}, {"theta"},
                           DistanceCost::pendulumQ(length), target, std::move(widths), exploration);
}

std::unique_ptr<Cost> cartPoleDistanceCost(const CostContext& c, double poleLength, std::vector<double> widths,
                                           double exploration) {
  Vec target(4);
  target << 0.0, 0.0, 0.0, std::numbers::pi;
  return placeDistanceCost(c, "cart_pole_distance", {"x", "v", "dtheta", "theta"}, {"theta"},
                           DistanceCost::cartPoleQ(poleLength), target, std::move(widths), exploration);
}

std::unique_ptr<Cost> doublePendulumDistanceCost(const CostContext& c, double l1, double l2,
                                                 std::vector<double> widths, double exploration) {
  return placeDistanceCost(c, "double_pendulum_distance", {"dtheta1", "dtheta2", "theta1", "theta2"},
                           {"theta1", "theta2"}, DistanceCost::doublePendulumQ(l1, l2),
                           Vec::Zero(4), std::move(widths), exploration);
}

std::unique_ptr<Cost> cartDoublePendulumDistanceCost(const CostContext& c, double l1, double l2,
                                                     std::vector<double> widths, double exploration) {
  return placeDistanceCost(c, "cart_double_pendulum_distance",
                           {"x", "v", "dtheta1", "dtheta2", "theta1", "theta2"},
                           {"theta1", "theta2"}, DistanceCost::cartDoublePendulumQ(l1, l2),
                           Vec::Zero(6), std::move(widths), exploration);
}

std::unique_ptr<Cost> unicycleDistanceCost(const CostContext& c, double wheelRadius,
                                           double rodLength, std::vector<double> widths,
                                           double exploration) {
  // The original's cost is defined on a fixed 10-D state; select it from the scenario's.
  const std::vector<std::string> canonical{"dtheta", "dphi", "dpsiw", "dpsif", "dpsit",
                                           "xc",     "yc",   "theta", "phi",   "psif"};
  const Mat map = DistanceCost::unicycleMap();
  const std::vector<std::string> used{"xc", "yc", "theta", "phi", "psif"};
  Mat select = Mat::Zero(static_cast<Index>(canonical.size()), static_cast<Index>(c.stateNames.size()));
  for (std::size_t k = 0; k < canonical.size(); ++k) {
    const Index p = position(c.stateNames, canonical[k]);
    if (p >= 0) {
      select(static_cast<Index>(k), p) = 1.0;
    } else if (std::find(used.begin(), used.end(), canonical[k]) != used.end()) {
      throw InvalidArgument("cost 'unicycle_distance' needs the variable '" + canonical[k] +
                            "' in indices.state");
    }
  }
  // Angles of y = map x: roll, roll + pitch, pitch - roll, pitch (DistanceCost::unicycle).
  const std::vector<Index> angles = DistanceCost::unicycleAngles();
  return std::make_unique<DistanceCost>(DistanceCost::onLinearMap(
      map * select, Vec::Zero(map.rows()), angles, DistanceCost::unicycleQ(wheelRadius, rodLength),
      std::move(widths), exploration));
}

std::unique_ptr<Cost> saturatingStateCost(const CostContext& c, const Vec& target, const Mat& Q,
                                          std::vector<double> widths, double exploration) {
  const Index d = static_cast<Index>(c.stateNames.size());
  const Index j = d + 2 * static_cast<Index>(c.angleNames.size());
  if (target.size() != d) {
    throw InvalidArgument("cost.target has " + std::to_string(target.size()) +
                          " entries, expected " + std::to_string(d) + " (one per indices.state variable)");
  }
  if (Q.rows() != j || Q.cols() != j) {
    throw InvalidArgument("cost.weights is " + std::to_string(Q.rows()) + " x " +
                          std::to_string(Q.cols()) + ", expected " + std::to_string(j) + " x " +
                          std::to_string(j) + " (the state and sin, cos of each angle)");
  }
  return std::make_unique<DistanceCost>(target, angleIndices(c), Q, std::move(widths),
                                        exploration);
}

}  // namespace pilco
