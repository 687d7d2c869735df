#include "pilco/learn/policy_evaluator.hpp"

#include <map>
#include <mutex>

#include "pilco/core/error.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/learn/start_state.hpp"

namespace pilco {
namespace {

/// The CPU moment-matching propagation of propagation/value.hpp.
class CpuPolicyEvaluator final : public PolicyEvaluator {
 public:
  explicit CpuPolicyEvaluator(const PolicyEvaluationProblem& problem) : problem_(problem) {}
  [[nodiscard]] ValueResult evaluate(const Policy& policy, bool gradient) const override {
    return evaluatePolicy(problem_, policy, gradient);
  }

 private:
  const PolicyEvaluationProblem& problem_;
};

struct EvaluatorRegistry {
  std::mutex mutex;
  std::map<std::string, PolicyEvaluatorFactory, std::less<>> factories{
      {"cpu", [](const PolicyEvaluationProblem& p) { return std::make_unique<CpuPolicyEvaluator>(p); }}};
};

EvaluatorRegistry& registry() {
  static EvaluatorRegistry r;
  return r;
}

/// The registered names; the caller holds the registry's mutex.
std::vector<std::string> namesOf(const EvaluatorRegistry& r) {
  std::vector<std::string> names;
  for (const auto& entry : r.factories) names.push_back(entry.first);
  return names;
}

}  // namespace

PolicyEvaluationProblem evaluationProblem(const Scenario& scenario, const GpPredictor& dynamics,
                                          const Cost& cost) {
  const StartDistribution start = predictionStart(scenario);
  PolicyEvaluationProblem p;
  p.startMeans = start.means;
  p.startCovariance = start.covariance;
  p.layout = scenario.layout;
  p.dynamics = &dynamics;
  p.cost = &cost;
  p.horizon = static_cast<int>(scenario.learning.horizon);
  p.discount = scenario.cost.discount;
  return p;
}

ValueResult evaluatePolicy(const PolicyEvaluationProblem& problem, const Policy& policy,
                           bool gradient) {
  if (problem.dynamics == nullptr || problem.cost == nullptr)
    throw InvalidArgument("evaluatePolicy: the problem has no dynamics model or cost");
  return value(problem.startMeans, problem.startCovariance, problem.layout, *problem.dynamics,
               policy, *problem.cost, problem.horizon, problem.discount, gradient);
}

void registerPolicyEvaluator(const std::string& name, PolicyEvaluatorFactory factory) {
  if (name.empty() || !factory) throw InvalidArgument("registerPolicyEvaluator: a name and a factory are needed");
  EvaluatorRegistry& r = registry();
  const std::lock_guard<std::mutex> guard(r.mutex);
  r.factories[name] = std::move(factory);
}

std::unique_ptr<PolicyEvaluator> makePolicyEvaluator(const PolicyEvaluationProblem& problem,
                                                     std::string_view name) {
  PolicyEvaluatorFactory factory;
  {
    EvaluatorRegistry& r = registry();
    const std::lock_guard<std::mutex> guard(r.mutex);
    const auto found = r.factories.find(name);
    if (found == r.factories.end()) {
      throw InvalidArgument("unknown policy evaluator '" + std::string(name) + "' (registered: " +
                            spec::joinNames(namesOf(r)) + ")");
    }
    factory = found->second;
  }
  return factory(problem);
}

std::vector<std::string> policyEvaluatorNames() {
  EvaluatorRegistry& r = registry();
  const std::lock_guard<std::mutex> guard(r.mutex);
  return namesOf(r);
}

}  // namespace pilco
