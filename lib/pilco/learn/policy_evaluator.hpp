#pragma once
// Policy evaluation for the policy search: the expected cumulative cost J(p) of a policy on a
// learned dynamics model, and its gradient. The search calls a PolicyEvaluator; the CPU
// moment-matching propagation (propagation/value.hpp) is the built-in one, registered as
// "cpu". Another back end (a GPU, several machines) implements the interface, registers a
// factory under its own name, and is chosen by PolicyLearningSettings::evaluator without any
// change to the learning loop.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/cost/cost.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/propagation/value.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

/// Everything J(p) depends on besides p. Points to the model and cost: they must outlive it.
struct PolicyEvaluationProblem {
  Mat startMeans;       ///< D x K
  Mat startCovariance;  ///< D x D
  StateLayout layout;
  const GpPredictor* dynamics = nullptr;
  const Cost* cost = nullptr;
  int horizon = 1;
  double discount = 1.0;
};

/// The scenario's problem: its start distribution (predictionStart), layout, horizon and
/// discount, with the given model and cost.
PolicyEvaluationProblem evaluationProblem(const Scenario& scenario, const GpPredictor& dynamics,
                                          const Cost& cost);

/// J and, with `gradient`, dJ/dp in the policy's parameter order, on the CPU.
ValueResult evaluatePolicy(const PolicyEvaluationProblem& problem, const Policy& policy,
                           bool gradient);

/// J(p) and dJ/dp of one problem, for any policy of its shape. An evaluation that breaks down
/// numerically throws NumericalError (the search then cuts its step back).
class PolicyEvaluator {
 public:
  virtual ~PolicyEvaluator() = default;
  [[nodiscard]] virtual ValueResult evaluate(const Policy& policy, bool gradient) const = 0;
};

/// Builds an evaluator for a problem (which outlives it).
using PolicyEvaluatorFactory =
    std::function<std::unique_ptr<PolicyEvaluator>(const PolicyEvaluationProblem& problem)>;

/// Registers a back end under `name` (replacing one of that name). Thread-safe.
void registerPolicyEvaluator(const std::string& name, PolicyEvaluatorFactory factory);

/// The evaluator `name` for the problem. Throws InvalidArgument for an unknown name, listing
/// the registered ones.
std::unique_ptr<PolicyEvaluator> makePolicyEvaluator(const PolicyEvaluationProblem& problem,
                                                     std::string_view name = "cpu");

/// The registered names, sorted ("cpu" among them).
std::vector<std::string> policyEvaluatorNames();

}  // namespace pilco
