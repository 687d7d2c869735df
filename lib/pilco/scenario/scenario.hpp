#pragma once
// A scenario: one YAML file describing a learning task (see README, "Scenario files").
//
//   name, seed                 identification and the seed of every random draw
//   plant                      the system: type, physical parameters, sampling time, control
//                              hold, ODE tolerances, measurement noise, state constraints
//   indices                    the state variables by name: which are predicted by the
//                              dynamics model (and seen by the cost), which are angles, which
//                              feed the dynamics model and the policy, which are learned as
//                              differences
//   start                      the start distribution over the plant's ODE states
//   policy, cost, dynmodel     components chosen by `type:` (see `pilco list`)
//   learning                   horizon, number of random rollouts and iterations, optimiser
//
// Loading is strict: the file is validated against scenarioSpec() (which is also the JSON
// Schema in schemas/), then every cross-reference and dimension is checked against the plant.
// Every error names the file, line, column and field.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pilco/core/random.hpp"
#include "pilco/cost/cost.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/plant/dynamics.hpp"
#include "pilco/plant/rollout.hpp"
#include "pilco/plant/simulator.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/propagation/propagate.hpp"
#include "pilco/scenario/registry.hpp"

namespace pilco {

struct OptimiserSettings {
  Index maxIterations = 150;
  Index maxEvaluations = 0;            ///< 0: maxIterations x evaluationsPerIteration
  double tolerance = 1e-6;
  Index memory = 100;
  bool gradientScaling = false;        ///< quasi_newton_scaling: gradient (true) or step
  Index evaluationsPerIteration = 30;  ///< the evaluation limit is maxIterations x this
  Index stallIterations = 20;          ///< stop when the best J moved by less than
  double stallTolerance = 1e-4;        ///< stallTolerance (relative) over stallIterations
  double maxSeconds = 0;               ///< wall-time cap per optimisation (0: none)
  Index freshStarts = 0;               ///< extra searches per iteration from random policies
  bool freshStartsUntilSolved = false;  ///< pilco run: no fresh starts once a trial has solved the task
  double freshStartMargin = 0;         ///< relative J advantage a fresh start needs over the previous policy
  double maxStep = 10.0;               ///< largest parameter change per iteration (0: none)
  double maxLengthScale = 0;           ///< upper bound on the policy's length-scales (0: none)
  bool restartWhenStuck = true;        ///< a search that made no progress is tried again fresh
  bool skipPredictedRejections = true;  ///< line-search points predicted to raise J not evaluated
  double parameterMin = -std::numeric_limits<double>::infinity();
  double parameterMax = std::numeric_limits<double>::infinity();
};

/// A trial is solved when the cost of its latent state stays below costBelow at every step in
/// the last overLast seconds of the horizon and no constraint stopped it.
/// When a trial counts as solved: it ran the whole horizon (no state constraint or failure
/// ended it), and over the last `overLast` seconds the immediate cost of the noise-free state
/// stayed below `costBelow` and every bounded variable within its bounds.
struct SuccessCriterion {
  double costBelow = 0.2;
  double overLast = 1.0;
  std::vector<StateBound> states;  ///< bounds on variables of the full (noise-free) state
};

/// The keys every cost block has (registry.hpp's commonCostKeys).
struct CostSettings {
  double discount = 1.0;     ///< gamma of the summed costs
  double exploration = 0.0;  ///< UCB weight kappa
};

struct LearningSettings {
  Index horizon = 1;         ///< H, prediction and rollout steps
  Index randomRollouts = 1;  ///< J, rollouts with random actions before learning
  double randomActionScale = 1.0;  ///< random actions within this fraction of maxControl
  Index iterations = 1;      ///< N, learning iterations
  OptimiserSettings optimiser;
  SuccessCriterion success;
};

struct Scenario {
  std::string source;  ///< the file it was read from (for messages)
  std::vector<std::string> overrides;  ///< the --set PATH=VALUE texts applied, in order
  std::string name;
  std::uint64_t seed = 1;

  // The plant.
  std::string plantType;
  std::shared_ptr<const Dynamics> dynamics;
  SimulatorSettings simulator;
  Vec noiseStd;                        ///< measurement noise std per ODE state
  std::vector<StateBound> constraints; ///< on ODE states

  // Variables. The full state is the ODE states followed by the plant's augmented ones.
  std::vector<std::string> odeStates, augmentedStates, fullStates, controls;
  std::vector<std::string> predicted;          ///< indices.state, in order
  std::vector<Index> predictedInFull;          ///< their positions in the full state
  std::vector<std::string> angles;             ///< indices.angles (subset of predicted)
  std::vector<std::string> augmentedPredicted; ///< predicted, then sin/cos of each angle
  std::vector<std::string> dynamicsInputs, policyInputs, differenceTargets;
  StateLayout layout;                          ///< the same, as 0-based index sets

  // The start distribution over the ODE states.
  Vec startMean, startStd;
  std::vector<Vec> extraStartMeans;  ///< further start means for policy evaluation (K - 1)

  // Components, as validated blocks (defaults filled in), and the settings other stages read.
  YAML::Node policyBlock, costBlock, dynmodelBlock;
  std::string policyType, costType, dynmodelType;
  Vec maxControl;
  CostSettings cost;
  DynamicsModelSettings dynamicsModel;

  LearningSettings learning;

  /// The whole scenario with every default filled in, in the spec's order.
  YAML::Node effective;

  [[nodiscard]] Index controlDim() const { return static_cast<Index>(controls.size()); }
};

/// The spec of a scenario file (all blocks and every registered component).
const spec::Node& scenarioSpec();
/// The JSON Schema of scenario files (what `pilco schema` prints).
std::string scenarioJsonSchema();

/// Reads and checks a scenario file. Throws spec::InputError (an InvalidArgument) naming the
/// file, line, column and field of the first problem, or when the file cannot be read.
/// With `overrides` (--set PATH=VALUE, overrides.hpp), the file must be valid by itself, then
/// each override is applied and checked in turn; their errors name the override.
Scenario loadScenario(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
/// The same from text; `source` names it in messages.
Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& overrides = {});

/// The effective scenario as YAML text, with a header comment.
std::string effectiveYaml(const Scenario& scenario);

/// Builders of the components a scenario names.
std::unique_ptr<Cost> buildCost(const Scenario& scenario);
/// A policy with the scenario's initial parameters, drawn from `rng`.
std::unique_ptr<Policy> buildInitialPolicy(const Scenario& scenario, Rng& rng);
Simulator buildSimulator(const Scenario& scenario);
RolloutSettings buildRolloutSettings(const Scenario& scenario);
/// The cost of a full (latent) state: the cost of its predicted variables.
StateCost buildStateCost(const Scenario& scenario, std::shared_ptr<const Cost> cost);
/// The predicted variables (indices.state order) followed by the sin and cos of each angle:
/// the space the dynamics and policy inputs index (augmentedPredicted).
Vec augmentPredicted(const Scenario& scenario, const Vec& predicted);
/// The policy's input vector at a known full state: the predicted variables, their sin/cos,
/// then the policy inputs selected.
Vec policyInput(const Scenario& scenario, const Vec& fullState);

}  // namespace pilco
