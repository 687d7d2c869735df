#include "pilco/learn/trial_outcome.hpp"

#include <algorithm>
#include <cmath>

namespace pilco {

TrialScoring trialScoring(const Scenario& scenario) {
  return {scenario.learning.horizon, scenario.cost.discount, scenario.simulator.dt, scenario.learning.success};
}

Vec stepCosts(Index horizon, const ScenarioRollout& trial) {
  const Rollout& r = trial.rollout;
  const Index H = horizon;
  Vec c(H + 1);
  c(0) = trial.startCost(0);
  for (Index t = 1; t <= H; ++t) c(t) = t <= r.steps ? r.cost(t - 1) : c(t - 1);
  return c;
}

TrialOutcome assessTrial(const TrialScoring& scoring, const ScenarioRollout& trial) {
  const Rollout& r = trial.rollout;
  const Index H = scoring.horizon;
  const double gamma = scoring.discount;
  const double dt = scoring.dt;
  const SuccessCriterion& success = scoring.success;
  const Vec costs = stepCosts(H, trial);

  TrialOutcome out;
  out.steps = r.steps;
  out.finalCost = costs(std::min(r.steps, H));
  bool below = !r.stoppedByConstraint && r.failure.empty() && r.steps == H;
  // Steps t with t dt >= H dt - over_last (a little slack for the rounding of t dt).
  const double firstTime = static_cast<double>(H) * dt - success.overLast - 1e-9 * dt;
  double discount = 1.0;
  for (Index t = 1; t <= H; ++t) {
    discount *= gamma;
    const double c = costs(t);
    out.realCost += discount * c;
    if (static_cast<double>(t) * dt < firstTime || !below) continue;
    if (!(c < success.costBelow)) below = false;
    for (const StateBound& b : success.states) {
      const double x = r.latent(t, b.state);
      if (!(x >= b.lower && x <= b.upper)) below = false;
    }
  }
  out.solved = below;
  return out;
}

}  // namespace pilco
