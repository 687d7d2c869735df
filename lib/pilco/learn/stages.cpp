#include "pilco/learn/stages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/scenario/trajectory.hpp"

namespace pilco {
namespace {

// A policy search whose J moved by less than this fraction of itself made no progress.
constexpr double kStuckTolerance = 1e-9;

/// A figure for a log message: six significant digits.
std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

/// How learning_<i>.yaml names start k of a policy search: the previous policy or a fresh one.
std::string startName(std::size_t k) { return k == 0 ? "previous" : "fresh " + std::to_string(k); }

SearchStart searchStart(const std::string& name, const PolicyLearningResult& r) {
  return {name, r.initialValue, r.value, r.evaluations};
}

}  // namespace

bool startFailed(const PolicyLearningResult& r) { return r.status == OptimiserStatus::StartPointFailed; }

GpTrainingResult trainModelStage(const TrainingData& data, const GpTrainingSettings& settings,
                                 const GpModel* previous, const StageReport& report,
                                 const std::string& label,
                                 const std::function<void()>& beforeTraining) {
  const Index n = data.inputs.rows();
  report.say(label + "training the dynamics model on " + counted(n, "transition") +
             (n > settings.inducingPoints
                  ? " (FITC, " + std::to_string(settings.inducingPoints) + " inducing inputs)"
                  : std::string()));
  if (beforeTraining) beforeTraining();
  const GpTrainingResult result = trainDynamicsModel(data, settings, previous);
  if (result.interrupted) return result;
  if (result.sparse)
    report.say(label + "inducing inputs: " +
               (settings.sparseObjective == InducingObjective::Variational ? "VFE bound " : "FITC objective ") +
               formatShortest(result.sparseObjectiveBefore) +
               " -> " + formatShortest(result.sparseObjectiveAfter) + ", " +
               counted(result.sparseIterations, "iteration") + " (" + statusText(result.sparseStatus) + ")");
  if (result.sparse && result.sparseCoverageGap.size() == static_cast<Index>(result.outputs.size())) {
    std::string gaps;
    for (std::size_t a = 0; a < result.outputs.size(); ++a) {
      const double percent = 100.0 * result.sparseCoverageGap(static_cast<Index>(a));
      if (a > 0) gaps += ", ";
      gaps += result.outputs[a].name;
      gaps += ' ';
      gaps += formatShortest(std::round(std::max(percent, 0.0) * 10) / 10);
      gaps += '%';
    }
    report.say(label + "inducing inputs leave unexplained, of each output's prior variance at the "
               "training points (FITC widens its predictions by it): " + gaps);
  }
  report.say(label + "model trained in " + formatShortest(std::round(result.seconds * 10) / 10) + " s");
  for (const auto& o : result.outputs)
    if (o.signalToNoise > kSignalToNoiseWarning)
      report.warn(o.name + ": signal-to-noise ratio " + formatShortest(o.signalToNoise) + " is above " +
                  formatShortest(kSignalToNoiseWarning) + "; predictions may be ill-conditioned");
  return result;
}

PolicySearchRequest policySearchRequest(const Scenario& scenario) {
  PolicySearchRequest request;
  request.freshStarts = scenario.learning.optimiser.freshStarts;
  request.freshStartMargin = scenario.learning.optimiser.freshStartMargin;
  request.restartWhenStuck = scenario.learning.optimiser.restartWhenStuck;
  request.drawPolicy = [&scenario](Rng& rng) { return buildInitialPolicy(scenario, rng); };
  return request;
}

PolicySearchOutcome policySearchStage(const PolicyEvaluationProblem& problem,
                                      const PolicySearchRequest& request,
                                      PolicyLearningSettings settings, const StageReport& report,
                                      const std::string& label) {
  if (request.previous == nullptr)
    throw InvalidArgument("policySearchStage: no policy to start from");
  const Policy& previous = *request.previous;
  if (report.progress) settings.progress = report.progress;
  const Index fresh = request.freshStarts;
  if ((fresh > 0 || request.restartWhenStuck) && !request.drawPolicy)
    throw InvalidArgument("policySearchStage: fresh starts asked for, but no way to draw a policy");
  const auto freshPolicy = [&](Index k) {
    Rng rng = streamRng(request.seed, request.firstFreshStream + static_cast<std::uint64_t>(k));
    return request.drawPolicy(rng);
  };
  report.say(label + "optimising " + std::to_string(previous.numParams()) + " policy parameters" +
             (fresh > 0 ? " from the previous policy and " + std::to_string(fresh) + " fresh random " +
                              (fresh == 1 ? "policy" : "policies")
                        : std::string()));

  PolicySearchOutcome out;
  std::vector<std::unique_ptr<Policy>> freshPolicies;
  std::vector<const Policy*> starts{&previous};
  for (Index k = 0; k < fresh; ++k) {
    freshPolicies.push_back(freshPolicy(k));
    starts.push_back(freshPolicies.back().get());
  }
  MultiStartResult searches = learnPolicyFromStarts(problem, starts, settings);
  const auto lowest = static_cast<std::size_t>(searches.best);
  // Small differences of J between the starts are the model's noise more than better policies;
  // with a margin, the previous policy's line, which the trials so far have shaped, is left
  // only for a clearly better one.
  std::size_t best = lowest;
  if (lowest != 0 && request.freshStartMargin > 0) {
    const PolicyLearningResult& fromPrevious = searches.searches[0];
    if (!startFailed(fromPrevious) && std::isfinite(fromPrevious.value) &&
        searches.searches[lowest].value >
            fromPrevious.value - request.freshStartMargin * std::abs(fromPrevious.value))
      best = 0;
  }
  if (fresh > 0) {
    for (std::size_t k = 0; k < searches.searches.size(); ++k) {
      const PolicyLearningResult& s = searches.searches[k];
      std::string verdict;
      if (k == best) verdict = ", the best";
      else if (k == lowest) verdict = ", the lowest, but not by the margin " + shortNumber(request.freshStartMargin);
      report.say(label + "search from the " + startName(k) + " policy: J " + shortNumber(s.initialValue) +
                 " -> " + shortNumber(s.value) + " (" + statusText(s.status) + ")" + verdict);
    }
  }
  for (std::size_t k = 0; k < searches.searches.size(); ++k)
    out.traces.push_back({startName(k), searches.searches[k].trace});
  for (std::size_t k = 0; k < searches.searches.size(); ++k)
    if (k != best) out.otherStarts.push_back(searchStart(startName(k), searches.searches[k]));
  out.start = startName(best);
  PolicyLearningResult r = std::move(searches.searches[best]);
  if (searches.interrupted) {
    out.result = std::move(r);
    out.interrupted = true;
    return out;
  }

  if (startFailed(r) && request.fallback != nullptr) {
    // The new model's predictions under the previous policy overflow: search again from the
    // fallback rather than keep a policy the model cannot assess.
    report.warn(label + "the previous policy cannot be evaluated on the new model; "
                "the search starts again from the initial policy");
    r = learnPolicy(problem, *request.fallback, settings);
    out.start = "initial";
    out.traces.push_back({out.start, r.trace});
    if (r.interrupted) {
      out.result = std::move(r);
      out.interrupted = true;
      return out;
    }
  }
  // A search that ends where it began (the saturating cost flat around a policy that leaves
  // the system far from the target with little predicted spread, or a stationary start) is
  // stuck, not converged: one more search from a fresh random policy.
  const bool stuck = !startFailed(r) && std::isfinite(r.initialValue) &&
                     r.initialValue - r.value <= kStuckTolerance * std::abs(r.initialValue);
  if (stuck && request.restartWhenStuck) {
    const auto k = static_cast<std::size_t>(fresh) + 1;
    report.say(label + "the search from the " + out.start + " policy made no progress (J " +
               shortNumber(r.initialValue) + " -> " + shortNumber(r.value) +
               "); searching again from a fresh random policy");
    const std::unique_ptr<Policy> restart = freshPolicy(fresh);
    PolicyLearningResult again = learnPolicy(problem, *restart, settings);
    out.traces.push_back({startName(k), again.trace});
    if (again.interrupted) {
      out.result = !startFailed(again) && again.value < r.value ? std::move(again) : std::move(r);
      out.interrupted = true;
      return out;
    }
    report.say(label + "search from the " + startName(k) + " policy: J " + shortNumber(again.initialValue) +
               " -> " + shortNumber(again.value) + " (" + statusText(again.status) + ")");
    if (!startFailed(again) && again.value < r.value) {
      out.otherStarts.push_back(searchStart(out.start, r));
      out.start = startName(k);
      r = std::move(again);
    } else {
      out.otherStarts.push_back(searchStart(startName(k), again));
    }
  }
  if (startFailed(r))
    report.warn(label + "the start policy cannot be evaluated on the new model; it is kept");
  else if (r.failedEvaluations > 0)
    report.warn(label + counted(r.failedEvaluations, "evaluation") + " failed and " +
                (r.failedEvaluations == 1 ? "was" : "were") + " cut back");
  out.result = std::move(r);
  return out;
}

PolicyAssessmentRequest policyAssessmentRequest(const Scenario& scenario, bool gradient, Index rollouts,
                                                std::string policySource) {
  PolicyAssessmentRequest r;
  r.gradient = gradient;
  r.rollouts = rollouts;
  r.seed = scenario.seed;
  r.horizon = scenario.learning.horizon;
  r.policySource = std::move(policySource);
  return r;
}

ApplyPolicy scenarioPlant(const Scenario& scenario) {
  return [&scenario](const RolloutRequest& request) { return runScenarioRollout(scenario, request); };
}

AppliedTrial applyPolicyStage(const RolloutRequest& request, const ApplyPolicy& apply,
                              const TrialScoring& scoring, const StageReport& report,
                              const std::string& label, const std::function<void()>& beforeScoring) {
  AppliedTrial out;
  out.rollout = apply(request);
  const Rollout& r = out.rollout.rollout;
  if (!r.failure.empty())
    report.warn(label + "the rollout stopped on a numerical failure at " + r.failure + "; the " +
                counted(r.steps, "step") + " before it are kept");
  try {
    if (beforeScoring) beforeScoring();
    out.outcome = assessTrial(scoring, out.rollout);
  } catch (const NumericalError& e) {
    out.scoringFailure = e.what();
    report.warn(label + "its cost cannot be computed (" + e.what() + "); it counts as not solved");
  }
  return out;
}

PolicyAssessment evaluatePolicyStage(const PolicyEvaluationProblem& problem, const Policy& policy,
                                     const PolicyAssessmentRequest& request, const TrialScoring& scoring,
                                     const ApplyPolicy& apply) {
  PolicyAssessment out;
  out.value = evaluatePolicy(problem, policy, request.gradient);
  out.prediction = predictTrajectory(problem.startMeans.col(0), problem.startCovariance, problem.layout,
                                     *problem.dynamics, policy, *problem.cost, problem.horizon);
  for (Index k = 0; k < request.rollouts; ++k) {
    RolloutRequest rollout;
    rollout.seed = trialSeed(request.seed, k);
    rollout.horizon = request.horizon;
    rollout.policy = policy.clone();
    rollout.policySource = request.policySource;
    AppliedTrial applied = applyPolicyStage(rollout, apply, scoring, {}, "");
    if (!applied.outcome)
      throw NumericalError("rollout " + std::to_string(k + 1) + ": " + applied.scoringFailure);
    out.rollouts.push_back(std::move(applied.rollout));
    out.outcomes.push_back(*applied.outcome);
    out.realCosts.push_back(stepCosts(scoring.horizon, out.rollouts.back()));
  }
  return out;
}

}  // namespace pilco
