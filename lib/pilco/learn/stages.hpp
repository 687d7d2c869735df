#pragma once
// The stages of the learning loop as library functions: training the dynamics model,
// searching for a policy, applying it to the system and evaluating it. `pilco run` calls them
// once per iteration; `pilco train`, `pilco learn`, `pilco rollout` and `pilco evaluate` call
// the same functions, so a stage run on its own does exactly what it does
// inside a run (with the same seed, iteration and thread count: the same bytes).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pilco/core/random.hpp"
#include "pilco/learn/policy_learning.hpp"
#include "pilco/learn/trial_outcome.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco {

/// Where a stage reports on its way; every member may be left empty. Messages start with the
/// stage's label (e.g. "iteration 3: "), given to each stage.
struct StageReport {
  std::function<void(const std::string&)> info;
  std::function<void(const std::string&)> warning;
  std::function<void(const PolicyLearningProgress&)> progress;

  void say(const std::string& message) const {
    if (info) info(message);
  }
  void warn(const std::string& message) const {
    if (warning) warning(message);
  }
};

/// The signal-to-noise ratio of a trained output above which predictions may be
/// ill-conditioned (a warning, not an error).
inline constexpr double kSignalToNoiseWarning = 500;

/// Trains the scenario's dynamics model on `data` (warm start from `previous` when given),
/// reporting what it trains on, FITC's objective, the time taken and every output whose
/// signal-to-noise ratio is above kSignalToNoiseWarning. Numerical failures propagate
/// (NumericalError); an interrupted training returns with result.interrupted set.
/// `beforeTraining` (optional) is called between the announcement and the training (a run's
/// fault-injection probe).
GpTrainingResult trainModelStage(const TrainingData& data, const GpTrainingSettings& settings,
                                 const GpModel* previous, const StageReport& report,
                                 const std::string& label,
                                 const std::function<void()>& beforeTraining = {});

/// One start of a policy search and where it ended.
struct SearchStart {
  std::string start;  ///< "previous", "fresh 1", ...
  double initialCost = 0, predictedCost = 0;
  Index evaluations = 0;
};

/// What a policy search starts from.
struct PolicySearchRequest {
  const Policy* previous = nullptr;  ///< the policy to improve (required)
  /// Searched from when `previous` cannot be evaluated on the model (optional; a run's initial
  /// policy, for a new model whose predictions under the previous policy overflow).
  const Policy* fallback = nullptr;
  /// Fresh random start k (k = 0, 1, ...) is drawn from streamRng(seed, firstFreshStream + k):
  /// learning.optimiser.fresh_starts of them searched beside `previous`, and one more when the
  /// search made no progress (learning.optimiser.restart_when_stuck).
  std::uint64_t seed = 1;
  std::uint64_t firstFreshStream = 0;
  Index freshStarts = 0;         ///< fresh random starts searched beside `previous`
  /// A fresh start is kept only when its J is below (1 - freshStartMargin) times the J of the
  /// search from `previous` (0: the lowest J is kept).
  double freshStartMargin = 0;
  bool restartWhenStuck = true;  ///< one more search from a fresh policy when there was no progress
  /// Draws a fresh random policy from `rng`; required when freshStarts > 0 or restartWhenStuck.
  std::function<std::unique_ptr<Policy>(Rng&)> drawPolicy;
};

/// A request with the scenario's settings (learning.optimiser.fresh_starts,
/// restart_when_stuck) and its initial policy as the fresh draw; the caller sets `previous`,
/// `fallback`, `seed` and `firstFreshStream`. The scenario must outlive the request.
PolicySearchRequest policySearchRequest(const Scenario& scenario);

/// The per-iteration trace of one search of a policy search stage.
struct SearchTrace {
  std::string start;  ///< as SearchStart::start, or "initial" for the fallback
  std::vector<PolicyLearningProgress> points;
};

struct PolicySearchOutcome {
  PolicyLearningResult result;          ///< the kept search
  std::string start = "previous";       ///< where it started
  std::vector<SearchStart> otherStarts;  ///< the searches that were not kept
  std::vector<SearchTrace> traces;       ///< every search, in the order they ran
  /// Stopped through settings.stop; `result` holds the best policy evaluated so far.
  bool interrupted = false;
};

/// The policy search of the learning loop: from the previous policy and the request's fresh
/// random starts (in parallel), keeping the lowest J; from the fallback when the previous
/// policy cannot be evaluated; once more from a fresh policy when it made no progress. Reports
/// each start's outcome, and warns when the kept start cannot be evaluated or when evaluations
/// failed.
PolicySearchOutcome policySearchStage(const PolicyEvaluationProblem& problem,
                                      const PolicySearchRequest& request,
                                      PolicyLearningSettings settings, const StageReport& report,
                                      const std::string& label);

/// Applies a policy to the system once: the stage's link to a plant (or a robot).
using ApplyPolicy = std::function<ScenarioRollout(const RolloutRequest&)>;

/// One trial on the system, judged.
struct AppliedTrial {
  ScenarioRollout rollout;
  /// Its real cost and success; empty when the cost cannot be computed (warned about; such a
  /// trial is not solved).
  std::optional<TrialOutcome> outcome;
  std::string scoringFailure;  ///< why, when `outcome` is empty
};

/// The apply stage: the request's policy (or its random or replayed actions) applied once
/// through `apply`, a warning when the rollout stopped on a numerical failure (the steps before
/// it are kept), and the trial judged by `scoring`. `pilco run` and `pilco rollout` apply
/// through it. `beforeScoring` (optional) is called between the two (a run's fault-injection
/// probe). Failures of the system itself (an I/O error of a robot's command) propagate.
AppliedTrial applyPolicyStage(const RolloutRequest& request, const ApplyPolicy& apply,
                              const TrialScoring& scoring, const StageReport& report,
                              const std::string& label, const std::function<void()>& beforeScoring = {});

/// A policy judged on a model and, optionally, on the plant: what `pilco evaluate` reports.
struct PolicyAssessment {
  ValueResult value;       ///< J (and dJ/dp when asked for) on the model
  Trajectory prediction;   ///< the predicted state and cost distribution from the first start mean
  std::vector<ScenarioRollout> rollouts;  ///< real rollouts, trial k with the seed a run gives trial k
  std::vector<TrialOutcome> outcomes;     ///< their real costs and success
  std::vector<Vec> realCosts;             ///< per rollout, the immediate cost at t = 0..H
};

/// What `evaluatePolicyStage` computes besides J on the model.
struct PolicyAssessmentRequest {
  bool gradient = false;   ///< dJ/dp as well
  Index rollouts = 0;      ///< real rollouts
  std::uint64_t seed = 1;  ///< rollout k uses trialSeed(seed, k), the seed a run gives trial k
  Index horizon = 1;       ///< steps per rollout
  std::string policySource;  ///< for the rollouts' file comments
};

/// The scenario's request: its seed and horizon.
PolicyAssessmentRequest policyAssessmentRequest(const Scenario& scenario, bool gradient, Index rollouts,
                                                std::string policySource);

/// The scenario's plant as the stage's system (the scenario must outlive it).
ApplyPolicy scenarioPlant(const Scenario& scenario);

/// Evaluates `policy` on the problem's model (with dJ/dp when asked for) and applies it
/// `request.rollouts` times through `apply`, each rollout judged by `scoring`. Numerical
/// failures propagate.
PolicyAssessment evaluatePolicyStage(const PolicyEvaluationProblem& problem, const Policy& policy,
                                     const PolicyAssessmentRequest& request, const TrialScoring& scoring,
                                     const ApplyPolicy& apply);

/// Whether a policy search ended without evaluating its start.
bool startFailed(const PolicyLearningResult& r);

}  // namespace pilco
