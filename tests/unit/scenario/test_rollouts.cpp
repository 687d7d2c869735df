// Rollouts of a scenario's plant: reproducibility from the seed, the independent random
// streams, measurement noise, random, replayed and policy actions, the unicycle's constraint,
// and the trajectory table with its CSV round trip.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "scenario_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

RolloutRequest randomRequest(std::uint64_t seed, Index horizon, bool noise = true) {
  RolloutRequest r;
  r.seed = seed;
  r.horizon = horizon;
  r.noise = noise;
  return r;
}

void requireIdentical(const ScenarioRollout& a, const ScenarioRollout& b) {
  CHECK(a.seed == b.seed);
  CHECK(a.actionSource == b.actionSource);
  CHECK(a.rollout.steps == b.rollout.steps);
  CHECK(a.rollout.stoppedByConstraint == b.rollout.stoppedByConstraint);
  CHECK(bitEqual(a.start, b.start));
  CHECK(bitEqual(a.rollout.observed, b.rollout.observed));
  CHECK(bitEqual(a.rollout.latent, b.rollout.latent));
  CHECK(bitEqual(a.rollout.actions, b.rollout.actions));
  CHECK(bitEqual(a.rollout.cost, b.rollout.cost));
  CHECK(bitEqual(a.startCost, b.startCost));
}

Index column(const TrajectoryTable& table, const std::string& name) {
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    if (table.columns[i] == name) return static_cast<Index>(i);
  }
  FAIL("no column " << name);
  return -1;
}

double sampleStd(const Vec& x) {
  const double mean = x.mean();
  return std::sqrt((x.array() - mean).square().sum() / static_cast<double>(x.size() - 1));
}

/// loss_cp at a point: the pole tip (x + l sin theta, -l cos theta) against (0, l).
double cartPoleCost(double x, double theta, double l, double width) {
  const double d2 = std::pow(x + l * std::sin(theta), 2) + std::pow(l * (std::cos(theta) + 1.0), 2);
  return 1.0 - std::exp(-d2 / (2.0 * width * width));
}

std::string withoutText(std::string text, const std::string& part) {
  const auto at = text.find(part);
  if (at == std::string::npos) throw std::runtime_error("'" + part + "' not in the text");
  return text.erase(at, part.size());
}

}  // namespace

TEST_CASE("a rollout is reproducible from its seed", "[scenario][rollout]") {
  const Scenario sc = parseLines(cartPoleLines());
  const ScenarioRollout a = runScenarioRollout(sc, randomRequest(5, 10));
  const ScenarioRollout b = runScenarioRollout(sc, randomRequest(5, 10));
  requireIdentical(a, b);
  CHECK(a.actionSource == "random");
  CHECK(a.rollout.steps == 10);
  CHECK_FALSE(a.rollout.stoppedByConstraint);
  CHECK(a.rollout.observed.rows() == 11);
  CHECK(a.rollout.actions.rows() == 10);
  CHECK(a.rollout.cost.size() == 10);

  const ScenarioRollout c = runScenarioRollout(sc, randomRequest(6, 10));
  CHECK_FALSE(bitEqual(a.start, c.start));
  CHECK_FALSE(bitEqual(a.rollout.actions, c.rollout.actions));
  CHECK_FALSE(bitEqual(a.rollout.observed, c.rollout.observed));
  CHECK_FALSE(bitEqual(a.rollout.latent, c.rollout.latent));
}

TEST_CASE("the random streams of a seed are independent", "[scenario][rollout]") {
  const Scenario sc = parseLines(cartPoleLines());
  const ScenarioRollout noisy = runScenarioRollout(sc, randomRequest(5, 10, true));
  const ScenarioRollout clean = runScenarioRollout(sc, randomRequest(5, 10, false));
  // Turning the noise off changes neither the start state nor the random actions, and so not
  // the latent trajectory either.
  CHECK(bitEqual(noisy.start, clean.start));
  CHECK(bitEqual(noisy.rollout.actions, clean.rollout.actions));
  CHECK(bitEqual(noisy.rollout.latent, clean.rollout.latent));
  CHECK(bitEqual(noisy.rollout.cost, clean.rollout.cost));
  // A fixed start draws nothing from the start stream: the actions stay the same.
  RolloutRequest fixed = randomRequest(5, 10, false);
  fixed.start = Vec::Constant(4, 0.05);
  const ScenarioRollout given = runScenarioRollout(sc, fixed);
  CHECK(bitEqual(given.start, *fixed.start));
  CHECK(bitEqual(given.rollout.latent.row(0).transpose(), *fixed.start));
  CHECK(bitEqual(given.rollout.actions, clean.rollout.actions));

  // The streams are distinct generators, each a function of (seed, stream) only.
  Rng s1 = streamRng(5, 1), s1again = streamRng(5, 1), s2 = streamRng(5, 2), t1 = streamRng(6, 1);
  const double a = s1.normal();
  CHECK(a == s1again.normal());
  CHECK(a != s2.normal());
  CHECK(a != t1.normal());
}

TEST_CASE("the start state is drawn from the start distribution", "[scenario][rollout]") {
  // 2000 one-step rollouts: the start states' means and standard deviations.
  const Scenario sc = parseLines(withLine(withLine(cartPoleLines(), 14, "  mean: [1, -2, 0, 3]"), 15,
                                          "  std: [0.1, 0.2, 0.3, 0.4]"));
  const Index n = 2000;
  Mat starts(n, 4);
  for (Index k = 0; k < n; ++k) {
    RolloutRequest r = randomRequest(static_cast<std::uint64_t>(k + 100), 1, false);
    starts.row(k) = runScenarioRollout(sc, r).start.transpose();
  }
  const Vec mean = (Vec(4) << 1.0, -2.0, 0.0, 3.0).finished();
  const Vec sd = (Vec(4) << 0.1, 0.2, 0.3, 0.4).finished();
  for (Index j = 0; j < 4; ++j) {
    INFO("state " << j);
    CHECK(std::abs(starts.col(j).mean() - mean(j)) < 4.0 * sd(j) / std::sqrt(static_cast<double>(n)));
    CHECK(sampleStd(starts.col(j)) == Approx(sd(j)).epsilon(0.07));
  }
}

TEST_CASE("measurement noise: none when off, the scenario's std when on", "[scenario][rollout]") {
  const Scenario pendulum = loadScenario(configPath("pendulum.yaml"));  // std [0.1, 0.01]
  const ScenarioRollout clean = runScenarioRollout(pendulum, randomRequest(3, 200, false));
  CHECK(bitEqual(clean.rollout.observed, clean.rollout.latent));

  const ScenarioRollout noisy = runScenarioRollout(pendulum, randomRequest(3, 200, true));
  const Mat residual = noisy.rollout.observed - noisy.rollout.latent;
  CHECK((residual.row(0).array() != 0.0).all());  // the first observation is noisy, too
  for (Index j = 0; j < 2; ++j) {
    INFO("state " << j);
    // 201 draws: the sample std is within 4 standard errors (about 5% each) of the std.
    CHECK(sampleStd(residual.col(j)) == Approx(pendulum.noiseStd(j)).epsilon(0.2));
    CHECK(std::abs(residual.col(j).mean()) < 4.0 * pendulum.noiseStd(j) / std::sqrt(201.0));
  }
  // The two states' noise is independent.
  const Vec a = residual.col(0).array() - residual.col(0).mean();
  const Vec b = residual.col(1).array() - residual.col(1).mean();
  CHECK(std::abs(a.dot(b) / (a.norm() * b.norm())) < 4.0 / std::sqrt(201.0));
}

TEST_CASE("random actions lie within the control limits", "[scenario][rollout]") {
  const Scenario sc = parseLines(doublePendulumLines());  // max_control [1, 3]
  const ScenarioRollout r = runScenarioRollout(sc, randomRequest(8, 20, false));
  const Mat& u = r.rollout.actions;
  REQUIRE(u.rows() == 20);
  REQUIRE(u.cols() == 2);
  CHECK(u.col(0).cwiseAbs().maxCoeff() <= 1.0);
  CHECK(u.col(1).cwiseAbs().maxCoeff() <= 3.0);
  // Each control uses its own range: 20 uniform draws in [-3, 3] all within [-1, 1] would
  // have probability 3^-20.
  CHECK(u.col(1).cwiseAbs().maxCoeff() > 1.0);
  CHECK(u.col(0).cwiseAbs().maxCoeff() > 0.5);
  CHECK(u.col(0).minCoeff() < 0.0);
  CHECK(u.col(0).maxCoeff() > 0.0);
}

TEST_CASE("random actions are drawn within learning.random_action_scale of the limits", "[scenario][rollout]") {
  Scenario sc = parseLines(doublePendulumLines());  // max_control [1, 3]
  const ScenarioRollout full = runScenarioRollout(sc, randomRequest(8, 20, false));
  sc.learning.randomActionScale = 0.2;
  const ScenarioRollout scaled = runScenarioRollout(sc, randomRequest(8, 20, false));
  // The same uniform draws, scaled: every action a fifth of the full-range one.
  REQUIRE(scaled.rollout.actions.rows() == 20);
  CHECK((scaled.rollout.actions - 0.2 * full.rollout.actions).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(scaled.rollout.actions.col(0).cwiseAbs().maxCoeff() <= 0.2);
  CHECK(scaled.rollout.actions.col(1).cwiseAbs().maxCoeff() <= 0.6);
  CHECK(full.rollout.actions.col(1).cwiseAbs().maxCoeff() > 0.6);
}

TEST_CASE("replayed actions reproduce a rollout", "[scenario][rollout]") {
  const Scenario sc = parseLines(cartPoleLines());
  const ScenarioRollout first = runScenarioRollout(sc, randomRequest(12, 10, true));
  // Through the trajectory file, as `pilco rollout --actions` reads it.
  const TrajectoryTable table = parseCsv(formatCsv(trajectoryTable(sc, first)), "first.csv");
  const Mat actions = actionSequence(sc, table, "first.csv", 10);
  CHECK(bitEqual(actions, first.rollout.actions));

  RolloutRequest replay = randomRequest(12, 10, false);
  replay.actions = actions;
  const ScenarioRollout again = runScenarioRollout(sc, replay);
  CHECK(again.actionSource == "replayed");
  CHECK(bitEqual(again.rollout.actions, first.rollout.actions));
  CHECK(bitEqual(again.rollout.latent, first.rollout.latent));
  CHECK(bitEqual(again.rollout.observed, first.rollout.latent));  // no noise
  CHECK(bitEqual(again.rollout.cost, first.rollout.cost));

  // From the same start state under another seed.
  RolloutRequest other = randomRequest(99, 10, false);
  other.actions = actions;
  other.start = first.start;
  CHECK(bitEqual(runScenarioRollout(sc, other).rollout.latent, first.rollout.latent));

  // A prefix of the actions replays a prefix of the rollout.
  RolloutRequest shorter = randomRequest(12, 4, false);
  shorter.actions = actionSequence(sc, table, "first.csv", 4);
  const ScenarioRollout part = runScenarioRollout(sc, shorter);
  CHECK(bitEqual(part.rollout.latent, first.rollout.latent.topRows(5)));
}

TEST_CASE("bad action sequences and start states are rejected", "[scenario][rollout]") {
  const Scenario sc = parseLines(cartPoleLines());
  const TrajectoryTable table = trajectoryTable(sc, runScenarioRollout(sc, randomRequest(1, 3)));
  CHECK_THROWS_MATCHES(actionSequence(sc, table, "t.csv", 5), InvalidArgument,
                       MessageHas("t.csv: 4 rows of actions, but the rollout has 5 steps"));
  TrajectoryTable renamed = table;
  renamed.columns[column(table, "u")] = "force";
  CHECK_THROWS_MATCHES(actionSequence(sc, renamed, "t.csv", 2), InvalidArgument,
                       MessageHas("t.csv: no column 'u' (the scenario's controls are u)"));

  RolloutRequest wrongWidth = randomRequest(1, 3);
  wrongWidth.actions = Mat::Zero(3, 2);
  CHECK_THROWS_AS(runScenarioRollout(sc, wrongWidth), InvalidArgument);
  RolloutRequest tooShort = randomRequest(1, 3);
  tooShort.actions = Mat::Zero(2, 1);
  CHECK_THROWS_MATCHES(runScenarioRollout(sc, tooShort), InvalidArgument,
                       MessageHas("the action sequence must have 3 rows of 1 controls"));
  RolloutRequest badStart = randomRequest(1, 3);
  badStart.start = Vec::Zero(3);
  CHECK_THROWS_MATCHES(runScenarioRollout(sc, badStart), InvalidArgument,
                       MessageHas("the start state has 3 entries, but the cart_pole plant has 4 ODE states"));
}

TEST_CASE("the policy input is the predicted state with sin and cos", "[scenario][rollout][policy]") {
  const Scenario cp = parseLines(cartPoleLines());
  const Vec full = (Vec(4) << 0.5, -1.0, 2.0, 0.3).finished();
  const Vec in = policyInput(cp, full);
  REQUIRE(in.size() == 5);
  CHECK(in(0) == 0.5);
  CHECK(in(1) == -1.0);
  CHECK(in(2) == 2.0);
  CHECK(in(3) == std::sin(0.3));
  CHECK(in(4) == std::cos(0.3));

  // Another order and selection: inputs (cos(theta), x).
  const Scenario other = parseLines(withLine(cartPoleLines(), 11, "  policy_inputs: [cos(theta), x]"));
  const Vec two = policyInput(other, full);
  REQUIRE(two.size() == 2);
  CHECK(two(0) == std::cos(0.3));
  CHECK(two(1) == 0.5);

  // The unicycle's inputs include augmented variables (xc, yc after the 12 ODE states and
  // dx, dy, dxc, dyc).
  const Scenario uni = loadScenario(configPath("unicycle.yaml"));
  const Vec z = Vec::LinSpaced(18, 1.0, 18.0);
  const Vec u = policyInput(uni, z);
  CHECK(u == (Vec(10) << 1, 2, 3, 4, 5, 17, 18, 8, 9, 11).finished());
}

TEST_CASE("a policy rollout applies the policy at the observed state", "[scenario][rollout][policy]") {
  const Scenario sc = parseLines(cartPoleLines());
  Rng rng(4);
  const auto policy = buildInitialPolicy(sc, rng);
  RolloutRequest request = randomRequest(2, 10, true);
  request.policy = policy->clone();
  request.policySource = "initial.yaml";
  const ScenarioRollout r = runScenarioRollout(sc, request);
  CHECK(r.actionSource == "policy initial.yaml");
  REQUIRE(r.rollout.steps == 10);
  for (Index t = 0; t < 10; ++t) {
    INFO("step " << t);
    const Vec expected = policy->control(policyInput(sc, r.rollout.observed.row(t).transpose()));
    CHECK(bitEqual(r.rollout.actions.row(t).transpose(), expected));
    CHECK(std::abs(r.rollout.actions(t, 0)) <= 10.0);
  }
  // The start state comes from the same stream as for random actions.
  CHECK(bitEqual(r.start, runScenarioRollout(sc, randomRequest(2, 1)).start));
}

TEST_CASE("the unicycle rollout ends when it falls over", "[scenario][rollout][unicycle]") {
  const std::string text = readText(configPath("unicycle.yaml"));
  const Scenario sc = parseScenario(text, "unicycle.yaml");
  const ScenarioRollout r = runScenarioRollout(sc, randomRequest(1, sc.learning.horizon, true));
  REQUIRE(r.rollout.stoppedByConstraint);
  const Index steps = r.rollout.steps;
  CHECK(steps < sc.learning.horizon);
  CHECK(r.rollout.latent.rows() == steps + 1);
  CHECK(r.rollout.actions.rows() == steps);
  const double halfPi = std::numbers::pi / 2.0;
  // theta (roll) and psif (pitch) stay within their bounds in every recorded row.
  CHECK(r.rollout.latent.col(7).cwiseAbs().maxCoeff() <= halfPi);
  CHECK(r.rollout.latent.col(10).cwiseAbs().maxCoeff() <= halfPi);
  const TrajectoryTable table = trajectoryTable(sc, r);
  CHECK_THAT(table.comments[1], Catch::Contains("(stopped by a state constraint: "));
  // The message names the state, its value, its bounds and the step that left them.
  CHECK_THAT(r.rollout.constraintViolation,
             Catch::Matches("(theta|psif) = -?[0-9.e+-]+ left \\[-1.5708, 1.5708\\] at step " +
                            std::to_string(r.rollout.steps + 1)));
  CHECK(table.values.rows() == steps + 1);

  // Without the constraints, the same seed gives the same rollout up to the stop, and the
  // next state is the first to leave the bounds.
  const std::string unconstrained = withoutText(
      withoutText(withoutText(text, "  constraints:\n"),
                  "    - {state: theta, min: -1.5707963267948966, max: 1.5707963267948966}   # roll\n"),
      "    - {state: psif, min: -1.5707963267948966, max: 1.5707963267948966}    # pitch\n");
  const Scenario unbounded = parseScenario(unconstrained, "unicycle_free.yaml");
  REQUIRE(unbounded.constraints.empty());
  const ScenarioRollout f = runScenarioRollout(unbounded, randomRequest(1, steps + 1, true));
  REQUIRE(f.rollout.steps == steps + 1);
  CHECK_FALSE(f.rollout.stoppedByConstraint);
  CHECK(bitEqual(f.rollout.latent.topRows(steps + 1), r.rollout.latent));
  CHECK(bitEqual(f.rollout.observed.topRows(steps + 1), r.rollout.observed));
  CHECK(bitEqual(f.rollout.actions.topRows(steps), r.rollout.actions));
  const double roll = f.rollout.latent(steps + 1, 7), pitch = f.rollout.latent(steps + 1, 10);
  CHECK((std::abs(roll) > halfPi || std::abs(pitch) > halfPi));
}

TEST_CASE("the trajectory table has the documented columns and rows", "[scenario][rollout][table]") {
  const Scenario sc = parseLines(cartPoleLines());
  const ScenarioRollout r = runScenarioRollout(sc, randomRequest(7, 10, true));
  const TrajectoryTable table = trajectoryTable(sc, r);
  CHECK(table.columns == std::vector<std::string>{"step", "time", "x", "v", "dtheta", "theta", "u", "latent.x",
                                                  "latent.v", "latent.dtheta", "latent.theta", "cost"});
  REQUIRE(table.values.rows() == 11);
  REQUIRE(table.values.cols() == 12);
  REQUIRE(table.comments.size() == 3);
  CHECK_THAT(table.comments[0], Catch::Contains("scenario 'test' (test.yaml)"));
  CHECK_THAT(table.comments[1], Catch::Contains("seed 7, actions: random, steps: 10"));
  for (Index t = 0; t <= 10; ++t) {
    INFO("row " << t);
    CHECK(table.values(t, 0) == static_cast<double>(t));
    CHECK(table.values(t, 1) == Approx(0.1 * static_cast<double>(t)).epsilon(1e-15));
    CHECK(bitEqual(table.values.row(t).segment(2, 4), r.rollout.observed.row(t)));
    CHECK(table.values(t, 6) == (t < 10 ? r.rollout.actions(t, 0) : 0.0));
    CHECK(bitEqual(table.values.row(t).segment(7, 4), r.rollout.latent.row(t)));
    // The cost column is loss_cp (pole length 0.5, width 0.25) of the latent state.
    const double x = table.values(t, column(table, "latent.x"));
    const double theta = table.values(t, column(table, "latent.theta"));
    CHECK(table.values(t, 11) == Approx(cartPoleCost(x, theta, 0.5, 0.25)).epsilon(1e-12).margin(1e-15));
  }
  CHECK(r.startCost(0) == table.values(0, 11));
}

TEST_CASE("the unicycle's table has the full state and both controls", "[scenario][rollout][table]") {
  const Scenario sc = loadScenario(configPath("unicycle.yaml"));
  const ScenarioRollout r = runScenarioRollout(sc, randomRequest(4, 3, false));
  const TrajectoryTable table = trajectoryTable(sc, r);
  std::vector<std::string> expected{"step", "time"};
  for (const auto& n : sc.fullStates) expected.push_back(n);
  expected.push_back("u1");
  expected.push_back("u2");
  for (const auto& n : sc.fullStates) expected.push_back("latent." + n);
  expected.push_back("cost");
  CHECK(table.columns == expected);
  CHECK(table.columns.size() == 2 + 18 + 2 + 18 + 1);
  REQUIRE(table.values.rows() == r.rollout.steps + 1);
  const Index last = table.values.rows() - 1;
  CHECK(table.values(last, column(table, "u1")) == 0.0);
  CHECK(table.values(last, column(table, "u2")) == 0.0);
  CHECK(table.values(0, column(table, "u2")) == r.rollout.actions(0, 1));
  // The augmented columns are computed from the state: dx = r_w dpsiw cos(phi).
  for (Index t = 0; t <= last; ++t) {
    const double dpsiw = table.values(t, column(table, "latent.dpsiw"));
    const double phi = table.values(t, column(table, "latent.phi"));
    CHECK(table.values(t, column(table, "latent.dx")) == Approx(0.225 * dpsiw * std::cos(phi)).margin(1e-14));
  }
}

TEST_CASE("the trajectory table round-trips through CSV bit for bit", "[scenario][rollout][table]") {
  for (const std::string file : {"cartpole.yaml", "unicycle.yaml"}) {
    INFO(file);
    const Scenario sc = loadScenario(configPath(file));
    const ScenarioRollout r = runScenarioRollout(sc, randomRequest(13, 5, true));
    const TrajectoryTable table = trajectoryTable(sc, r);
    const TrajectoryTable back = parseCsv(formatCsv(table), "t.csv");
    CHECK(back.columns == table.columns);
    CHECK(back.comments == table.comments);
    CHECK(bitEqual(back.values, table.values));
  }
}

TEST_CASE("a scenario that loads can write its trajectory file", "[scenario][rollout][table]") {
  // A linear system names its own states. Names that cannot be CSV column names, or that
  // collide with the table's other columns (the control u, step, time, cost), must be
  // rejected when the file is read, not when the first rollout is written.
  for (const std::string names : {"[pos x, v]", "[u, v]", "[time, v]", "[x, cost]"}) {
    INFO(names);
    const std::vector<std::string> lines{
        "plant:",
        "  type: linear_system",
        "  parameters: {state_names: " + names + ", A: [[0, 1], [-1, 0]], B: [[0], [1]]}",
        "  sampling_time: 0.1",
        "  measurement_noise_std: [0, 0]",
        "indices: {state: " + names + ", dynamics_inputs: " + names + ", policy_inputs: " + names +
            ", difference_targets: " + names + "}",
        "start: {mean: [0, 0], std: [1, 1]}",
        "policy: {type: linear, max_control: [1]}",
        "cost: {type: saturating, target: [0, 0], weights: [[1, 0], [0, 1]]}",
        "dynmodel: {type: gp}",
        "learning: {horizon: 2, iterations: 1}"};
    try {
      const Scenario sc = parseLines(lines);
      const TrajectoryTable table = trajectoryTable(sc, runScenarioRollout(sc, randomRequest(1, 2)));
      CHECK_NOTHROW(parseCsv(formatCsv(table), "t.csv"));
    } catch (const spec::InputError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains("state_names"));
    }
  }
}
