#include "pilco/learn/trial_outcome.hpp"

#include <cmath>

namespace pilco {

TrialOutcome assessTrial(const Scenario& scenario, const ScenarioRollout& trial) {
  const Rollout& r = trial.rollout;
  const Index H = scenario.learning.horizon;
  const double gamma = scenario.costBlock["discount"].as<double>();
  const double dt = scenario.simulator.dt;
  const SuccessCriterion& success = scenario.learning.success;

  TrialOutcome out;
  out.steps = r.steps;
  out.finalCost = r.steps > 0 ? r.cost(r.steps - 1) : trial.startCost(0);
  bool below = !r.stoppedByConstraint && r.steps == H;
  // Steps t with t dt >= H dt - over_last (a little slack for the rounding of t dt).
  const double firstTime = static_cast<double>(H) * dt - success.overLast - 1e-9 * dt;
  double discount = 1.0;
  for (Index t = 1; t <= H; ++t) {
    discount *= gamma;
    const double c = t <= r.steps ? r.cost(t - 1) : out.finalCost;
    out.realCost += discount * c;
    if (static_cast<double>(t) * dt >= firstTime && !(c < success.costBelow)) below = false;
  }
  out.solved = below;
  return out;
}

}  // namespace pilco
