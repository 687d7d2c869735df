#pragma once
// The scenario costs of the original package, placed into a scenario's own state layout.
// Each geometry is defined over canonical variable names (e.g. the cart-pole's x and theta);
// the scenario may order and name its predicted state as it likes, as long as the variables a
// cost needs are there (and its angles are among indices.angles). The quadratic form and the
// target are moved to the scenario's positions, so the cost is the same function of the state.
#include <memory>
#include <string>
#include <vector>

#include "pilco/cost/cost.hpp"
#include "pilco/scenario/registry.hpp"

namespace pilco {

/// A saturating distance cost given over the canonical state `stateNames` with the angles
/// `angleNames` (Q over [state; sin a; cos a; ...], target over the state), placed into the
/// scenario's state `context`. Throws InvalidArgument naming a variable the cost needs but
/// the scenario lacks.
std::unique_ptr<Cost> placeDistanceCost(const CostContext& context, const std::string& costName,
                                        const std::vector<std::string>& stateNames,
                                        const std::vector<std::string>& angleNames, const Mat& Q,
                                        const Vec& target, std::vector<double> widths,
                                        double exploration);

// `widths`: one or more widths of the saturating cost, whose costs are averaged (the original's
// cost.width vector).
std::unique_ptr<Cost> pendulumDistanceCost(const CostContext& c, double length,
                                           std::vector<double> widths, double exploration);
std::unique_ptr<Cost> cartPoleDistanceCost(const CostContext& c, double poleLength,
                                           std::vector<double> widths, double exploration);
std::unique_ptr<Cost> doublePendulumDistanceCost(const CostContext& c, double l1, double l2,
                                                 std::vector<double> widths, double exploration);
std::unique_ptr<Cost> cartDoublePendulumDistanceCost(const CostContext& c, double l1, double l2,
                                                     std::vector<double> widths, double exploration);
std::unique_ptr<Cost> unicycleDistanceCost(const CostContext& c, double wheelRadius,
                                           double rodLength, std::vector<double> widths,
                                           double exploration);
/// The generic saturating cost: Q and target are given over the scenario's own state.
std::unique_ptr<Cost> saturatingStateCost(const CostContext& c, const Vec& target, const Mat& Q,
                                          std::vector<double> widths, double exploration);

}  // namespace pilco
