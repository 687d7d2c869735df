#pragma once
// Rollouts of a scenario's plant and their trajectory files.
//
// Trajectory file (CSV, see README "File formats"): "#" comment lines (scenario, seed, action
// source, steps), a header, then one row per time step t = 0..T:
//   step, time, <observed full state>, <controls>, latent.<full state>, cost
// where the full state is the plant's ODE states followed by its augmented variables, the
// controls are the action applied from t to t+1 (0 in the last row, where none is applied),
// and cost is the scenario cost of the latent state at t.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "pilco/io/trajectory_file.hpp"
#include "pilco/plant/rollout.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

/// What a rollout applies. Without actions or a policy, actions are uniform in
/// [-max_control, max_control].
struct RolloutRequest {
  std::uint64_t seed = 1;
  Index horizon = 1;
  bool noise = true;
  std::optional<Vec> start;        ///< latent ODE start state; default: drawn from start
  std::optional<Mat> actions;      ///< horizon x controls, replayed
  std::unique_ptr<Policy> policy;  ///< applied at the observed state
  std::string policySource;        ///< for the file's comments
  /// Called before every control step with the step (optional). A NumericalError it throws
  /// ends the rollout there, as a failure of the controller would.
  std::function<void(Index step)> beforeStep;
};

struct ScenarioRollout {
  Rollout rollout;
  Vec start;
  std::uint64_t seed = 1;
  std::string actionSource;  ///< "random", "replayed", "policy <file>"
  Vec startCost;             ///< the cost of the latent start state (1 entry)
};

/// Whether the scenario's plant is an external system (no equations of motion, trials from
/// the system: plant/external_system.hpp).
[[nodiscard]] bool isExternalSystem(const Scenario& scenario);

/// The random actions a random trial with this seed applies: `horizon` rows of controls,
/// uniform in +-learning.random_action_scale x max_control (as runScenarioRollout draws them).
[[nodiscard]] Mat randomActions(const Scenario& scenario, std::uint64_t seed, Index horizon);

/// Where a trajectory has `step` and `time` columns, its rows must be consecutive steps
/// plant.sampling_time apart. Throws InvalidArgument naming `source` and the row.
void requireScenarioTiming(const Scenario& scenario, const TrajectoryTable& table, const std::string& source);

/// A trial recorded on an external system as a rollout: the measured states (the columns
/// named by plant.parameters.state_names, taken as the latent states too, since nothing else is
/// known of them), the controls applied (every row but the last) and the costs. Throws
/// InvalidArgument naming `source` for missing columns, rows beyond the horizon, a timing
/// that is not the scenario's or values no system reports.
[[nodiscard]] ScenarioRollout recordedRollout(const Scenario& scenario, const TrajectoryTable& table,
                                              const std::string& source, Index horizon);

/// Independent random streams of one seed (start state, measurement noise, random actions),
/// so that e.g. turning noise off does not change the random actions.
Rng streamRng(std::uint64_t seed, std::uint64_t stream);

/// Runs the rollout the request describes. Throws InvalidArgument for a start state or
/// action sequence of the wrong size.
ScenarioRollout runScenarioRollout(const Scenario& scenario, const RolloutRequest& request);

/// The trajectory file's table of a rollout.
TrajectoryTable trajectoryTable(const Scenario& scenario, const ScenarioRollout& result);

/// The first `horizon` actions of a CSV table with one column per control (named as the
/// scenario's controls; other columns are ignored). Throws InvalidArgument naming `source`.
Mat actionSequence(const Scenario& scenario, const TrajectoryTable& table,
                   const std::string& source, Index horizon);

}  // namespace pilco
