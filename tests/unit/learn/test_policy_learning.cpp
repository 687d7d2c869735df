// Policy evaluation and optimisation on the cart-pole pipeline of the reference vectors
// (scenario_cartPole.json: the model trained on 3 rollouts, the initial policy, and the policy
// after 20 line searches of the original's minimize), and recovery from failed evaluations.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/learn/policy_learning.hpp"
#include "pilco/learn/stages.hpp"
#include "pilco/learn/start_state.hpp"
#include "pilco/scenario/scenario.hpp"
#include "propagation/fixtures.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

const std::string kRoot = std::string(PILCO_REFERENCE_DIR) + "/../../..";

struct Pipeline {
  YAML::Node settings, inputs, out;
  GpModel model;
  std::unique_ptr<GpPredictor> gp;
  std::unique_ptr<Cost> cost;
  PolicyEvaluationProblem problem;
};

Pipeline pipeline() {
  Pipeline p;
  const auto c = referenceCases("scenario_cartPole.json").front();
  p.settings = c["inputs"]["settings"];
  p.inputs = c["inputs"];
  p.out = c["outputs"];
  p.model.inputs = matrix(p.out["dynmodel"]["inputs"]);
  p.model.targets = matrix(p.out["dynmodel"]["targets"]);
  p.model.hyp = matrix(p.out["dynmodel"]["hyp"]);
  p.gp = std::make_unique<GpPredictor>(p.model, GpKind::Full);
  // The scenario's own cost and start: configs/cartpole.yaml is the original's settings_cp.m.
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  p.cost = buildCost(sc);
  p.problem = evaluationProblem(sc, *p.gp, *p.cost);
  return p;
}

std::unique_ptr<Policy> referencePolicy(const Pipeline& p, const char* which) {
  return squashedRbfFromReference(p.out[which]["policy_p"], p.settings["policy_maxU"]);
}

/// A cost that fails (NumericalError, or NaN) on the calls numbered in [from, to).
class FailingCost final : public Cost {
 public:
  FailingCost(const Cost& inner, long from, long to, bool nan) : inner_(inner), from_(from), to_(to), nan_(nan) {}
  [[nodiscard]] Index dim() const override { return inner_.dim(); }
  mutable long calls = 0;

 private:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives d) const override {
    const long call = calls++;
    CostMoments c = inner_.evaluate(m, s, d);
    if (call >= from_ && call < to_) {
      if (!nan_) throw NumericalError("Cholesky factorisation failed (test)");
      c.L = std::numeric_limits<double>::quiet_NaN();
    }
    return c;
  }
  const Cost& inner_;
  long from_, to_;
  bool nan_;
};

}  // namespace

TEST_CASE("policy evaluation: the scenario's start, J and dJ/dp of the reference pipeline", "[learn][reference]") {
  const Pipeline p = pipeline();
  requireClose(p.problem.startMeans, vector(p.inputs["mu0Sim"]), 0, 1e-15, "mu0Sim");
  requireClose(p.problem.startCovariance, matrix(p.inputs["S0Sim"]), 1e-15, 1e-15, "S0Sim");
  REQUIRE(p.problem.horizon == static_cast<int>(number(p.settings["H"])));
  REQUIRE(p.problem.discount == number(p.settings["cost"]["gamma"]));
  // The pipeline is ill-conditioned (see test_propagation_reference.cpp): rounding alone moves
  // the gradient by about 1e-7 of its scale, by an amount that depends on the CPU the code was
  // compiled for (-march=native picks other instructions and summation orders). That amount is
  // measured here: the model's training targets moved by one ulp each (the size of one
  // rounding) move dJ/dp by `sensitivity` of its scale; the gradient is compared at 1e-7 of its
  // scale or at ten times that sensitivity, whichever is larger. The targets move in three
  // patterns, and the largest effect counts: alternately down and up (whose changes largely
  // cancel in the model's sums, so that alone it underestimates: 5e-9 of the scale where all
  // down gives 6e-8), all down and all up.
  std::vector<Pipeline> nudged;
  nudged.reserve(3);  // each predictor refers to its own pipeline's model: no reallocation
  for (const int pattern : {0, 1, 2}) {
    Pipeline& q = nudged.emplace_back(pipeline());
    for (Index i = 0; i < q.model.targets.size(); ++i) {
      double& y = q.model.targets.data()[i];
      const bool down = pattern == 0 ? i % 2 == 0 : pattern == 1;
      y = std::nextafter(y, down ? -1e300 : 1e300);
    }
    q.gp = std::make_unique<GpPredictor>(q.model, GpKind::Full);
    q.problem.dynamics = q.gp.get();
  }
  for (const char* which : {"initial_policy", "optimised_policy"}) {
    const auto policy = referencePolicy(p, which);
    const ValueResult r = evaluatePolicy(p.problem, *policy, true);
    requireClose(Mat::Constant(1, 1, r.J), matrix(p.out[which]["J"]), 1e-8, 1e-10, std::string(which) + " J");
    const Mat ref = matrix(p.out[which]["dJdp_unwrapped"]);
    const double scale = ref.cwiseAbs().maxCoeff();
    double sensitivity = 0.0;
    for (const Pipeline& q : nudged) {
      const ValueResult moved = evaluatePolicy(q.problem, *policy, true);
      sensitivity = std::max(sensitivity, (moved.dJdp - r.dJdp).cwiseAbs().maxCoeff() / scale);
    }
    REQUIRE(sensitivity < 1e-6);  // rounding-sized, not a broken perturbation
    const double tolerance = std::max(1e-7, 10 * sensitivity);
    WARN(which << ": dJ/dp moves by " << sensitivity << " of its scale under one-ulp changes of the targets");
    requireClose(r.dJdp, ref, tolerance, tolerance * scale, std::string(which) + " dJdp");
    requireClose(policy->params(), matrix(p.out[which]["p_unwrapped"]), 0, 1e-15, std::string(which) + " p");
  }
}

TEST_CASE("policy optimisation: 20 Ipopt iterations lower J at least as far as the original's 20 line searches",
          "[learn][reference]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  const Mat fX = matrix(p.out["optimised_policy"]["fX"]);
  const double referenceJ = number(p.out["optimised_policy"]["J"]);
  REQUIRE(fX(fX.rows() - 1, 0) == referenceJ);
  PolicyLearningSettings settings;
  settings.maxIterations = 20;
  std::vector<PolicyLearningProgress> seen;
  settings.progress = [&](const PolicyLearningProgress& pr) { seen.push_back(pr); };
  const PolicyLearningResult r = learnPolicy(p.problem, *start, settings);
  CHECK(r.initialValue == Approx(fX(0, 0)).epsilon(1e-8));
  CHECK(r.iterations <= 20);
  CHECK(r.status == OptimiserStatus::MaximumIterationsExceeded);
  CHECK(r.value <= referenceJ);
  // The result is a policy whose J is what was reported.
  CHECK(evaluatePolicy(p.problem, *r.policy, false).J == Approx(r.value).epsilon(1e-12));
  REQUIRE_FALSE(seen.empty());
  CHECK(seen.back().bestValue == Approx(r.value).epsilon(1e-12));
  WARN("J after 20 iterations: " << r.value << " (reference " << referenceJ << "), " << r.evaluations
                                 << " evaluations, " << r.seconds << " s");
}

TEST_CASE("policy optimisation: computing dJ/dp only at accepted points takes the same search", "[learn]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  PolicyLearningSettings settings;
  settings.maxIterations = 30;
  settings.lazyGradient = false;
  std::vector<PolicyLearningProgress> eagerTrace, lazyTrace;
  settings.progress = [&](const PolicyLearningProgress& pr) { eagerTrace.push_back(pr); };
  const PolicyLearningResult eager = learnPolicy(p.problem, *start, settings);
  settings.lazyGradient = true;
  settings.progress = [&](const PolicyLearningProgress& pr) { lazyTrace.push_back(pr); };
  const PolicyLearningResult lazy = learnPolicy(p.problem, *start, settings);
  CHECK(lazy.policy->params() == eager.policy->params());
  CHECK(lazy.value == eager.value);
  CHECK(lazy.iterations == eager.iterations);
  CHECK(lazy.evaluations == eager.evaluations);
  CHECK(eager.gradientEvaluations == eager.evaluations);
  CHECK(lazy.gradientEvaluations < lazy.evaluations);
  REQUIRE(lazyTrace.size() == eagerTrace.size());
  for (std::size_t i = 0; i < lazyTrace.size(); ++i) {
    CHECK(lazyTrace[i].value == eagerTrace[i].value);
    CHECK(lazyTrace[i].evaluations == eagerTrace[i].evaluations);
  }
}

TEST_CASE("policy optimisation: failed evaluations (Cholesky failure, NaN) are cut back and reported",
          "[learn]") {
  Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  const long H = p.problem.horizon;
  for (const bool nan : {false, true}) {
    // The cost is evaluated once per step, H times per policy evaluation, and an evaluation
    // ends at its first exception: either way, evaluations 3 and 4 fail.
    FailingCost failing(*p.cost, 2 * H, nan ? 4 * H : 2 * H + 2, nan);
    PolicyEvaluationProblem problem = p.problem;
    problem.cost = &failing;
    PolicyLearningSettings settings;
    settings.maxIterations = 10;
    std::vector<std::string> failures;
    settings.onFailure = [&](const std::string& m) { failures.push_back(m); };
    const PolicyLearningResult r = learnPolicy(problem, *start, settings);
    CHECK(r.failedEvaluations == 2);
    if (!nan) {
      REQUIRE(failures.size() == 2);
      CHECK(failures[0].find("Cholesky") != std::string::npos);
    }
    CHECK(std::isfinite(r.value));
    CHECK(r.value < r.initialValue);
  }
}

TEST_CASE("policy optimisation: a start that cannot be evaluated is kept, not fatal", "[learn]") {
  Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  FailingCost failing(*p.cost, 0, 1'000'000, false);
  PolicyEvaluationProblem problem = p.problem;
  problem.cost = &failing;
  const PolicyLearningResult r = learnPolicy(problem, *start, PolicyLearningSettings{});
  CHECK(r.status == OptimiserStatus::StartPointFailed);
  CHECK(std::isnan(r.value));
  CHECK(r.policy->params() == start->params());
}

TEST_CASE("policy optimisation: evaluation limit, bounds and the stop flag", "[learn]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  {
    PolicyLearningSettings settings;
    settings.maxEvaluations = 5;
    const PolicyLearningResult r = learnPolicy(p.problem, *start, settings);
    CHECK(r.status == OptimiserStatus::MaximumEvaluationsExceeded);
    CHECK(r.evaluations == 5);
  }
  {
    PolicyLearningSettings settings;
    settings.maxIterations = 5;
    settings.parameterMin = -1.0;
    settings.parameterMax = 1.0;
    const PolicyLearningResult r = learnPolicy(p.problem, *start, settings);
    CHECK(r.policy->params().maxCoeff() <= 1.0);
    CHECK(r.policy->params().minCoeff() >= -1.0);
  }
  {
    std::atomic<bool> stop{false};
    PolicyLearningSettings settings;
    settings.stop = &stop;
    settings.progress = [&](const PolicyLearningProgress& pr) {
      if (pr.iteration == 3) stop = true;
    };
    const PolicyLearningResult r = learnPolicy(p.problem, *start, settings);
    CHECK(r.interrupted);
    CHECK(r.iterations == 3);
  }
}

TEST_CASE("policy optimisation settings come from the scenario's learning block", "[learn]") {
  Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  PolicyLearningSettings s = policyLearningSettings(sc);
  CHECK(s.maxIterations == 150);
  CHECK(s.maxEvaluations == 150 * 30);  // the original's 150 line searches of at most 30 evaluations
  CHECK(s.memory == 100);
  CHECK(s.tolerance == 1e-6);
  CHECK(std::isinf(s.parameterMin));
  sc.learning.optimiser.parameterMin = -20;
  sc.learning.optimiser.parameterMax = 20;
  sc.learning.optimiser.evaluationsPerIteration = 4;
  s = policyLearningSettings(sc);
  CHECK(s.parameterMin == -20);
  CHECK(s.parameterMax == 20);
  CHECK(s.maxEvaluations == 600);
  CHECK(s.maxStep == 10.0);
  CHECK(s.skipPredictedRejections);
  sc.learning.optimiser.skipPredictedRejections = false;
  CHECK_FALSE(policyLearningSettings(sc).skipPredictedRejections);
  CHECK(policyLearningSettings(loadScenario(kRoot + "/configs/double_pendulum.yaml")).maxStep == 1.0);
  sc.learning.optimiser.maxEvaluations = 150;  // the unicycle's: evaluations, not iterations
  CHECK(policyLearningSettings(sc).maxEvaluations == 150);
  CHECK(policyLearningSettings(loadScenario(kRoot + "/configs/unicycle.yaml")).maxEvaluations == 150);
}

TEST_CASE("policy evaluation: the UCB exploration term adds kappa times the cost's std per step", "[learn]") {
  const Pipeline p = pipeline();
  const auto policy = referencePolicy(p, "initial_policy");
  Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  constexpr double kappa = -0.5;
  sc.costBlock["exploration"] = kappa;
  const auto exploring = buildCost(sc);
  PolicyEvaluationProblem problem = p.problem;
  problem.cost = exploring.get();
  const double plain = evaluatePolicy(p.problem, *policy, false).J;
  const ValueResult explored = evaluatePolicy(problem, *policy, true);
  const Trajectory t = predictTrajectory(p.problem.startMeans.col(0), p.problem.startCovariance, p.problem.layout,
                                         *p.gp, *policy, *p.cost, p.problem.horizon);
  double stdSum = 0;
  for (int k = 1; k <= p.problem.horizon; ++k) stdSum += t.costStd[static_cast<std::size_t>(k)];
  CHECK(explored.J == Approx(plain + kappa * stdSum).epsilon(1e-10));
  CHECK(explored.J < plain);
  // Its gradient differs from the plain one (the exploration term depends on p).
  const ValueResult plainGrad = evaluatePolicy(p.problem, *policy, true);
  CHECK((explored.dJdp - plainGrad.dJdp).norm() > 1e-3 * plainGrad.dJdp.norm());
  // Central differences of the exploring J in a few parameters (the centres and targets).
  const Vec p0 = policy->params();
  auto moved = policy->clone();
  // Step 3e-5: this model is ill-conditioned (J carries rounding noise of about 1e-10 relative,
  // where the GP prediction repairs covariances that rounding made indefinite).
  for (const Index i : {Index{7}, Index{20}, Index{45}, Index{58}, Index{66}}) {
    constexpr double h = 3e-5;
    Vec q = p0;
    q(i) += h;
    moved->setParams(q);
    const double up = evaluatePolicy(problem, *moved, false).J;
    q(i) -= 2 * h;
    moved->setParams(q);
    const double down = evaluatePolicy(problem, *moved, false).J;
    const double fd = (up - down) / (2 * h);
    INFO("parameter " << i << ": fd " << fd << ", analytic " << explored.dJdp(i) << ", J " << explored.J);
    CHECK(std::abs(fd - explored.dJdp(i)) <= 1e-5 * std::max(1.0, explored.dJdp.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("policy optimisation: the step limit bounds every parameter's change per iteration", "[learn]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  PolicyLearningSettings settings;
  settings.maxIterations = 8;
  settings.maxStep = 0.05;
  const PolicyLearningResult r = learnPolicy(p.problem, *start, settings);
  CHECK(r.limitedSteps > 0);
  CHECK(r.value < r.initialValue);
  // Within maxStep of the start per iteration at most.
  const double moved = (r.policy->params() - start->params()).lpNorm<Eigen::Infinity>();
  CHECK(moved <= settings.maxStep * static_cast<double>(r.iterations) * (1 + 1e-12));
  settings.maxStep = 0;
  const PolicyLearningResult free = learnPolicy(p.problem, *start, settings);
  CHECK(free.limitedSteps == 0);
  CHECK((free.policy->params() - start->params()).lpNorm<Eigen::Infinity>() > moved);
}

TEST_CASE("policy optimisation: max_length_scale bounds the policy's length-scales alone", "[learn]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  const std::vector<Index> idx = start->logLengthScaleIndices();
  REQUIRE(!idx.empty());
  const Vec x0 = start->params();
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (Index i : idx) {
    lowest = std::min(lowest, x0(i));
    highest = std::max(highest, x0(i));
  }
  REQUIRE(lowest < highest);
  PolicyLearningSettings settings;
  settings.maxIterations = 10;
  const PolicyLearningResult free = learnPolicy(p.problem, *start, settings);
  // A bound at the start's shortest length-scale: every other one starts on it.
  settings.maxLengthScale = std::exp(lowest);
  const PolicyLearningResult bounded = learnPolicy(p.problem, *start, settings);
  CHECK(bounded.value < bounded.initialValue);
  CHECK(bounded.value != free.value);
  const Vec x = bounded.policy->params();
  std::vector<bool> isLengthScale(static_cast<std::size_t>(x.size()), false);
  for (Index i : idx) {
    isLengthScale[static_cast<std::size_t>(i)] = true;
    CHECK(x(i) <= lowest + 1e-12 * std::abs(lowest));
  }
  // Only the length-scales are bounded: some other parameter ends above the bound.
  bool otherAbove = false;
  for (Index i = 0; i < x.size(); ++i)
    otherAbove = otherAbove || (!isLengthScale[static_cast<std::size_t>(i)] && x(i) > lowest + 0.1);
  CHECK(otherAbove);
  // The scenario key: 0 (none) by default, the bound in the input's units.
  Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  CHECK(sc.learning.optimiser.maxLengthScale == 0);
  sc.learning.optimiser.maxLengthScale = 7.5;
  CHECK(policyLearningSettings(sc).maxLengthScale == 7.5);
}

TEST_CASE("policy optimisation: the stopping rule ends a search that no longer improves", "[learn][stop]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  // Without the rule: 12 iterations, the best J after each.
  PolicyLearningSettings free;
  free.maxIterations = 12;
  std::vector<double> best;
  free.progress = [&](const PolicyLearningProgress& pr) { best.push_back(pr.bestValue); };
  const PolicyLearningResult all = learnPolicy(p.problem, *start, free);
  REQUIRE(best.size() >= 8);
  // The rule with a window of 3 and a tolerance just above the relative improvement over the
  // window ending at iteration 6 stops there or earlier, with its own status; the result is the
  // best point so far.
  const std::size_t stopAt = 6;
  const double improvement = (best[stopAt - 3] - best[stopAt]) / std::abs(best[stopAt]);
  PolicyLearningSettings rule = free;
  rule.stallIterations = 3;
  rule.stallTolerance = improvement * 1.0001;
  std::vector<double> seen;
  rule.progress = [&](const PolicyLearningProgress& pr) { seen.push_back(pr.bestValue); };
  const PolicyLearningResult stopped = learnPolicy(p.problem, *start, rule);
  CHECK(stopped.status == OptimiserStatus::Stalled);
  CHECK_FALSE(stopped.interrupted);
  CHECK(seen.size() <= stopAt + 1);
  CHECK(seen.size() >= 4);
  CHECK(stopped.value == Approx(seen.back()).epsilon(1e-12));
  // Every window before the stop improved by more than the tolerance.
  for (std::size_t k = 3; k + 1 < seen.size(); ++k)
    CHECK(seen[k - 3] - seen[k] > rule.stallTolerance * std::abs(seen[k]));
  // A tolerance of zero never stops a search that still improves.
  rule.stallTolerance = 0.0;
  CHECK(learnPolicy(p.problem, *start, rule).status == all.status);
  // The wall-time cap.
  PolicyLearningSettings capped = free;
  capped.maxSeconds = 1e-9;
  const PolicyLearningResult timed = learnPolicy(p.problem, *start, capped);
  CHECK(timed.status == OptimiserStatus::TimeLimit);
  CHECK(timed.iterations <= 1);
  CHECK(timed.evaluationSeconds <= timed.seconds);
  CHECK(timed.evaluationSeconds > 0);
}

TEST_CASE("policy optimisation from several starts keeps the lowest J, whatever ran in parallel",
          "[learn][multistart]") {
  const Pipeline p = pipeline();
  const auto initial = referencePolicy(p, "initial_policy");
  const auto optimised = referencePolicy(p, "optimised_policy");
  auto scaled = initial->clone();
  scaled->setParams(0.5 * initial->params());
  // The same start twice: equal results, and the first of them wins a tie.
  const std::vector<const Policy*> starts{initial.get(), optimised.get(), scaled.get(), optimised.get()};
  PolicyLearningSettings settings;
  settings.maxIterations = 4;
  Index reports = 0;
  settings.progress = [&](const PolicyLearningProgress&) { ++reports; };
  const MultiStartResult multi = learnPolicyFromStarts(p.problem, starts, settings);
  REQUIRE(multi.searches.size() == starts.size());
  CHECK_FALSE(multi.interrupted);

  // Each search equals the same search run alone (which has all threads for its evaluations).
  PolicyLearningSettings alone = settings;
  alone.progress = nullptr;
  Index expectedBest = 0;
  std::vector<double> values;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const PolicyLearningResult r = learnPolicy(p.problem, *starts[k], alone);
    CAPTURE(k);
    CHECK(multi.searches[k].value == r.value);
    CHECK(multi.searches[k].evaluations == r.evaluations);
    CHECK(multi.searches[k].policy->params() == r.policy->params());
    values.push_back(r.value);
    if (r.value < values[static_cast<std::size_t>(expectedBest)]) expectedBest = static_cast<Index>(k);
  }
  CHECK(multi.best == expectedBest);
  CHECK(multi.best != 3);  // the repeated start never beats its first copy
  CHECK(values[1] == values[3]);
  for (const double v : values) CHECK(multi.searches[static_cast<std::size_t>(multi.best)].value <= v);
  // Progress reports come from the first search only.
  CHECK(reports == multi.searches[0].iterations + 1);
  CHECK_THROWS_AS(learnPolicyFromStarts(p.problem, {}, settings), InvalidArgument);
}

TEST_CASE("policy search stage: a fresh start replaces the previous policy only by more than the margin",
          "[learn][multistart]") {
  const Pipeline p = pipeline();
  const auto initial = referencePolicy(p, "initial_policy");
  const auto optimised = referencePolicy(p, "optimised_policy");
  PolicyLearningSettings settings;
  settings.maxIterations = 4;
  // The previous policy is the initial one, the fresh start the original's optimised policy:
  // its search ends lower.
  const auto search = [&](double margin) {
    PolicySearchRequest request;
    request.previous = initial.get();
    request.freshStarts = 1;
    request.freshStartMargin = margin;
    request.restartWhenStuck = false;
    request.drawPolicy = [&](Rng&) { return optimised->clone(); };
    std::vector<std::string> said;
    const StageReport report{[&](const std::string& m) { said.push_back(m); }, [](const std::string&) {}, {}};
    PolicySearchOutcome out = policySearchStage(p.problem, request, settings, report, "");
    return std::pair{std::move(out), said};
  };
  const auto [lowest, saidLowest] = search(0.0);
  REQUIRE(lowest.start == "fresh 1");
  REQUIRE(lowest.otherStarts.size() == 1);
  const double fromPrevious = lowest.otherStarts[0].predictedCost;
  const double fromFresh = lowest.result.value;
  REQUIRE(fromFresh < fromPrevious);
  const double gain = (fromPrevious - fromFresh) / fromPrevious;
  CAPTURE(fromPrevious, fromFresh, gain);

  const auto [within, saidWithin] = search(0.999 * gain);
  CHECK(within.start == "fresh 1");
  CHECK(within.result.value == fromFresh);

  const auto [kept, saidKept] = search(std::min(1.001 * gain, 0.999));
  CHECK(kept.start == "previous");
  CHECK(kept.result.value == fromPrevious);
  REQUIRE(kept.otherStarts.size() == 1);
  CHECK(kept.otherStarts[0].start == "fresh 1");
  CHECK(kept.otherStarts[0].predictedCost == fromFresh);
  CHECK(std::any_of(saidKept.begin(), saidKept.end(), [](const std::string& m) {
    return m.find("fresh 1 policy") != std::string::npos && m.find("the lowest, but not by the margin") != std::string::npos;
  }));
}

namespace {

/// A back end that counts its evaluations and delegates to the CPU evaluator.
class CountingEvaluator final : public PolicyEvaluator {
 public:
  CountingEvaluator(const PolicyEvaluationProblem& problem, std::atomic<long>& calls,
                    std::atomic<long>& gradientCalls)
      : cpu_(makePolicyEvaluator(problem, "cpu")), calls_(calls), gradientCalls_(gradientCalls) {}
  [[nodiscard]] ValueResult evaluate(const Policy& policy, bool gradient) const override {
    ++calls_;
    if (gradient) ++gradientCalls_;
    return cpu_->evaluate(policy, gradient);
  }

 private:
  std::unique_ptr<PolicyEvaluator> cpu_;
  std::atomic<long>& calls_;
  std::atomic<long>& gradientCalls_;
};

}  // namespace

TEST_CASE("policy optimisation evaluates J through the policy evaluator it names", "[learn][evaluator]") {
  const Pipeline p = pipeline();
  const auto start = referencePolicy(p, "initial_policy");
  std::atomic<long> calls{0}, gradientCalls{0};
  registerPolicyEvaluator("counting", [&](const PolicyEvaluationProblem& problem) {
    return std::make_unique<CountingEvaluator>(problem, calls, gradientCalls);
  });
  const std::vector<std::string> names = policyEvaluatorNames();
  CHECK(std::find(names.begin(), names.end(), "cpu") != names.end());
  CHECK(std::find(names.begin(), names.end(), "counting") != names.end());

  PolicyLearningSettings settings;
  settings.maxIterations = 5;
  const PolicyLearningResult cpu = learnPolicy(p.problem, *start, settings);
  CHECK(calls == 0);
  settings.evaluator = "counting";
  const PolicyLearningResult counted = learnPolicy(p.problem, *start, settings);
  // One call per point without dJ/dp, except the start; one with it at the start and at each
  // point the line search accepted.
  CHECK(calls - gradientCalls + 1 == counted.evaluations);
  CHECK(gradientCalls == counted.gradientEvaluations);
  // The same numbers, so the same search.
  CHECK(counted.value == cpu.value);
  CHECK(counted.policy->params() == cpu.policy->params());

  settings.evaluator = "no_such_back_end";
  REQUIRE_THROWS_AS(learnPolicy(p.problem, *start, settings), InvalidArgument);
  REQUIRE_THROWS_WITH(learnPolicy(p.problem, *start, settings),
                      Catch::Matchers::Contains("unknown policy evaluator 'no_such_back_end'") &&
                          Catch::Matchers::Contains("cpu"));
}

TEST_CASE("the evaluation stage gives the model's J, the prediction and rollouts with a run's trial seeds",
          "[learn][stages]") {
  const Pipeline p = pipeline();
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  const auto policy = referencePolicy(p, "initial_policy");
  const PolicyAssessment a = evaluatePolicyStage(p.problem, *policy, policyAssessmentRequest(sc, true, 2, "reference policy"),
                                                 trialScoring(sc), scenarioPlant(sc));
  CHECK(a.value.J == Approx(evaluatePolicy(p.problem, *policy, false).J).epsilon(1e-12));
  CHECK(a.value.dJdp.size() == policy->numParams());
  const auto H = static_cast<std::size_t>(sc.learning.horizon);
  CHECK(a.prediction.costMean.size() == H + 1);
  REQUIRE(a.rollouts.size() == 2);
  REQUIRE(a.outcomes.size() == 2);
  REQUIRE(a.realCosts.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(a.rollouts[k].seed == trialSeed(sc.seed, static_cast<Index>(k)));
    CHECK(a.realCosts[k].size() == sc.learning.horizon + 1);
    CHECK(a.outcomes[k].realCost == Approx(a.realCosts[k].tail(sc.learning.horizon).sum()).epsilon(1e-12));
  }
}

TEST_CASE("the evaluation stage applies the policy through the system it is given", "[learn][stages]") {
  // The stage knows no scenario: a system that is not the scenario's plant (here: the plant,
  // with the requests recorded) gets every rollout with its seed, horizon and policy.
  const Pipeline p = pipeline();
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  const auto policy = referencePolicy(p, "initial_policy");
  std::vector<std::uint64_t> seeds;
  std::vector<Index> horizons;
  const ApplyPolicy plant = scenarioPlant(sc);
  const ApplyPolicy recorded = [&](const RolloutRequest& r) {
    seeds.push_back(r.seed);
    horizons.push_back(r.horizon);
    REQUIRE(r.policy);
    CHECK(r.policy->params() == policy->params());
    return plant(r);
  };
  PolicyAssessmentRequest request = policyAssessmentRequest(sc, false, 3, "reference policy");
  request.seed = 77;
  request.horizon = 12;
  const PolicyAssessment a = evaluatePolicyStage(p.problem, *policy, request, trialScoring(sc), recorded);
  REQUIRE(seeds.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(seeds[k] == trialSeed(77, static_cast<Index>(k)));
    CHECK(horizons[k] == 12);
  }
  CHECK(a.value.dJdp.size() == 0);
  REQUIRE(a.rollouts.size() == 3);
}

TEST_CASE("the apply stage judges the trial and warns when the rollout is cut short or its cost "
          "cannot be computed",
          "[learn][stages]") {
  const Pipeline p = pipeline();
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  const auto policy = referencePolicy(p, "initial_policy");
  std::vector<std::string> warnings;
  const StageReport report{{}, [&](const std::string& m) { warnings.push_back(m); }, {}};
  const auto request = [&] {
    RolloutRequest r;
    r.seed = 5;
    r.horizon = sc.learning.horizon;
    r.policy = policy->clone();
    return r;
  };

  SECTION("a whole trial") {
    const AppliedTrial t = applyPolicyStage(request(), scenarioPlant(sc), trialScoring(sc), report, "trial 4: ");
    CHECK(warnings.empty());
    CHECK(t.rollout.seed == 5);
    CHECK(t.rollout.rollout.steps == sc.learning.horizon);
    REQUIRE(t.outcome);
    const TrialOutcome direct = assessTrial(trialScoring(sc), t.rollout);
    CHECK(t.outcome->realCost == direct.realCost);
    CHECK(t.outcome->solved == direct.solved);
    CHECK(t.scoringFailure.empty());
  }
  SECTION("a rollout stopped by a numerical failure keeps its steps and is judged") {
    RolloutRequest r = request();
    r.beforeStep = [](Index t) {
      if (t == 5) throw NumericalError("injected failure");
    };
    const AppliedTrial t = applyPolicyStage(r, scenarioPlant(sc), trialScoring(sc), report, "trial 4: ");
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].rfind("trial 4: the rollout stopped on a numerical failure at step 5: injected failure; the 5 steps before it are kept", 0) == 0);
    CHECK(t.rollout.rollout.steps == 5);
    REQUIRE(t.outcome);
    CHECK_FALSE(t.outcome->solved);
  }
  SECTION("a cost that cannot be computed leaves the trial unjudged") {
    const AppliedTrial t = applyPolicyStage(request(), scenarioPlant(sc), trialScoring(sc), report, "trial 4: ",
                                            [] { throw NumericalError("injected"); });
    CHECK_FALSE(t.outcome);
    CHECK(t.scoringFailure == "injected");
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] == "trial 4: its cost cannot be computed (injected); it counts as not solved");
    CHECK(t.rollout.rollout.steps == sc.learning.horizon);
  }
}
