// `pilco evaluate SCENARIO --model MODEL --policy POLICY --out DIR`: the policy's predicted
// state and cost distribution over the horizon, its expected cumulative cost (and gradient),
// and optionally real rollouts on the plant to compare prediction and reality.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "output_paths.hpp"
#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/folder_lock.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/io/yaml_writer.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/learn/policy_learning.hpp"
#include "pilco/learn/prediction_table.hpp"
#include "pilco/learn/stages.hpp"
#include "pilco/learn/trial_outcome.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/registry.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "pilco/train/model_io.hpp"

namespace pilco::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kDescription =
    "Predict a policy's state and cost distribution, its expected cost (and gradient), and compare with real rollouts";

/// The files pilco evaluate writes into its folder: fixed names and trial_<k>.csv.
bool isEvaluateOutput(const std::string& name) {
  static const std::set<std::string> kFixed{"prediction.csv", "costs.csv", "summary.yaml", "gradient.yaml",
                                              "scenario.yaml"};
  return kFixed.contains(name) || isTrialFileName(name);
}

struct EvaluateOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  std::string model;
  std::string policy;
  std::string out;
  bool gradient = false;
  Index rollouts = 0;
  std::optional<std::uint64_t> seed;
};

int runEvaluate(const EvaluateOptions& options) {
  auto log = logger("evaluate");
  const NamedPath out{"--out", options.out};
  refuseInputsInOutputFolder(out, {{"SCENARIO", options.scenario}, {"--model", options.model}, {"--policy", options.policy}},
                             isEvaluateOutput);
  requireWritableFolder(out);
  if (fs::exists(fs::path(options.out) / "run.yaml")) {
    throw InvalidArgument("--out " + options.out + " is a run folder; its trial files would be replaced by "
                          "the evaluation's rollouts: choose another folder");
  }
  Scenario scenario = loadScenario(options.scenario, options.overrides);
  if (options.seed) scenario.seed = *options.seed;
  const GpModel model = gpModelFromFile(scenario, readModelFile(options.model), options.model);
  const auto policy = readPolicy(scenario, options.policy);
  const GpPredictor dynamics(model, GpKind::Sparse);
  const auto cost = buildCost(scenario);
  const PolicyEvaluationProblem problem = evaluationProblem(scenario, dynamics, *cost);

  // Everything is computed (real rollouts included) before anything is written.
  const PolicyAssessment assessment = [&] {
    try {
      return evaluatePolicyStage(problem, *policy,
                                 policyAssessmentRequest(scenario, options.gradient, options.rollouts, options.policy),
                                 trialScoring(scenario), scenarioPlant(scenario));
    } catch (const NumericalError& e) {
      throw NumericalError("the policy " + options.policy + " cannot be evaluated on the model " + options.model +
                           ": " + e.what());
    }
  }();
  const ValueResult& value = assessment.value;
  const Trajectory& prediction = assessment.prediction;
  const std::vector<ScenarioRollout>& rollouts = assessment.rollouts;
  const std::vector<TrialOutcome>& outcomes = assessment.outcomes;
  const std::vector<Vec>& realCosts = assessment.realCosts;
  const Index H = scenario.learning.horizon;
  log->info("expected cumulative cost J = {:.10g} over {} ({})", value.J, counted(problem.horizon, "step"),
            counted(problem.startMeans.cols(), "start mean"));
  for (std::size_t k = 0; k < outcomes.size(); ++k)
    log->info("rollout {}: real cost {:.6g} over {}{}", k + 1, outcomes[k].realCost, counted(outcomes[k].steps, "step"),
              outcomes[k].solved ? ", solved" : "");

  const fs::path dir = options.out;
  const FolderLock lock(dir);  // one evaluation at a time writes here

  writeCsv(dir / "prediction.csv", predictionTable(scenario, prediction));
  // The scenario as evaluated (seed included), so that the folder explains itself (pilco report).
  writeFileAtomically(dir / "scenario.yaml", effectiveYaml(scenario));

  // Immediate costs per step, predicted and (with rollouts) real: the seed's figure 4.6.
  TrajectoryTable costs;
  costs.columns = {"step", "time", "predicted_cost_mean", "predicted_cost_std"};
  if (!rollouts.empty()) {
    costs.columns.emplace_back("real_cost_mean");
    costs.columns.emplace_back("real_cost_std");
  }
  costs.values.resize(H + 1, static_cast<Index>(costs.columns.size()));
  for (Index t = 0; t <= H; ++t) {
    const auto k = static_cast<std::size_t>(t);
    costs.values(t, 0) = static_cast<double>(t);
    costs.values(t, 1) = static_cast<double>(t) * scenario.simulator.dt;
    costs.values(t, 2) = prediction.costMean[k];
    costs.values(t, 3) = prediction.costStd[k];
    if (rollouts.empty()) continue;
    double sum = 0, sumSq = 0;
    for (const Vec& real : realCosts) {
      const double c = real(t);
      sum += c;
      sumSq += c * c;
    }
    const double n = static_cast<double>(rollouts.size());
    costs.values(t, 4) = sum / n;
    costs.values(t, 5) = n > 1 ? std::sqrt(std::max(0.0, (sumSq - sum * sum / n) / (n - 1))) : 0.0;
  }
  costs.comments = {"pilco evaluate: immediate cost per step, predicted by the model and incurred by real rollouts",
                    "real_cost_std: the spread over the rollouts (sample standard deviation)"};
  writeCsv(dir / "costs.csv", costs);

  for (std::size_t k = 0; k < rollouts.size(); ++k) {
    TrajectoryTable table = trajectoryTable(scenario, rollouts[k]);
    writeCsv(dir / trialFileName(static_cast<Index>(k)), table);
  }

  if (options.gradient) {
    // The gradient in the layout of the policy file: each parameter's entry replaced by dJ/dp.
    auto gradient = policy->clone();
    gradient->setParams(value.dJdp);
    PolicyFileData data = policyFileData(scenario, *gradient);
    std::string text = "# dJ/dp: the gradient of the expected cumulative cost (J = " + formatShortest(value.J) +
                       ") with respect to the parameters of " + options.policy +
                       ", in its layout (max_control is the policy's, not a gradient)\n";
    text += formatPolicyYaml(data, policyFileLayouts());
    writeFileAtomically(dir / "gradient.yaml", text);
  }

  // What an earlier evaluation into this folder left that this one does not replace: its
  // gradient and its rollouts beyond this one's count.
  if (!options.gradient) fs::remove(dir / "gradient.yaml");
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (isTrialFileName(name) && trialNumber(name) >= static_cast<Index>(rollouts.size())) fs::remove(entry.path());
  }

  YamlWriter summary;
  summary.comment("pilco evaluate: expected cost of a policy on a model, and real rollouts").beginMap();
  summary.text("scenario", options.scenario).text("model", options.model).text("policy", options.policy);
  summary.integer("horizon", problem.horizon).number("discount", problem.discount);
  summary.integer("start_means", problem.startMeans.cols()).number("expected_cost", value.J);
  if (options.gradient) summary.number("gradient_norm", value.dJdp.norm());
  summary.key("rollouts").beginSeq();
  double realSum = 0;
  for (std::size_t k = 0; k < rollouts.size(); ++k) {
    const auto& o = outcomes[k];
    realSum += o.realCost;
    summary.beginMap().text("file", trialFileName(static_cast<Index>(k)));
    summary.unsignedInteger("seed", rollouts[k].seed).number("real_cost", o.realCost);
    summary.integer("steps", o.steps).boolean("solved", o.solved).endMap();
  }
  summary.endSeq();
  if (!rollouts.empty()) summary.number("real_cost_mean", realSum / static_cast<double>(rollouts.size()));
  summary.endMap();
  writeFileAtomically(dir / "summary.yaml", summary.str());
  log->info("results written to {}", dir.string());
  return kSuccess;
}

}  // namespace

Command setupEvaluate(CLI::App& parent) {
  auto options = std::make_shared<EvaluateOptions>();
  auto* sub = parent.add_subcommand("evaluate", kDescription);
  sub->footer(
      "Writes to DIR:\n"
      "  prediction.csv  the predicted state distribution per step (mean.<v>, cov.<v>.<w>) and\n"
      "                  the immediate cost's mean and standard deviation\n"
      "  costs.csv       predicted immediate cost per step and, with --rollouts, the real one\n"
      "  summary.yaml    the expected cumulative cost J and each rollout's incurred cost\n"
      "  scenario.yaml   the effective scenario evaluated (pilco report DIR draws the folder)\n"
      "  gradient.yaml   with --gradient: dJ/dp in the layout of the policy file\n"
      "  trial_000.csv.. with --rollouts K: the K rollouts of the policy on the plant\n"
      "The prediction starts from the scenario's start distribution (J averages over\n"
      "start.extra_means as well). Rollout k uses the seed pilco run gives trial k.");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--model", options->model, "Dynamics model file (from pilco train)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--policy", options->policy, "Policy file (from pilco learn, or written by hand)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", options->out, "Folder to write the results to (created if needed)")->required();
  sub->add_flag("--gradient", options->gradient, "Also write dJ/dp (gradient.yaml)");
  sub->add_option("--rollouts", options->rollouts, "Real rollouts of the policy on the plant (default 0)")
      ->check(wholeNumberFrom(0, limits::kMaxRollouts));
  sub->add_option("--seed", options->seed, "Seed of the rollouts (default: the scenario's)")->check(seedNumber());
  return {sub, [options] { return runEvaluate(*options); }};
}

}  // namespace pilco::app
