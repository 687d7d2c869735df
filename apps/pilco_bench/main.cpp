// Timing figures of the moment-matching core at the cart-pole sizes: GP prediction at an
// uncertain input with all derivatives, one propagation step with derivatives, and the
// horizon value with its gradient. Prints the median wall-clock time per call.
//
//   pilco_bench [--quick] [--threads N] [--n N] [--basis B]
//               [--call gp|step|value|plain|train|learn|optimiser|scenarios] [--csv FILE] [--configs DIR]
//
// The GP has n training points, 6 inputs (x, v, dtheta, sin theta, cos theta, u) and 4
// outputs; the policy is a squashed RBF network on 5 inputs with 10 or 100 basis functions.
// `--call train` times GP training instead (one run each): the full GP on n = 300 points of
// random-action cart-pole rollouts, and the FITC GP on n = 1000 points with 300 inducing inputs.
// `--call learn` times one policy optimisation (Ipopt, 150 iterations, the cart-pole
// settings) per n on a GP trained on random-action cart-pole rollouts.
// `--call optimiser` times Ipopt alone: 150 iterations on an objective that costs next to
// nothing, with as many parameters as the cart-pole, pendubot and cart-double-pendulum
// policies, and 10 or 100 quasi-Newton pairs: the optimiser's own time per iteration.
// `--call scenarios` times, for each of the six configs at its own sizes with n = 300 (or --n)
// training points from random rollouts, one GP training, J and J with dJ/dp (min, median,
// max), and writes them as CSV with --csv.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "pilco/core/allocator.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/core/random.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/plant/cart_pole.hpp"
#include "pilco/plant/rollout.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/learn/policy_learning.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/opt/minimise.hpp"
#include "pilco/propagation/value.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "pilco/train/model_io.hpp"
#include "pilco/train/training_data.hpp"

using namespace pilco;

namespace {

struct Problem {
  GpModel model;
  StateLayout layout;
  std::unique_ptr<Policy> policy;
  std::unique_ptr<Cost> cost;
  Vec m0;
  Mat S0;
};

Problem cartPoleProblem(Index n, Index basis, Rng& rng) {
  Problem p;
  // Training inputs spread like swing-up data: positions and velocities of order one, an angle
  // anywhere on the circle, controls within +-10.
  p.model.inputs.resize(n, 6);
  p.model.targets.resize(n, 4);
  for (Index i = 0; i < n; ++i) {
    const double theta = rng.uniform(-M_PI, 2 * M_PI);
    p.model.inputs.row(i) << rng.normal(), 2 * rng.normal(), 3 * rng.normal(), std::sin(theta),
        std::cos(theta), rng.uniform(-10, 10);
    p.model.targets.row(i) << 0.1 * rng.normal(), 0.5 * rng.normal(), rng.normal(), 0.3 * rng.normal();
  }
  p.model.hyp.resize(8, 4);
  for (Index a = 0; a < 4; ++a) {
    p.model.hyp.col(a) << std::log(1.5), std::log(3.0), std::log(4.0), std::log(0.8),
        std::log(0.8), std::log(8.0), std::log(0.5 + 0.2 * a), std::log(0.01);
  }
  p.layout.stateDim = 4;
  p.layout.angles = {3};
  p.layout.policyInputs = {0, 1, 2, 4, 5};
  p.layout.dynamicsInputs = {0, 1, 2, 4, 5};
  p.layout.differenceTargets = {0, 1, 2, 3};

  Mat centres = 0.3 * rng.normalMatrix(basis, 5);
  Mat targets = 0.1 * rng.normalMatrix(basis, 1);
  Mat hyp(7, 1);
  hyp << std::log(1.0), std::log(1.0), std::log(1.0), std::log(0.7), std::log(0.7), 0.0, std::log(0.01);
  p.policy = std::make_unique<SquashedPolicy>(std::make_unique<RbfPolicy>(centres, targets, hyp),
                                              Vec::Constant(1, 10.0));
  p.cost = std::make_unique<DistanceCost>(Vec((Vec(4) << 0, 0, 0, M_PI).finished()), std::vector<Index>{3},
                                          DistanceCost::cartPoleQ(0.6), std::vector<double>{0.25});
  p.m0 = Vec::Zero(4);
  p.S0 = 0.01 * Mat::Identity(4, 4);
  return p;
}

struct Spread {
  double min = 0, median = 0, max = 0;
  int reps = 0;
};

/// Wall-clock milliseconds of f over repeated calls (after one warm-up): min, median, max.
Spread timeCalls(const std::function<void()>& f, double budgetSeconds, int minReps, int maxReps) {
  using clock = std::chrono::steady_clock;
  f();
  std::vector<double> times;
  const auto start = clock::now();
  while (static_cast<int>(times.size()) < maxReps) {
    const auto t0 = clock::now();
    f();
    const auto t1 = clock::now();
    times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (std::chrono::duration<double>(t1 - start).count() > budgetSeconds &&
        static_cast<int>(times.size()) >= minReps)
      break;
  }
  std::sort(times.begin(), times.end());
  return {times.front(), times[times.size() / 2], times.back(), static_cast<int>(times.size())};
}

double medianMilliseconds(const std::function<void()>& f, double budgetSeconds, int maxReps) {
  return timeCalls(f, budgetSeconds, 5, maxReps).median;
}

/// n transitions of random-action cart-pole rollouts (40 steps from N(0, 0.1^2 I), actions
/// uniform in [-10, 10], noise 0.01), as the dynamics model's training set.
TrainingData cartPoleTrainingData(Index n, Rng& rng) {
  const Simulator sim(std::make_shared<CartPole>(), SimulatorSettings{});
  RolloutSettings settings;
  settings.horizon = 40;
  settings.noiseCovariance = 1e-4 * Mat::Identity(4, 4);
  TrainingData data;
  data.inputs.resize(n, 6);
  data.targets.resize(n, 4);
  data.targetNames = {"x", "v", "dtheta", "theta"};
  Index row = 0;
  while (row < n) {
    const Vec start = 0.1 * rng.normalVector(4);
    const Rollout r = rollout(sim, start, [&](const Vec&, Index) { return Vec::Constant(1, rng.uniform(-10, 10)); },
                              settings, rng);
    for (Index t = 0; t < r.steps && row < n; ++t, ++row) {
      const auto x = r.observed.row(t);
      data.inputs.row(row) << x(0), x(1), x(2), std::sin(x(3)), std::cos(x(3)), r.actions(t, 0);
      data.targets.row(row) = r.observed.row(t + 1) - x;
    }
  }
  return data;
}

/// One-step RMSE of a model's posterior mean on held-out transitions, averaged over outputs
/// relative to each target's spread.
double heldOutError(const GpModel& model, const TrainingData& test) {
  const GpPredictor predictor(model, model.induce.empty() ? GpKind::Full : GpKind::Sparse);
  const Mat predicted = predictor.mean(test.inputs);
  double total = 0;
  for (Index a = 0; a < test.targets.cols(); ++a) {
    const Vec err = predicted.col(a) - test.targets.col(a);
    const double spread = std::sqrt((test.targets.col(a).array() - test.targets.col(a).mean()).square().mean());
    total += std::sqrt(err.squaredNorm() / static_cast<double>(err.size())) / spread;
  }
  return total / static_cast<double>(test.targets.cols());
}

TrainingData firstRows(const TrainingData& d, Index n) {
  TrainingData out = d;
  out.inputs = d.inputs.topRows(n);
  out.targets = d.targets.topRows(n);
  return out;
}

void benchTraining() {
  std::printf("GP training (penalised evidence, Ipopt L-BFGS; one run each), cart-pole data, 300 inducing\n"
              "inputs; held-out: one-step RMSE / target spread on 400 other transitions, mean over outputs\n\n");
  std::printf("%-38s %5s %9s %6s %6s %12s %12s %9s  %s\n", "model", "n", "time [s]", "its", "evals",
              "obj. before", "obj. after", "held-out", "status");
  Rng rng(2026);
  const TrainingData all = cartPoleTrainingData(1440, rng);
  TrainingData test = all;
  test.inputs = all.inputs.bottomRows(400);
  test.targets = all.targets.bottomRows(400);
  GpTrainingSettings settings;
  settings.inducingPoints = 300;
  const auto run = [&](const char* name, Index n, const GpModel* previous) {
    const auto t0 = std::chrono::steady_clock::now();
    const GpTrainingResult r = trainDynamicsModel(firstRows(all, n), settings, previous);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.sparse) {
      std::printf("%-38s %5ld %9.2f %6ld %6ld %12.6g %12.6g %9.4f  %s\n", name, static_cast<long>(n), seconds,
                  static_cast<long>(r.sparseIterations), static_cast<long>(r.sparseEvaluations),
                  r.sparseObjectiveBefore, r.sparseObjectiveAfter, heldOutError(r.model, test),
                  statusText(r.sparseStatus).c_str());
    } else {
      std::printf("%-38s %5ld %9.2f %6s %6s %12s %12s %9.4f\n", name, static_cast<long>(n), seconds, "-", "-", "-",
                  "-", heldOutError(r.model, test));
    }
    return r.model;
  };
  run("full GP, 4 outputs", 300, nullptr);
  const GpModel first = run("FITC, first fit (k-means start)", 400, nullptr);
  run("FITC, warm refit after 40 new points", 440, &first);
  run("FITC, first fit (k-means start)", 1000, nullptr);
  // The same with the inducing inputs trained to the variational bound (its value in the
  // objective columns); the model predicts with FITC's equations all the same.
  settings.sparseObjective = InducingObjective::Variational;
  const GpModel firstBound = run("VFE, first fit (k-means start)", 400, nullptr);
  run("VFE, warm refit after 40 new points", 440, &firstBound);
  run("VFE, first fit (k-means start)", 1000, nullptr);
}

/// One policy optimisation per training-set size and quasi-Newton memory, on a GP trained on
/// cart-pole rollouts: the time in evaluations of J and dJ/dp against the whole, and the
/// optimiser's own work per iteration against one evaluation.
void benchLearning(Index onlyN) {
  std::printf("policy optimisation (Ipopt L-BFGS, at most 150 iterations), cart-pole, H = 40,\n"
              "squashed RBF policy with 10 basis functions, GP trained on random-action rollouts\n\n");
  std::printf("%6s %6s %10s %12s %10s %10s %10s %10s %10s %12s %12s\n", "n", "memory", "iterations", "evaluations",
              "with dJ/dp", "J start", "J end", "time [s]", "in evals", "ms/eval", "overhead/it");
  for (const Index n : {Index{40}, Index{120}, Index{300}}) {
    if (onlyN > 0 && n != onlyN) continue;
    Rng rng(static_cast<std::uint64_t>(7 * n));
    Problem p = cartPoleProblem(n, 10, rng);
    const GpModel model = trainDynamicsModel(cartPoleTrainingData(n, rng), GpTrainingSettings{}).model;
    const GpPredictor gp(model, GpKind::Full);
    PolicyEvaluationProblem problem;
    problem.startMeans = p.m0;
    problem.startCovariance = p.S0;
    problem.layout = p.layout;
    problem.dynamics = &gp;
    problem.cost = p.cost.get();
    problem.horizon = 40;
    for (const Index memory : {Index{10}, Index{100}}) {
      PolicyLearningSettings settings;
      settings.memory = memory;
      const PolicyLearningResult r = learnPolicy(problem, *p.policy, settings);
      const double perEval = r.evaluationSeconds / static_cast<double>(r.evaluations);
      const double overheadPerIteration =
          (r.seconds - r.evaluationSeconds) / static_cast<double>(std::max<Index>(1, r.iterations));
      std::printf("%6ld %6ld %10ld %12ld %10ld %10.4f %10.4f %10.2f %9.1f%% %12.2f %11.1f%%\n", static_cast<long>(n),
                  static_cast<long>(memory), static_cast<long>(r.iterations), static_cast<long>(r.evaluations),
                  static_cast<long>(r.gradientEvaluations), r.initialValue, r.value, r.seconds, 100.0 * r.evaluationSeconds / r.seconds, 1e3 * perEval,
                  100.0 * overheadPerIteration / perEval);
    }
  }
  std::printf("\nevaluations: points where J was computed; with dJ/dp: of them, those where dJ/dp was too (a\n"
              "second evaluation, at the start and the points the line search accepted); in evals: share of the\n"
              "time spent evaluating; ms/eval: that time per point (J, and dJ/dp where it was computed);\n"
              "overhead/it: the optimiser's own time per iteration (everything but the evaluations) relative\n"
              "to one evaluation\n");
}

/// Ipopt's own work per iteration: 150 iterations on a separable objective whose evaluation
/// costs microseconds, so nearly all the time is the optimiser's (the quasi-Newton update, the
/// step's linear system through MUMPS, the line search, Ipopt's bookkeeping).
void benchOptimiser() {
  std::printf("Ipopt alone (limited-memory quasi-Newton, 150 iterations, the policy search's options) on an\n"
              "objective of negligible cost: the optimiser's own time per iteration\n\n");
  std::printf("%10s %7s %11s %12s %10s %14s\n", "parameters", "memory", "iterations", "evaluations", "time [s]",
              "ms/iteration");
  for (const Index P : {Index{67}, Index{125}, Index{250}, Index{500}, Index{816}, Index{1408}, Index{1810}}) {
    for (const Index memory : {Index{10}, Index{100}}) {
      // sum_i a_i (1 - cos x_i) + x_i^4 / 100: smooth, non-quadratic, its curvature spread over
      // two orders of magnitude, so the quasi-Newton pairs keep changing.
      const ObjectiveFunction f = [](const Vec& x, Vec* gradient) {
        double value = 0;
        for (Index i = 0; i < x.size(); ++i) {
          const double a = 1.0 + 0.5 * static_cast<double>(i % 200);
          value += a * (1.0 - std::cos(x(i))) + 0.01 * std::pow(x(i), 4);
          if (gradient != nullptr) (*gradient)(i) = a * std::sin(x(i)) + 0.04 * std::pow(x(i), 3);
        }
        return value;
      };
      MinimiseSettings settings;
      settings.maxIterations = 150;
      settings.tolerance = 1e-30;  // never converged: every run takes its 150 iterations
      settings.memory = memory;
      settings.initialScaling = QuasiNewtonScaling::GradientCurvature;
      const auto t0 = std::chrono::steady_clock::now();
      const MinimiseResult r = minimise(f, Vec::Constant(P, 2.0), settings);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%10ld %7ld %11ld %12ld %10.3f %14.3f\n", static_cast<long>(P), static_cast<long>(memory),
                  static_cast<long>(r.iterations), static_cast<long>(r.evaluations), seconds,
                  1e3 * seconds / static_cast<double>(std::max<Index>(1, r.iterations)));
    }
  }
}

/// For each config at its own sizes, with n training points from random-action rollouts of its
/// plant: one GP training, J alone and J with dJ/dp of the scenario's initial policy.
const std::vector<std::string> kScenarioNames{"pendulum",        "cartpole",
                                              "pendubot",        "double_pendulum",
                                              "cart_double_pendulum", "unicycle"};

void benchScenarios(const std::string& configDir, const std::vector<std::string>& names, Index n,
                    const std::string& csvPath, bool quick) {
  std::printf("per scenario, n = %ld training points (FITC where the config's inducing_points < n), the\n"
              "scenario's initial policy; times in ms (min / median / max over repeated calls), threads: %d\n\n",
              static_cast<long>(n), parallelThreads());
  std::printf("%-21s %3s %3s %3s %4s %4s %5s %7s %10s %26s %26s %6s\n", "scenario", "D", "Dpi", "U", "nc", "H", "P",
              "model", "train [s]", "value [ms]", "value+gradient [ms]", "ratio");
  std::string csv =
      "scenario,state_dim,policy_inputs,controls,basis_functions,horizon,parameters,training_points,model,"
      "train_seconds,value_min_ms,value_median_ms,value_max_ms,gradient_min_ms,gradient_median_ms,gradient_max_ms\n";
  for (const std::string& name : names) {
    const Scenario sc = loadScenario(configDir + "/" + name + ".yaml");
    std::vector<TrajectoryTable> tables;
    std::vector<std::string> sources;
    Index transitions = 0;
    for (std::uint64_t seed = 1; transitions < n; ++seed) {
      RolloutRequest request;
      request.seed = seed;
      request.horizon = sc.learning.horizon;
      const ScenarioRollout r = runScenarioRollout(sc, request);
      if (r.rollout.steps < 1) continue;
      tables.push_back(trajectoryTable(sc, r));
      sources.push_back("rollout " + std::to_string(seed));
      transitions += r.rollout.steps;
    }
    TrainingData data = trainingData(sc, tables, sources);
    data.inputs.conservativeResize(n, Eigen::NoChange);
    data.targets.conservativeResize(n, Eigen::NoChange);
    GpTrainingSettings settings = trainingSettings(sc);
    const auto t0 = std::chrono::steady_clock::now();
    const GpTrainingResult trained = trainDynamicsModel(data, settings);
    const double trainSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const GpPredictor gp(trained.model, GpKind::Sparse);
    const auto cost = buildCost(sc);
    const PolicyEvaluationProblem problem = evaluationProblem(sc, gp, *cost);
    const auto policy = initialPolicy(sc, 1);
    const double budget = quick ? 1.0 : 4.0;
    const Spread plain = timeCalls([&] { (void)evaluatePolicy(problem, *policy, false); }, budget, 3, 200);
    const Spread grad = timeCalls([&] { (void)evaluatePolicy(problem, *policy, true); }, budget, 3, 200);
    const auto* rbf = dynamic_cast<const SquashedPolicy*>(policy.get());
    const auto* inner = rbf != nullptr ? dynamic_cast<const RbfPolicy*>(&rbf->inner()) : nullptr;
    const Index nc = inner != nullptr ? inner->centres().rows() : 0;
    const std::string model = trained.sparse ? "FITC " + std::to_string(settings.inducingPoints) : "full";
    char line[512];
    std::snprintf(line, sizeof line, "%-21s %3ld %3ld %3ld %4ld %4ld %5ld %7s %10.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %6.2f\n",
                  name.c_str(), static_cast<long>(sc.layout.stateDim), static_cast<long>(policy->inputDim()),
                  static_cast<long>(policy->outputDim()), static_cast<long>(nc), static_cast<long>(sc.learning.horizon),
                  static_cast<long>(policy->numParams()), model.c_str(), trainSeconds, plain.min, plain.median,
                  plain.max, grad.min, grad.median, grad.max, grad.median / plain.median);
    std::fputs(line, stdout);
    std::fflush(stdout);
    std::snprintf(line, sizeof line, "%s,%ld,%ld,%ld,%ld,%ld,%ld,%ld,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", name.c_str(),
                  static_cast<long>(sc.layout.stateDim), static_cast<long>(policy->inputDim()),
                  static_cast<long>(policy->outputDim()), static_cast<long>(nc), static_cast<long>(sc.learning.horizon),
                  static_cast<long>(policy->numParams()), static_cast<long>(n), model.c_str(), trainSeconds, plain.min,
                  plain.median, plain.max, grad.min, grad.median, grad.max);
    csv += line;
  }
  std::printf("\nratio: median of value+gradient over median of value\n");
  if (!csvPath.empty()) {
    writeFileAtomically(csvPath, csv);
    std::printf("CSV written to %s\n", csvPath.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  pilco::keepFreedMemoryForReuse();
  bool quick = false, noAvx512 = false;
  int threads = 0;
  long onlyN = 0, onlyBasis = 0;
  std::string onlyCall;  // gp, step, value or plain (value without gradient)
  std::string csvPath, configDir = "configs";
  std::vector<std::string> scenarioNames;
  CLI::App app{"pilco_bench: timing figures of pilco's moment matching, GP training and policy search "
               "(median wall-clock time per call; see README, \"Performance\")",
               "pilco_bench"};
  app.add_flag("--quick", quick, "Fewer repetitions and sizes (a smoke run)");
  app.add_flag("--no-avx512", noAvx512,
               "Four-wide (AVX2) GP pair kernels even where the CPU has AVX-512 (the same results, for "
               "comparing their times)");
  app.add_option("--threads", threads, "Size of pilco's thread pool (default: PILCO_THREADS, else the cores)")
      ->check(CLI::Range(1, 256));
  app.add_option("--n", onlyN, "Only this number of GP training points")->check(CLI::Range(1L, 100000L));
  app.add_option("--basis", onlyBasis, "Only this number of RBF basis functions")->check(CLI::Range(1L, 10000L));
  app.add_option("--call", onlyCall,
                 "What to time: gp (GP prediction with derivatives), step (one propagation step), value "
                 "(J with dJ/dp), plain (J alone), train (GP training), learn (one policy optimisation), "
                 "optimiser (Ipopt's own time per iteration), "
                 "scenarios (each config at its own sizes); default: gp, step, value and plain")
      ->check(CLI::IsMember({"gp", "step", "value", "plain", "train", "learn", "optimiser", "scenarios"}));
  app.add_option("--csv", csvPath, "With --call scenarios: also write the table as CSV to this file");
  app.add_option("--configs", configDir, "Folder of the six configs (--call scenarios)")->capture_default_str();
  app.add_option("--scenario", scenarioNames, "With --call scenarios: only these configs (repeatable; default: all six)")
      ->check(CLI::IsMember(kScenarioNames));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (noAvx512) pilco::setWidePairKernels(false);
  std::printf("GP pair kernels: %s\n", pilco::pairKernelsName());
  // The thread pool reads PILCO_THREADS when it starts, on first use.
  if (threads > 0) setenv("PILCO_THREADS", std::to_string(threads).c_str(), 1);
  if (onlyCall == "train") {
    benchTraining();
    return 0;
  }
  if (onlyCall == "learn") {
    benchLearning(onlyN);
    return 0;
  }
  if (onlyCall == "optimiser") {
    benchOptimiser();
    return 0;
  }
  if (onlyCall == "scenarios") {
    try {
      benchScenarios(configDir, scenarioNames.empty() ? kScenarioNames : scenarioNames, onlyN > 0 ? onlyN : 300,
                     csvPath, quick);
    } catch (const pilco::Error& e) {
      std::fprintf(stderr, "pilco_bench: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  const double budget = quick ? 0.3 : 2.0;
  const int H = 40;

  std::printf("pilco_bench: median wall-clock time per call (threads: %d, hardware: %u)\n",
              parallelThreads(), std::thread::hardware_concurrency());
  std::printf("GP: 6 inputs, 4 outputs; policy: squashed RBF on 5 inputs; horizon H = %d\n\n", H);
  std::printf("%-44s %6s %6s %12s\n", "call", "n", "basis", "median [ms]");

  for (Index basis : {Index{10}, Index{100}}) {
    for (Index n : {Index{40}, Index{120}, Index{300}}) {
      if ((onlyN > 0 && n != onlyN) || (onlyBasis > 0 && basis != onlyBasis)) continue;
      Rng rng(static_cast<std::uint64_t>(n * 1000 + basis));
      Problem p = cartPoleProblem(n, basis, rng);
      const GpPredictor gp(p.model, GpKind::Full);
      Vec mIn(6);
      mIn << 0.1, -0.2, 0.3, 0.05, -0.99, 1.0;
      const Mat sIn = 0.02 * Mat::Identity(6, 6) + 0.005 * Mat::Ones(6, 6);

      const auto wanted = [&](const char* call) { return onlyCall.empty() || onlyCall == call; };
      if (basis == 10 && wanted("gp")) {
        const double tGp = medianMilliseconds([&] { (void)gp.predict(mIn, sIn, Derivatives::Input); }, budget, 2000);
        std::printf("%-44s %6ld %6s %12.4f\n", "GP prediction, uncertain input, derivatives", static_cast<long>(n), "-", tGp);
      }
      const Vec m = (Vec(4) << 0.1, 0.2, -0.3, 0.4).finished();
      const Mat s = 0.01 * Mat::Identity(4, 4);
      if (wanted("step")) {
      const double tStep = medianMilliseconds(
          [&] { (void)propagate(m, s, p.layout, gp, *p.policy, Derivatives::All); }, budget, 2000);
      std::printf("%-44s %6ld %6ld %12.4f\n", "one propagation step with derivatives", static_cast<long>(n), static_cast<long>(basis), tStep);
      }
      if (wanted("value")) {
      const double tValue = medianMilliseconds(
          [&] { (void)value(p.m0, p.S0, p.layout, gp, *p.policy, *p.cost, H, 1.0, true); }, budget, 200);
      std::printf("%-44s %6ld %6ld %12.4f\n", "horizon value with gradient (H = 40)", static_cast<long>(n), static_cast<long>(basis), tValue);
      }
      if (wanted("plain")) {
      const double tPlain = medianMilliseconds(
          [&] { (void)value(p.m0, p.S0, p.layout, gp, *p.policy, *p.cost, H, 1.0, false); }, budget, 200);
      std::printf("%-44s %6ld %6ld %12.4f\n", "horizon value without gradient (H = 40)", static_cast<long>(n), static_cast<long>(basis), tPlain);
      }
    }
  }
  return 0;
}
