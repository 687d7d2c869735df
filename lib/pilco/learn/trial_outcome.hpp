#pragma once
// What a trial on the plant achieved: the cost it incurred and whether it solved the task.
//
//   real cost  sum_{t=1}^{H} gamma^t c(z_t) over the latent (noise-free) states z_t, comparable
//              with the predicted J; when a state constraint ended the rollout at step T < H,
//              the remaining steps are charged the cost of the state where it stopped
//   solved     no constraint ended the rollout, and c(z_t) < success.cost_below at every step t
//              (t >= 1) in the last success.over_last seconds of the horizon
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/trajectory.hpp"

namespace pilco {

struct TrialOutcome {
  double realCost = 0;
  double finalCost = 0;  ///< c(z_T) of the last state reached
  Index steps = 0;
  bool solved = false;
};

/// What judging a trial needs from a scenario.
struct TrialScoring {
  Index horizon = 0;    ///< H, learning.horizon
  double discount = 1;  ///< gamma, cost.discount
  double dt = 0;        ///< the sampling interval, simulator.dt
  SuccessCriterion success;
};

/// The scenario's learning.horizon, cost.discount, simulator.dt and learning.success.
[[nodiscard]] TrialScoring trialScoring(const Scenario& scenario);

[[nodiscard]] TrialOutcome assessTrial(const TrialScoring& scoring, const ScenarioRollout& trial);

/// The cost of the latent state at every step t = 0..H: c(z_0) .. c(z_T), then c(z_T) again for
/// the steps a constraint cut off.
[[nodiscard]] Vec stepCosts(Index horizon, const ScenarioRollout& trial);

}  // namespace pilco
