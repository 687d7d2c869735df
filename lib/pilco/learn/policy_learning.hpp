#pragma once
// Policy evaluation and policy improvement on a learned dynamics model (seed, sections 2.3
// and 7.1.5): the expected cumulative discounted cost
//   J(p) = (1/K) sum_k sum_{t=1}^{H} gamma^t E[c(x_t)],  x_0 ~ N(mu0_k, S0),
// with E[c] including the cost's UCB term when it has one, and its exact gradient dJ/dp,
// minimised over the policy parameters p by Ipopt (limited-memory quasi-Newton).
//
// Robustness: a parameter vector at which the evaluation fails numerically (a Cholesky
// factorisation or moment computation that breaks down, a non-finite J or gradient) is a failed
// evaluation: it is logged and Ipopt cuts its step back. The result always holds the best
// parameters evaluated, whatever Ipopt's status; when even the start cannot be evaluated, the
// start policy is returned unchanged with status "Start_Point_Failed".
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pilco/cost/cost.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/learn/policy_evaluator.hpp"
#include "pilco/opt/minimise.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/propagation/value.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

/// Progress of one optimisation, after every iteration.
struct PolicyLearningProgress {
  Index iteration = 0;
  Index evaluations = 0;
  double value = 0;      ///< J at the current iterate
  double bestValue = 0;  ///< lowest J so far
  double seconds = 0;    ///< since the start of the optimisation
  Index maxIterations = 0;  ///< the optimisation's iteration cap
};

struct PolicyLearningSettings {
  Index maxIterations = 150;
  Index maxEvaluations = 4500;  ///< 0: no limit
  /// Evaluations allowed in one iteration's line search (0: no limit); beyond, the search
  /// stops with status "Line_Search_Stalled" (the original's MFEPLS).
  Index maxEvaluationsPerIteration = 30;
  double tolerance = 1e-6;
  Index memory = 100;  // quasi-Newton pairs kept (fewer stall policy search in poor local optima)
  QuasiNewtonScaling initialScaling = QuasiNewtonScaling::StepCurvature;
  /// Stopping rule: the optimisation ends (status "Stalled") once the best J improved by less
  /// than stallTolerance |best J| over the last stallIterations iterations (0: never).
  Index stallIterations = 0;
  double stallTolerance = 1e-4;
  /// Largest change of any parameter in one iteration (0: none); longer quasi-Newton steps
  /// are cut back (MinimiseSettings::maxStep).
  double maxStep = 0;
  /// Line-search trial points that the quadratic through J, its slope and the last rejected
  /// point predicts to raise J are refused unevaluated (MinimiseSettings::skipPredictedRejections).
  bool skipPredictedRejections = false;
  /// Trial points of the line search get J alone, dJ/dp only the points Ipopt accepts
  /// (MinimiseSettings::lazyGradient). The same J either way, so the same search; false
  /// computes dJ/dp at every point (for comparison).
  bool lazyGradient = true;
  /// Wall-time cap in seconds (status "Time_Limit"; 0: none).
  double maxSeconds = 0;
  /// Upper bound on the policy's length-scales (Policy::logLengthScaleIndices), in the
  /// inputs' units (0: none); within the box below. A start beyond it is moved onto it.
  double maxLengthScale = 0;
  /// Box bounds on every parameter (infinite: none). A start outside is moved into the box.
  double parameterMin = -std::numeric_limits<double>::infinity();
  double parameterMax = std::numeric_limits<double>::infinity();
  /// Called after every iteration (may be empty).
  std::function<void(const PolicyLearningProgress&)> progress;
  /// Told about every failed evaluation (may be empty).
  std::function<void(const std::string& message)> onFailure;
  /// When set and it becomes true, the optimisation stops at the next iteration.
  const std::atomic<bool>* stop = nullptr;
  /// The registered policy evaluator that computes J and dJ/dp (policy_evaluator.hpp).
  std::string evaluator = "cpu";
};

/// The scenario's learning.optimiser settings.
PolicyLearningSettings policyLearningSettings(const Scenario& scenario);

struct PolicyLearningResult {
  std::unique_ptr<Policy> policy;  ///< with the best parameters evaluated
  double initialValue = 0;         ///< J at the start (NaN when it could not be evaluated)
  double value = 0;                ///< J of `policy`
  Index iterations = 0, evaluations = 0, failedEvaluations = 0;
  Index gradientEvaluations = 0;   ///< of the evaluations, those with dJ/dp (minimise's)
  Index limitedSteps = 0;          ///< trial points refused for lying beyond maxStep
  Index predictedRejections = 0;   ///< trial points refused as predicted to raise J
  OptimiserStatus status = OptimiserStatus::UnknownStatus;  ///< minimise's, or Stalled, TimeLimit, StartPointFailed
  bool interrupted = false;        ///< stopped through settings.stop
  double seconds = 0;
  double evaluationSeconds = 0;    ///< of `seconds`, spent evaluating J and dJ/dp
  std::vector<PolicyLearningProgress> trace;  ///< one entry per iteration (the seed's figure 4.5)
};

PolicyLearningResult learnPolicy(const PolicyEvaluationProblem& problem, const Policy& start,
                                 const PolicyLearningSettings& settings);

/// Policy searches from several starts on the same problem, run in parallel over the cores
/// (then each search evaluates on one thread), to escape poor local optima.
struct MultiStartResult {
  std::vector<PolicyLearningResult> searches;  ///< one per start, in the order of the starts
  /// The search with the lowest finite J; the first among equals, and the first start when no
  /// start could be evaluated. Its choice does not depend on the number of threads.
  Index best = 0;
  bool interrupted = false;  ///< some search was stopped through settings.stop
};

/// One learnPolicy per start with the same settings. settings.progress reports only the search
/// from starts[0]; settings.onFailure is called from any of them, one call at a time.
MultiStartResult learnPolicyFromStarts(const PolicyEvaluationProblem& problem,
                                       const std::vector<const Policy*>& starts,
                                       const PolicyLearningSettings& settings);

}  // namespace pilco
