// `pilco rollout SCENARIO`: one rollout on the simulated plant, with random actions within the
// control limits, a replayed action sequence or a policy file, written as a trajectory file.
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "output_paths.hpp"
#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/learn/stages.hpp"
#include "pilco/learn/trial_outcome.hpp"
#include "pilco/plant/rollout.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/trajectory.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Simulate one rollout (random actions, replayed actions or a policy) and write it";

struct RolloutOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  std::optional<std::uint64_t> seed;
  std::string out = "-";
  std::vector<double> start;
  std::string actions;
  std::string policy;
  bool noNoise = false;
  std::optional<Index> horizon;
};

int runRollout(const RolloutOptions& options) {
  if (options.out != "-") {
    const NamedPath out{"--out", options.out};
    refuseOutputThatIsAnInput(out, {{"SCENARIO", options.scenario}, {"--actions", options.actions}, {"--policy", options.policy}});
    requireWritableFile(out);
  }
  const Scenario scenario = loadScenario(options.scenario, options.overrides);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const Index horizon = options.horizon.value_or(scenario.learning.horizon);

  RolloutRequest request;
  request.seed = seed;
  request.horizon = horizon;
  request.noise = !options.noNoise;
  if (!options.start.empty()) {
    request.start = Eigen::Map<const Vec>(options.start.data(), static_cast<Index>(options.start.size()));
  }
  if (!options.actions.empty() && !options.policy.empty()) {
    throw InvalidArgument("--actions and --policy exclude each other");
  }
  if (!options.actions.empty()) {
    request.actions = actionSequence(scenario, readCsv(options.actions), options.actions, horizon);
  }
  if (!options.policy.empty()) {
    request.policy = readPolicy(scenario, options.policy);
    request.policySource = options.policy;
  }
  auto log = logger("rollout");
  const StageReport report{[&](const std::string& m) { log->info("{}", m); },
                           [&](const std::string& m) { log->warn("{}", m); },
                           {}};
  const AppliedTrial applied = applyPolicyStage(request, scenarioPlant(scenario), trialScoring(scenario), report, "");
  const ScenarioRollout& result = applied.rollout;
  const TrajectoryTable table = trajectoryTable(scenario, result);
  if (options.out == "-") {
    std::cout << formatCsv(table);
  } else {
    writeCsv(options.out, table);
  }
  // The judgement a run would give this trial (learning.success).
  const std::string judged = !applied.outcome ? std::string()
                             : applied.outcome->solved ? ", solved (learning.success)"
                                                       : ", not solved (learning.success)";
  log->info("{} of {}{}, total cost {:.6g}{}{}", counted(result.rollout.steps, "step"), horizon,
            result.rollout.stoppedByConstraint ? " (stopped by a state constraint: " + result.rollout.constraintViolation + ")"
                                              : std::string(),
            result.rollout.cost.sum(), judged, options.out == "-" ? "" : ", written to " + options.out);
  return kSuccess;
}

}  // namespace

Command setupRollout(CLI::App& parent) {
  auto options = std::make_shared<RolloutOptions>();
  auto* sub = parent.add_subcommand("rollout", kDescription);
  sub->footer(
      "Simulate the scenario's plant for the horizon from a start state drawn from the start\n"
      "distribution (or --start), choosing actions uniformly at random within the control\n"
      "limits (times learning.random_action_scale), from an action file (--actions) or from\n"
      "a policy file (--policy), and write the observed states, actions, latent (noise-free)\n"
      "states and costs as CSV.");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--seed", options->seed, "Seed of the start state, noise and random actions (default: the scenario's seed)")
      ->check(seedNumber());
  sub->add_option("-o,--out", options->out, "Trajectory file to write (atomically); - for stdout")
      ->capture_default_str();
  sub->add_option("--start", options->start, "Start state (the plant's ODE states, in order) instead of a draw from the start distribution")
      ->expected(1, -1);
  sub->add_option("--actions", options->actions, "Replay the actions of this CSV file (columns named as the controls, e.g. u or u1,u2; a trajectory file works)")
      ->check(CLI::ExistingFile);
  sub->add_option("--policy", options->policy, "Apply the policy in this policy file (YAML) at the observed states")
      ->check(CLI::ExistingFile);
  sub->add_flag("--no-noise", options->noNoise, "Observe the states without measurement noise");
  sub->add_option("--horizon", options->horizon, "Number of steps (default: the scenario's learning.horizon)")
      ->check(wholeNumberFrom(1, limits::kMaxHorizon));
  return {sub, [options] { return runRollout(*options); }};
}

}  // namespace pilco::app
