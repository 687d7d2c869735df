#include "pilco/learn/policy_learning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/opt/minimise.hpp"

namespace pilco {

PolicyLearningSettings policyLearningSettings(const Scenario& scenario) {
  const OptimiserSettings& o = scenario.learning.optimiser;
  PolicyLearningSettings s;
  s.maxIterations = o.maxIterations;
  s.maxEvaluations = o.maxEvaluations > 0 ? o.maxEvaluations : o.maxIterations * o.evaluationsPerIteration;
  s.maxEvaluationsPerIteration = o.evaluationsPerIteration;
  s.tolerance = o.tolerance;
  s.memory = o.memory;
  s.initialScaling = o.gradientScaling ? QuasiNewtonScaling::GradientCurvature : QuasiNewtonScaling::StepCurvature;
  s.stallIterations = o.stallIterations;
  s.stallTolerance = o.stallTolerance;
  s.maxSeconds = o.maxSeconds;
  s.maxStep = o.maxStep;
  s.skipPredictedRejections = o.skipPredictedRejections;
  s.maxLengthScale = o.maxLengthScale;
  s.parameterMin = o.parameterMin;
  s.parameterMax = o.parameterMax;
  return s;
}

PolicyLearningResult learnPolicy(const PolicyEvaluationProblem& problem, const Policy& start,
                                 const PolicyLearningSettings& settings) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - began).count(); };

  const std::unique_ptr<PolicyEvaluator> evaluator = makePolicyEvaluator(problem, settings.evaluator);
  std::unique_ptr<Policy> candidate = start.clone();
  double evaluationSeconds = 0;
  // Every breakdown of one evaluation (a factorisation, a covariance that lost its positive
  // definiteness, a non-finite moment) fails that point only.
  const ObjectiveFunction objective = [&](const Vec& p, Vec* gradient) {
    candidate->setParams(p);
    const auto evaluationBegan = Clock::now();
    struct Timer {
      Clock::time_point began;
      double& total;
      ~Timer() { total += std::chrono::duration<double>(Clock::now() - began).count(); }
    } timer{evaluationBegan, evaluationSeconds};
    try {
      const ValueResult r = evaluator->evaluate(*candidate, gradient != nullptr);
      if (gradient != nullptr) *gradient = r.dJdp;
      if (!std::isfinite(r.J) || (gradient != nullptr && !gradient->allFinite()))
        throw NumericalError("the expected cost or its gradient is not finite");
      return r.J;
    } catch (const Error& e) {
      if (settings.onFailure) settings.onFailure(e.what());
      throw NumericalError(e.what());
    }
  };

  MinimiseSettings ms;
  ms.maxIterations = settings.maxIterations;
  ms.maxEvaluations = settings.maxEvaluations;
  ms.maxEvaluationsPerIteration = settings.maxEvaluationsPerIteration;
  ms.tolerance = settings.tolerance;
  ms.memory = settings.memory;
  ms.initialScaling = settings.initialScaling;
  ms.maxStep = settings.maxStep;
  ms.skipPredictedRejections = settings.skipPredictedRejections;
  // J alone costs about 0.4 of J with dJ/dp, and Ipopt's line searches try 2-4 points per
  // iteration: the gradient is computed only at the points Ipopt accepts.
  ms.lazyGradient = settings.lazyGradient;
  Vec x0 = start.params();
  const std::vector<Index> lengthScales =
      settings.maxLengthScale > 0 ? start.logLengthScaleIndices() : std::vector<Index>{};
  if (std::isfinite(settings.parameterMin) || std::isfinite(settings.parameterMax) || !lengthScales.empty()) {
    ms.lower = Vec::Constant(x0.size(), settings.parameterMin);
    ms.upper = Vec::Constant(x0.size(), settings.parameterMax);
    const double logMax = std::log(settings.maxLengthScale);
    for (Index i : lengthScales) ms.upper(i) = std::max(std::min(ms.upper(i), logMax), ms.lower(i));
    x0 = x0.cwiseMax(ms.lower).cwiseMin(ms.upper);
  }
  StallRule stall(settings.stallIterations, settings.stallTolerance);
  std::optional<OptimiserStatus> ownStop;  // why the optimisation was ended here, if it was
  std::vector<PolicyLearningProgress> trace;
  ms.progress = [&](const MinimiseProgress& p) {
    const double seconds = elapsed();
    trace.push_back({p.iteration, p.evaluations, p.value, p.bestValue, seconds, settings.maxIterations});
    if (settings.progress) settings.progress(trace.back());
    if (settings.stop != nullptr && settings.stop->load()) return false;
    if (stall.stalled(p.bestValue)) {
      ownStop = OptimiserStatus::Stalled;
      return false;
    }
    if (settings.maxSeconds > 0 && seconds >= settings.maxSeconds) {
      ownStop = OptimiserStatus::TimeLimit;
      return false;
    }
    return true;
  };

  PolicyLearningResult result;
  try {
    const MinimiseResult r = minimise(objective, x0, ms);
    result.policy = start.clone();
    result.policy->setParams(r.x);
    result.initialValue = r.initialValue;
    result.value = r.value;
    result.iterations = r.iterations;
    result.evaluations = r.evaluations;
    result.gradientEvaluations = r.gradientEvaluations;
    result.failedEvaluations = r.failedEvaluations;
    result.limitedSteps = r.limitedSteps;
    result.predictedRejections = r.predictedRejections;
    result.status = r.status == OptimiserStatus::StoppedByCaller && ownStop ? *ownStop : r.status;
    result.interrupted = result.status == OptimiserStatus::StoppedByCaller;
  } catch (const NumericalError&) {
    // The start itself cannot be evaluated: keep it, so that a long run goes on.
    result.policy = start.clone();
    result.initialValue = std::numeric_limits<double>::quiet_NaN();
    result.value = result.initialValue;
    result.evaluations = 1;
    result.failedEvaluations = 1;
    result.status = OptimiserStatus::StartPointFailed;
  }
  result.seconds = elapsed();
  result.evaluationSeconds = evaluationSeconds;
  result.trace = std::move(trace);
  return result;
}

MultiStartResult learnPolicyFromStarts(const PolicyEvaluationProblem& problem,
                                       const std::vector<const Policy*>& starts,
                                       const PolicyLearningSettings& settings) {
  if (starts.empty()) throw InvalidArgument("policy search: no start policy");
  for (const Policy* p : starts)
    if (p == nullptr) throw InvalidArgument("policy search: a start policy is missing");
  MultiStartResult out;
  out.searches.resize(starts.size());
  std::mutex failureMutex;
  const auto search = [&](Index k) {
    PolicyLearningSettings own = settings;
    if (k > 0) own.progress = nullptr;
    if (settings.onFailure) {
      own.onFailure = [&](const std::string& message) {
        const std::lock_guard<std::mutex> guard(failureMutex);
        settings.onFailure(message);
      };
    }
    out.searches[static_cast<std::size_t>(k)] =
        learnPolicy(problem, *starts[static_cast<std::size_t>(k)], own);
  };
  const auto count = static_cast<Index>(starts.size());
  if (count == 1) {
    search(0);  // one search keeps the threads for its own evaluations
  } else {
    parallelFor(count, search);
  }
  double bestValue = std::numeric_limits<double>::infinity();
  for (Index k = 0; k < count; ++k) {
    const PolicyLearningResult& r = out.searches[static_cast<std::size_t>(k)];
    out.interrupted = out.interrupted || r.interrupted;
    if (r.status != OptimiserStatus::StartPointFailed && std::isfinite(r.value) && r.value < bestValue) {
      bestValue = r.value;
      out.best = k;
    }
  }
  return out;
}

}  // namespace pilco
