// Initial policies of a scenario (shape, reproducibility, where the RBF centres start) and their
// policy files: exact round trips and the checks against the scenario.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/registry.hpp"
#include "pilco/scenario/scenario.hpp"
#include "scenario_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

const RbfPolicy& innerRbf(const Policy& policy) {
  const auto* squashed = dynamic_cast<const SquashedPolicy*>(&policy);
  const auto* rbf = dynamic_cast<const RbfPolicy*>(squashed ? &squashed->inner() : &policy);
  if (rbf == nullptr) throw std::runtime_error("not an RBF policy");
  return *rbf;
}

double sampleStd(const Vec& x) {
  const double mean = x.mean();
  return std::sqrt((x.array() - mean).square().sum() / static_cast<double>(x.size() - 1));
}

/// The policy read back from its file text.
std::unique_ptr<Policy> roundTrip(const Scenario& sc, const Policy& policy) {
  const PolicyFileData data = policyFileData(sc, policy);
  const std::string text = formatPolicyYaml(data, policyFileLayouts());
  return policyFromFile(sc, parsePolicyYaml(text, "p.yaml", policyFileLayouts()), "p.yaml");
}

void requireSameControls(const Scenario& sc, const Policy& a, const Policy& b) {
  Rng rng(77);
  for (int k = 0; k < 5; ++k) {
    Vec full = 0.5 * rng.normalVector(static_cast<Index>(sc.odeStates.size()));
    Vec x(static_cast<Index>(sc.fullStates.size()));
    x << full, sc.dynamics->augment(full);
    const Vec in = policyInput(sc, x);
    CHECK(bitEqual(a.control(in), b.control(in)));
  }
}

}  // namespace

TEST_CASE("the initial RBF policy has the documented shape", "[scenario][policy]") {
  const Scenario sc = parseLines(cartPoleLines());
  Rng rng(7);
  const auto policy = buildInitialPolicy(sc, rng);
  const auto* squashed = dynamic_cast<const SquashedPolicy*>(policy.get());
  REQUIRE(squashed != nullptr);  // squash defaults to true
  CHECK(bitEqual(squashed->maxU(), sc.maxControl));
  const RbfPolicy& rbf = innerRbf(*policy);
  const Index d = 5, e = 1, n = 5;
  CHECK(policy->inputDim() == d);
  CHECK(policy->outputDim() == e);
  CHECK(rbf.centres().rows() == n);
  CHECK(rbf.centres().cols() == d);
  CHECK(rbf.targets().rows() == n);
  CHECK(rbf.targets().cols() == e);
  REQUIRE(rbf.hyp().rows() == d + 2);
  REQUIRE(rbf.hyp().cols() == e);
  CHECK(policy->numParams() == (d + 2) * e + n * d + n * e);
  // Inputs x, v, dtheta, sin(theta), cos(theta): length-scales 1, 1, 1, 0.7, 0.7 (the
  // original's settings), then log signal std 0 and log noise std log 0.01.
  const Vec expected = (Vec(7) << 0.0, 0.0, 0.0, std::log(0.7), std::log(0.7), 0.0, std::log(0.01)).finished();
  for (Index i = 0; i < d + 2; ++i) {
    INFO("hyp row " << i);
    CHECK(rbf.hyp()(i, 0) == Approx(expected(i)).epsilon(1e-15).margin(1e-300));
  }
  CHECK(rbf.hyp()(0, 0) == 0.0);
  CHECK(rbf.centres().allFinite());
  CHECK(rbf.targets().allFinite());
}

TEST_CASE("the initial policy is reproducible from its generator", "[scenario][policy]") {
  for (const std::string file : {"cartpole.yaml", "unicycle.yaml"}) {
    INFO(file);
    const Scenario sc = loadScenario(configPath(file));
    Rng a(11), b(11), c(12);
    const auto pa = buildInitialPolicy(sc, a);
    const auto pb = buildInitialPolicy(sc, b);
    const auto pc = buildInitialPolicy(sc, c);
    CHECK(bitEqual(pa->params(), pb->params()));
    CHECK_FALSE(bitEqual(pa->params(), pc->params()));
    // The generator is advanced: the next policy from it differs.
    const auto next = buildInitialPolicy(sc, a);
    CHECK_FALSE(bitEqual(pa->params(), next->params()));
  }
}

TEST_CASE("RBF centres start at samples of the start distribution", "[scenario][policy]") {
  // theta ~ N(1, 0.1^2): E[sin theta] = sin(1) exp(-0.005), E[cos theta] = cos(1) exp(-0.005),
  // which differ from sin(1), cos(1) by 0.004, about seven standard errors of the centres' mean
  // (10000 centres, the most a policy may have).
  auto lines = withLine(cartPoleLines(), 18, "  basis_functions: 10000");
  lines = withLine(lines, 14, "  mean: [0.5, 0, 0, 1]");
  lines = withLinesAfter(lines, 19, {"  initial_target_std: 0.2"});
  const Scenario sc = parseLines(lines);
  Rng rng(5);
  const auto policy = buildInitialPolicy(sc, rng);
  const RbfPolicy& rbf = innerRbf(*policy);
  const Mat& c = rbf.centres();
  REQUIRE(c.rows() == 10000);
  const double n = static_cast<double>(c.rows());
  const double decay = std::exp(-0.005);
  const Vec expectedMean = (Vec(5) << 0.5, 0.0, 0.0, std::sin(1.0) * decay, std::cos(1.0) * decay).finished();
  for (Index j = 0; j < 5; ++j) {
    INFO("input " << sc.policyInputs[static_cast<std::size_t>(j)]);
    const Vec col = c.col(j);
    const double se = sampleStd(col) / std::sqrt(n);
    CHECK(std::abs(col.mean() - expectedMean(j)) < 4.0 * se);
  }
  // The plain variables have the start's standard deviation 0.1 (standard error 0.1 / 141).
  for (Index j = 0; j < 3; ++j) CHECK(sampleStd(c.col(j)) == Approx(0.1).epsilon(0.03));
  // sin(theta) has std cos(1) 0.1 to first order.
  CHECK(sampleStd(c.col(3)) == Approx(std::cos(1.0) * 0.1).epsilon(0.05));
  // Targets: N(0, 0.2^2).
  const Vec t = rbf.targets().col(0);
  CHECK(std::abs(t.mean()) < 4.0 * 0.2 / std::sqrt(n));
  CHECK(sampleStd(t) == Approx(0.2).epsilon(0.03));
}

TEST_CASE("RBF centres of augmented variables come from samples of the plant", "[scenario][policy]") {
  // The unicycle's xc, yc are computed from the ODE state; the centres' distribution is
  // estimated from samples. xc = -(x cos phi + y sin phi) with x, y ~ N(0, 0.1^2): std 0.1.
  std::string text = readText(configPath("unicycle.yaml"));
  const std::string from = "  type: linear                        # conCat(conlin, gSat)\n";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), "  type: rbf\n  basis_functions: 4000\n");
  text.replace(text.find("  initial_weight_std: 0.01\n"), std::string("  initial_weight_std: 0.01\n").size(), "");
  const Scenario sc = parseScenario(text, "unicycle_rbf.yaml");
  Rng rng(3);
  const auto policy = buildInitialPolicy(sc, rng);
  const Mat& c = innerRbf(*policy).centres();
  REQUIRE(c.cols() == 10);
  CHECK(sc.policyInputs[5] == "xc");
  CHECK(sampleStd(c.col(0)) == Approx(0.02).epsilon(0.06));  // dtheta
  CHECK(sampleStd(c.col(5)) == Approx(0.1).epsilon(0.06));   // xc
  CHECK(sampleStd(c.col(6)) == Approx(0.1).epsilon(0.06));   // yc
  CHECK(std::abs(c.col(5).mean()) < 4.0 * 0.1 / std::sqrt(4000.0));
}

TEST_CASE("RBF policy options: length-scales, no squashing, zero targets", "[scenario][policy]") {
  auto lines = withLinesAfter(cartPoleLines(), 19,
                              {"  squash: false", "  initial_length_scales: [2, 3, 4, 0.5, 0.25]",
                               "  initial_target_std: 0"});
  const Scenario sc = parseLines(lines);
  Rng rng(1);
  const auto policy = buildInitialPolicy(sc, rng);
  const auto* rbf = dynamic_cast<const RbfPolicy*>(policy.get());
  REQUIRE(rbf != nullptr);
  const Vec ell = (Vec(5) << 2.0, 3.0, 4.0, 0.5, 0.25).finished();
  for (Index i = 0; i < 5; ++i) CHECK(rbf->hyp()(i, 0) == Approx(std::log(ell(i))).epsilon(1e-15));
  CHECK(rbf->targets().isZero(0.0));
  // Without squashing and with zero targets the policy applies no force anywhere.
  CHECK(policy->control(Vec::Constant(5, 0.3))(0) == 0.0);
}

TEST_CASE("the initial linear policy has zero bias and small weights", "[scenario][policy]") {
  const Scenario sc = loadScenario(configPath("unicycle.yaml"));
  Rng rng(9);
  const auto policy = buildInitialPolicy(sc, rng);
  const auto* squashed = dynamic_cast<const SquashedPolicy*>(policy.get());
  REQUIRE(squashed != nullptr);
  CHECK(bitEqual(squashed->maxU(), (Vec(2) << 10.0, 50.0).finished()));
  const auto* linear = dynamic_cast<const LinearPolicy*>(&squashed->inner());
  REQUIRE(linear != nullptr);
  CHECK(linear->weights().rows() == 2);
  CHECK(linear->weights().cols() == 10);
  CHECK(linear->bias().size() == 2);
  CHECK(linear->bias().isZero(0.0));
  // 20 draws of N(0, 0.01^2): not all zero, none beyond 5 standard deviations.
  CHECK(linear->weights().cwiseAbs().maxCoeff() > 0.0);
  CHECK(linear->weights().cwiseAbs().maxCoeff() < 0.05);
  // At the upright, centred state the policy gives no torque.
  CHECK(policy->control(Vec::Zero(10)).isZero(0.0));
}

TEST_CASE("policies round-trip through policy files", "[scenario][policy][io]") {
  SECTION("squashed RBF") {
    const Scenario sc = loadScenario(configPath("cartpole.yaml"));
    Rng rng(21);
    const auto policy = buildInitialPolicy(sc, rng);
    const PolicyFileData data = policyFileData(sc, *policy);
    CHECK(data.type == "rbf");
    CHECK(data.inputs == sc.policyInputs);
    CHECK(bitEqual(data.max_control, sc.maxControl));
    const auto back = roundTrip(sc, *policy);
    REQUIRE(dynamic_cast<const SquashedPolicy*>(back.get()) != nullptr);
    CHECK(bitEqual(back->params(), policy->params()));
    CHECK(bitEqual(innerRbf(*back).hyp(), innerRbf(*policy).hyp()));
    requireSameControls(sc, *policy, *back);
  }
  SECTION("squashed linear") {
    const Scenario sc = loadScenario(configPath("unicycle.yaml"));
    Rng rng(22);
    auto policy = buildInitialPolicy(sc, rng);
    // A nonzero bias, to see it is carried over.
    Vec p = policy->params();
    p(0) = 0.25;
    p(1) = -1.5;
    policy->setParams(p);
    CHECK(policyFileData(sc, *policy).type == "linear");
    const auto back = roundTrip(sc, *policy);
    CHECK(bitEqual(back->params(), policy->params()));
    requireSameControls(sc, *policy, *back);
  }
  SECTION("unsquashed RBF") {
    const Scenario sc = parseLines(withLinesAfter(cartPoleLines(), 19, {"  squash: false"}));
    Rng rng(23);
    const auto policy = buildInitialPolicy(sc, rng);
    const PolicyFileData data = policyFileData(sc, *policy);
    CHECK(data.max_control.size() == 0);
    const auto back = roundTrip(sc, *policy);
    CHECK(dynamic_cast<const RbfPolicy*>(back.get()) != nullptr);
    CHECK(bitEqual(back->params(), policy->params()));
    requireSameControls(sc, *policy, *back);
  }
}

TEST_CASE("policy files must fit the scenario", "[scenario][policy][io]") {
  const Scenario sc = parseLines(cartPoleLines());
  Rng rng(31);
  const auto policy = buildInitialPolicy(sc, rng);
  const PolicyFileData good = policyFileData(sc, *policy);
  CHECK_NOTHROW(policyFromFile(sc, good, "p.yaml"));

  SECTION("other inputs") {
    PolicyFileData data = good;
    std::swap(data.inputs[0], data.inputs[1]);
    CHECK_THROWS_MATCHES(policyFromFile(sc, data, "p.yaml"), InvalidArgument,
                         MessageAt("p.yaml: the policy's inputs [v, x, dtheta, sin(theta), cos(theta)] are "
                                   "not the scenario's indices.policy_inputs [x, v, dtheta, sin(theta), "
                                   "cos(theta)]"));
    data.inputs = {"x", "v", "dtheta", "theta"};
    data.parameters["centres"] = good.parameter("centres").leftCols(4);
    data.parameters["log_hyper"] = good.parameter("log_hyper").bottomRows(6);
    CHECK_THROWS_MATCHES(policyFromFile(sc, data, "p.yaml"), InvalidArgument,
                         MessageHas("are not the scenario's indices.policy_inputs"));
  }
  SECTION("too many outputs") {
    PolicyFileData data = good;
    data.parameters["targets"] = Mat(good.parameter("targets").rows(), 2);
    data.parameters["targets"] << good.parameter("targets"), good.parameter("targets");
    data.parameters["log_hyper"] = Mat(good.parameter("log_hyper").rows(), 2);
    data.parameters["log_hyper"] << good.parameter("log_hyper"), good.parameter("log_hyper");
    data.max_control = Vec::Constant(2, 10.0);
    CHECK_THROWS_MATCHES(policyFromFile(sc, data, "p.yaml"), InvalidArgument,
                         MessageAt("p.yaml: the policy has 2 outputs, but the cart_pole plant has 1 "
                                   "control input"));
  }
  SECTION("a linear policy with too many outputs") {
    PolicyFileData data;
    data.type = "linear";
    data.inputs = sc.policyInputs;
    data.parameters["weights"] = Mat::Zero(2, 5);
    data.parameters["bias"] = Mat::Zero(2, 1);
    CHECK_THROWS_MATCHES(policyFromFile(sc, data, "p.yaml"), InvalidArgument,
                         MessageHas("the policy has 2 outputs"));
  }
  SECTION("an unknown type") {
    PolicyFileData data = good;
    data.type = "mlp";
    CHECK_THROWS_MATCHES(policyFromFile(sc, data, "p.yaml"), InvalidArgument,
                         MessageHas("p.yaml: unknown policy type 'mlp'"));
  }
  SECTION("only policies of the registered types can be written") {
    const SquashedPolicy twice(policy->clone(), Vec::Constant(1, 5.0));
    CHECK_THROWS_MATCHES(policyFileData(sc, twice), InvalidArgument,
                         MessageHas("only policies of the registered types (rbf, linear)"));
  }
}
