// `pilco check-gradients`: compares the library's analytic derivatives with central finite
// differences on a random problem of cart-pole size, block by block and over a horizon:
//  * state (x, v, dtheta, theta), theta an angle, augmented with (sin theta, cos theta);
//  * GP dynamics model with n training points on (x, v, dtheta, sin theta, cos theta, u) and
//    4 outputs, all learned as differences;
//  * squashed RBF policy (maxU 10) with nc basis functions on (x, v, dtheta, sin, cos);
//  * the cart-pole distance cost (pole length 0.6, width 0.25, target (0, 0, 0, pi)).
// Prints one row per derivative block and exits 0 when every block agrees, 1 otherwise.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/propagation/propagate.hpp"
#include "pilco/propagation/value.hpp"

namespace pilco::app {

namespace {

// Defaults from a study over seeds: with the block-scaled error measure (see kFloor) and
// h = 3e-5, the largest error over 30 seeds at the default sizes was 3.7e-6, and 4.6e-6 at
// n = 200, nc = 100. A wrong derivative term gives errors of order 1e-2 to 1.
struct CheckGradientsOptions {
  std::uint64_t seed = 1;
  int trainPoints = 40;      ///< n, GP training points
  int basisFunctions = 10;   ///< nc, RBF policy centres
  int horizon = 10;          ///< H, steps of the value check
  double step = 3e-5;        ///< h, central-difference step
  double tolerance = 1e-4;   ///< largest max scaled error that passes
};

// Entries far below their block's largest are compared on the block's scale (see
// maxScaledError): relative errors of near-zero entries measure only rounding noise.
constexpr double kFloor = 1e-3;

constexpr Index kStateDim = 4;  // (x, v, dtheta, theta)
constexpr Index kControlDim = 1;
constexpr Index kGpInputDim = 6;  // (x, v, dtheta, sin theta, cos theta, u)
constexpr Index kPolicyInputDim = 5;
constexpr double kMaxU = 10.0;
constexpr double kPoleLength = 0.6;
constexpr double kCostWidth = 0.25;

struct Row {
  std::string block;
  std::string derivative;
  double error = 0.0;
};

/// A random state: position and speeds of the given spread around zero, any angle.
Vec randomState(Rng& rng, double spread) {
  Vec x(kStateDim);
  x << spread * rng.normal(), spread * rng.normal(), spread * rng.normal(),
      rng.uniform(-std::numbers::pi, std::numbers::pi);
  return x;
}

/// (x, v, dtheta, sin theta, cos theta): the policy's inputs, and the GP's without u.
Vec features(const Vec& state) {
  Vec f(kPolicyInputDim);
  f << state(0), state(1), state(2), std::sin(state(3)), std::cos(state(3));
  return f;
}

StateLayout cartPoleLayout() {
  StateLayout layout;
  layout.stateDim = kStateDim;
  layout.angles = {3};
  // The augmented state is (x, v, dtheta, theta, sin theta, cos theta).
  layout.policyInputs = {0, 1, 2, 4, 5};
  layout.dynamicsInputs = {0, 1, 2, 4, 5};
  layout.differenceTargets = {0, 1, 2, 3};
  return layout;
}

/// A GP model with smooth random targets, so that its weights are of moderate size.
GpModel randomDynamicsModel(Rng& rng, Index n) {
  GpModel model;
  model.inputs.resize(n, kGpInputDim);
  for (Index i = 0; i < n; ++i) {
    model.inputs.row(i).head(kPolicyInputDim) = features(randomState(rng, 1.5)).transpose();
    model.inputs(i, kPolicyInputDim) = rng.uniform(-kMaxU, kMaxU);
  }
  const Vec typicalScale = (Vec(kGpInputDim) << 1.5, 1.5, 1.5, 0.7, 0.7, kMaxU).finished();
  const Index E = kStateDim;
  model.hyp.resize(kGpInputDim + 2, E);
  for (Index a = 0; a < E; ++a) {
    for (Index d = 0; d < kGpInputDim; ++d) {
      model.hyp(d, a) = std::log(typicalScale(d) * rng.uniform(0.7, 1.5));
    }
    model.hyp(kGpInputDim, a) = std::log(rng.uniform(0.5, 1.5));        // signal std
    model.hyp(kGpInputDim + 1, a) = std::log(rng.uniform(0.01, 0.05));  // noise std
  }
  const Mat scaled = model.inputs * typicalScale.cwiseInverse().asDiagonal();
  const Mat w = rng.normalMatrix(kGpInputDim, E) / std::sqrt(static_cast<double>(kGpInputDim));
  model.targets = (scaled * w).array().tanh().matrix() + 0.01 * rng.normalMatrix(n, E);
  return model;
}

/// conCat(congp, gSat): an RBF network squashed to [-maxU, maxU], initialised as the
/// original package initialises it (log hyp = log [1 1 1 0.7 0.7 1 0.01]).
std::unique_ptr<Policy> randomPolicy(Rng& rng, Index nc) {
  Mat centres(nc, kPolicyInputDim);
  for (Index i = 0; i < nc; ++i) centres.row(i) = features(randomState(rng, 1.0)).transpose();
  const Mat targets = 0.5 * rng.normalMatrix(nc, kControlDim);
  Mat hyp(kPolicyInputDim + 2, kControlDim);
  hyp << std::log(1.0), std::log(1.0), std::log(1.0), std::log(0.7), std::log(0.7), std::log(1.0),
      std::log(0.01);
  auto rbf = std::make_unique<RbfPolicy>(centres, targets, hyp);
  return std::make_unique<SquashedPolicy>(std::move(rbf), Vec::Constant(kControlDim, kMaxU));
}

DistanceCost cartPoleCost() {
  Vec target(kStateDim);
  target << 0.0, 0.0, 0.0, std::numbers::pi;
  return DistanceCost(target, {3}, DistanceCost::cartPoleQ(kPoleLength), {kCostWidth});
}

std::unique_ptr<Policy> withParams(const Policy& policy, const Vec& p) {
  auto copy = policy.clone();
  copy->setParams(p);
  return copy;
}

void addRows(std::vector<Row>& rows, const std::string& block,
             const std::vector<GradientCheckEntry>& entries) {
  for (const auto& e : entries) rows.push_back({block, e.name, e.error});
}

std::string formatError(double e) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << e;
  return out.str();
}

void printTable(const std::vector<Row>& rows, double tolerance) {
  std::size_t blockWidth = std::string("block").size();
  for (const auto& r : rows) blockWidth = std::max(blockWidth, r.block.size());
  const auto line = [&](const std::string& block, const std::string& derivative,
                        const std::string& error, const std::string& result) {
    std::cout << std::left << std::setw(static_cast<int>(blockWidth) + 2) << block
              << std::setw(12) << derivative << std::setw(18) << error << result << "\n";
  };
  line("block", "derivative", "max scaled error", "result");
  for (const auto& r : rows) {
    // NaN fails too: the comparison is false.
    line(r.block, r.derivative, formatError(r.error), r.error <= tolerance ? "ok" : "FAIL");
  }
}

int runCheckGradients(const CheckGradientsOptions& opt) {
  const auto lg = logger("check-gradients");
  Rng rng(opt.seed);
  const StateLayout layout = cartPoleLayout();
  const GpModel model = randomDynamicsModel(rng, opt.trainPoints);
  const GpPredictor dynamics(model, GpKind::Full);
  const std::unique_ptr<Policy> policy = randomPolicy(rng, opt.basisFunctions);
  const DistanceCost cost = cartPoleCost();
  const Vec p0 = policy->params();
  layout.validate(kControlDim, dynamics.inputDim(), dynamics.outputDim(), policy->inputDim());
  lg->info("random cart-pole problem: seed {}, GP with {} training points ({} inputs, "
           "{} outputs), RBF policy with {} centres ({} parameters), horizon {}, step {:g}",
           opt.seed, opt.trainPoints, dynamics.inputDim(), dynamics.outputDim(),
           opt.basisFunctions, policy->numParams(), opt.horizon, opt.step);

  std::vector<Row> rows;
  using Clock = std::chrono::steady_clock;
  const auto timed = [&](const std::string& block, const auto& check) {
    const auto start = Clock::now();
    check();
    lg->debug("{}: checked in {:.3f} s", block,
              std::chrono::duration<double>(Clock::now() - start).count());
  };

  timed("gp prediction", [&] {
    Vec m(kGpInputDim);
    m << features(randomState(rng, 1.0)), rng.uniform(-kMaxU / 2, kMaxU / 2);
    const Mat s = rng.spdMatrix(kGpInputDim, 0.05);
    const BlockFunction f = [&](const Vec& mm, const Mat& ss, const Vec&, bool d) {
      return dynamics.predict(mm, ss, d ? Derivatives::Input : Derivatives::None);
    };
    addRows(rows, "gp prediction", checkBlockGradients(f, m, s, Vec(), opt.step, kFloor));
  });

  timed("policy", [&] {
    const Vec m = features(randomState(rng, 0.5));
    const Mat s = rng.spdMatrix(kPolicyInputDim, 0.05);
    const BlockFunction f = [&](const Vec& mm, const Mat& ss, const Vec& p, bool d) {
      return withParams(*policy, p)->predict(mm, ss, d ? Derivatives::All : Derivatives::None);
    };
    addRows(rows, "policy", checkBlockGradients(f, m, s, p0, opt.step, kFloor));
  });

  timed("cost", [&] {
    const Vec m = randomState(rng, 0.5);
    const Mat s = rng.spdMatrix(kStateDim, 0.05);
    const BlockFunction f = [&](const Vec& mm, const Mat& ss, const Vec&, bool d) {
      return asGaussianMap(cost.evaluate(mm, ss, d ? Derivatives::Input : Derivatives::None));
    };
    addRows(rows, "cost", checkBlockGradients(f, m, s, Vec(), opt.step, kFloor));
  });

  timed("propagation step", [&] {
    const Vec m = randomState(rng, 0.5);
    const Mat s = rng.spdMatrix(kStateDim, 0.05);
    const BlockFunction f = [&](const Vec& mm, const Mat& ss, const Vec& p, bool d) {
      const auto pol = withParams(*policy, p);
      return asGaussianMap(
          propagate(mm, ss, layout, dynamics, *pol, d ? Derivatives::All : Derivatives::None));
    };
    addRows(rows, "propagation step", checkBlockGradients(f, m, s, p0, opt.step, kFloor));
  });

  timed("horizon value", [&] {
    // Start near the target: far from it the saturating cost is flat, dJ/dp is tiny and
    // finite differences of J measure little but rounding.
    Mat m0(kStateDim, 1);
    m0 << 0.2 * rng.normal(), 0.2 * rng.normal(), 0.2 * rng.normal(),
        std::numbers::pi + 0.2 * rng.normal();
    const Mat S0 = Mat::Identity(kStateDim, kStateDim) * 0.01;
    const ValueResult analytic =
        value(m0, S0, layout, dynamics, *policy, cost, opt.horizon, 1.0, true);
    const Mat numeric = finiteDifferenceJacobian(
        [&](const Vec& p) {
          const auto pol = withParams(*policy, p);
          return Vec::Constant(1, value(m0, S0, layout, dynamics, *pol, cost, opt.horizon, 1.0,
                                        false).J);
        },
        p0, opt.step);
    lg->info("horizon value: J = {:.10g} over {} steps", analytic.J, opt.horizon);
    Index worst = 0;
    (analytic.dJdp - numeric.row(0).transpose()).cwiseAbs().maxCoeff(&worst);
    lg->debug("horizon value: largest difference at parameter {}: analytic {:.10g}, "
              "finite differences {:.10g} (largest |dJ/dp| {:.3g})",
              worst, analytic.dJdp(worst), numeric(0, worst),
              analytic.dJdp.cwiseAbs().maxCoeff());
    rows.push_back({"horizon value", "dJdp",
                    maxScaledError(analytic.dJdp.transpose(), numeric, kFloor)});
  });

  printTable(rows, opt.tolerance);
  const auto failed = std::count_if(rows.begin(), rows.end(),
                                    [&](const Row& r) { return !(r.error <= opt.tolerance); });
  if (failed > 0) {
    std::cout << failed << " of " << rows.size()
              << " derivative blocks disagree with finite differences (tolerance "
              << formatError(opt.tolerance) << ")\n";
    return kFailure;
  }
  std::cout << "all " << rows.size() << " derivative blocks agree with finite differences "
            << "(tolerance " << formatError(opt.tolerance) << ")\n";
  return kSuccess;
}

}  // namespace

Command setupCheckGradients(CLI::App& parent) {
  auto opt = std::make_shared<CheckGradientsOptions>();
  auto* sub = parent.add_subcommand(
      "check-gradients",
      "Compare analytic derivatives with finite differences on a random cart-pole-sized problem");
  sub->footer(
      "Checks against central differences: the GP prediction at an uncertain input (d/dm, d/ds),\n"
      "the squashed RBF policy (d/dm, d/ds, d/dp), the cart-pole cost (d/dm, d/ds), one\n"
      "propagation step (d/dm, d/ds, d/dp) and dJ/dp of the value over the horizon.\n"
      "Exit code 0 when every block is within the tolerance, 1 otherwise.");
  sub->add_option("--seed", opt->seed, "Seed of the random problem")
      ->check(seedNumber())
      ->capture_default_str();
  sub->add_option("--train-points,-n", opt->trainPoints, "GP training points")
      ->check(wholeNumberFrom(2, 5000))
      ->capture_default_str();
  sub->add_option("--basis-functions,--nc", opt->basisFunctions, "RBF policy centres")
      ->check(wholeNumberFrom(1, 1000))
      ->capture_default_str();
  sub->add_option("--horizon,-H", opt->horizon, "Prediction horizon of the value check")
      ->check(wholeNumberFrom(1, 1000))
      ->capture_default_str();
  sub->add_option("--step", opt->step, "Central-difference step")
      ->check(numberFrom(1e-12, 1e-1))
      ->capture_default_str();
  sub->add_option("--tolerance", opt->tolerance,
                  "Largest max scaled error |a - f| / max(|a|, |f|, 1e-3 max(1, max |a| of the block)) that passes")
      ->check(numberFrom(0, 1e300, true))
      ->capture_default_str();
  return {sub, [opt] { return runCheckGradients(*opt); }};
}

}  // namespace pilco::app
