// `pilco learn SCENARIO --model MODEL --out POLICY`: optimises the policy parameters on a
// trained dynamics model (Ipopt, limited-memory quasi-Newton) and writes the policy file.
#include <cmath>
#include <cstdint>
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
#include "pilco/io/model_file.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/learn/policy_learning.hpp"
#include "pilco/learn/stages.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/registry.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/train/model_io.hpp"
#include "progress.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Optimise the policy parameters on the learned dynamics model";

struct LearnOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  std::string model;
  std::string policy;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<Index> maxIterations;
  Index iteration = 1;
};

int runLearn(const LearnOptions& options) {
  auto log = logger("learn");
  const NamedPath out{"--out", options.out};
  refuseOutputThatIsAnInput(out, {{"SCENARIO", options.scenario}, {"--model", options.model}, {"--policy", options.policy}});
  requireWritableFile(out);
  Scenario scenario = loadScenario(options.scenario, options.overrides);
  if (options.seed) scenario.seed = *options.seed;
  const GpModel model = gpModelFromFile(scenario, readModelFile(options.model), options.model);
  std::unique_ptr<Policy> start;
  std::string startType = scenario.policyType;
  if (options.policy.empty()) {
    start = initialPolicy(scenario, scenario.seed);  // as `pilco run` with this seed starts
    log->info("starting from the scenario's initial {} policy (seed {})", scenario.policyType, scenario.seed);
  } else {
    const PolicyFileData file = readPolicyFile(options.policy, policyFileLayouts());
    start = policyFromFile(scenario, file, options.policy);
    startType = file.type;
    log->info("starting from {}", options.policy);
  }
  const GpPredictor dynamics(model, GpKind::Sparse);
  const auto cost = buildCost(scenario);
  const PolicyEvaluationProblem problem = evaluationProblem(scenario, dynamics, *cost);
  // --max-iterations replaces the scenario's, and so the evaluation cap derived from it; an
  // explicit learning.optimiser.max_evaluations still applies.
  if (options.maxIterations) {
    scenario.learning.optimiser.maxIterations = *options.maxIterations;
    if (scenario.learning.optimiser.maxEvaluations > 0) {
      log->info("learning.optimiser.max_evaluations ({}) still caps the evaluations",
                scenario.learning.optimiser.maxEvaluations);
    }
  }
  PolicyLearningSettings settings = policyLearningSettings(scenario);
  OptimisationProgressLog progress(log);
  settings.onFailure = [&](const std::string& m) { progress.failure(m); };
  const StopOnInterrupt stop;
  settings.stop = stop.flag();
  log->info("{}, {}, horizon {}, {}; at most {}, {}", counted(start->numParams(), "parameter"),
            counted(model.inputs.rows(), "model point"), problem.horizon, counted(problem.startMeans.cols(), "start mean"),
            counted(settings.maxIterations, "iteration"), counted(settings.maxEvaluations, "evaluation"));

  // The search of iteration `iteration` of a run with this seed: the same fresh starts, and the
  // run's initial policy as the fallback for a start the model cannot evaluate.
  PolicySearchRequest request = policySearchRequest(scenario);
  request.previous = start.get();
  request.seed = scenario.seed;
  request.firstFreshStream = freshStartStream(options.iteration);
  // Fresh starts are drawn as the scenario's policy type; the policy written keeps the type the
  // user started from.
  if (startType != scenario.policyType && (request.freshStarts > 0 || request.restartWhenStuck)) {
    log->info("no fresh starts: the scenario draws {} policies, and {} holds a {} policy", scenario.policyType,
              options.policy, startType);
    request.freshStarts = 0;
    request.restartWhenStuck = false;
  }
  std::unique_ptr<Policy> initial;
  if (!options.policy.empty() && options.iteration > 1) {
    initial = initialPolicy(scenario, scenario.seed);
    request.fallback = initial.get();
  }
  const StageReport report{[&](const std::string& m) { log->info("{}", m); },
                           [&](const std::string& m) { log->warn("{}", m); },
                           [&](const PolicyLearningProgress& p) { progress.report(p); }};
  PolicySearchOutcome search = policySearchStage(problem, request, std::move(settings), report, "");
  const PolicyLearningResult& r = search.result;
  logLearningResult(*log, r);
  if (search.interrupted) {
    log->warn("interrupted: the best policy so far is written to {}", options.out);
  }
  writePolicy(options.out, scenario, *r.policy);
  log->info("policy written to {}", options.out);
  return startFailed(r) ? kNumerical : kSuccess;
}

}  // namespace

Command setupLearn(CLI::App& parent) {
  auto options = std::make_shared<LearnOptions>();
  auto* sub = parent.add_subcommand("learn", kDescription);
  sub->footer(
      "Minimises the expected cumulative cost J(p) = sum_t gamma^t E[c(x_t)] of the policy,\n"
      "predicted by moment matching on the model from the scenario's start distribution, with\n"
      "its exact gradient (reverse mode), by Ipopt (limited-memory quasi-Newton). Limits come\n"
      "from learning.optimiser (max_iterations, evaluations_per_iteration, tolerance, memory,\n"
      "quasi_newton_scaling: step (s'y/s's) or gradient (y'y/s'y, fewer evaluations per step);\n"
      "stall_iterations and stall_tolerance: stop once the best J improves by less than that\n"
      "fraction over that many iterations; max_step: the largest change of any parameter\n"
      "in one iteration, longer steps are cut back; skip_predicted_rejections: trial points\n"
      "that a quadratic through J, its slope and the last rejected point predicts to raise J\n"
      "are cut back unevaluated; max_seconds: a wall-time cap; max_length_scale: an upper\n"
      "bound on the RBF policy's length-scales) and\n"
      "learning.parameter_bounds. Progress is logged; the best parameters evaluated are written,\n"
      "whatever the optimiser's status. Ctrl-C stops the optimisation and writes the best so far.\n"
      "Exit code 4 when not even the start policy can be evaluated on the model.");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--model", options->model, "Dynamics model file (from pilco train)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--policy", options->policy,
                  "Start policy file (default: the scenario's initial policy, drawn from --seed)")
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", options->out, "Policy file to write (YAML)")->required();
  sub->add_option("--seed", options->seed, "Seed of the initial policy (default: the scenario's)")
      ->check(seedNumber());
  sub->add_option("--iteration", options->iteration,
                  "The iteration of a run (with --seed) whose search to repeat: its fresh random starts "
                  "(learning.optimiser.fresh_starts, restart_when_stuck) come from this iteration's "
                  "random streams (default 1)")
      ->check(wholeNumberFrom(1, limits::kMaxIterations));
  sub->add_option("--max-iterations", options->maxIterations,
                  "Optimiser iterations (default: learning.optimiser.max_iterations)")
      ->check(wholeNumberFrom(1, limits::kMaxOptimiserIterations));
  return {sub, [options] { return runLearn(*options); }};
}

}  // namespace pilco::app
