// Training data from trajectories against the original's trainDynModel on the cart-pole
// pipeline of the reference vectors (scenario_cartPole.json: 3 rollouts of 40 steps).
#include <catch2/catch.hpp>

#include "pilco/core/error.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/train/training_data.hpp"
#include "support/reference.hpp"

using namespace pilco;

namespace {

// The repository's root, from the reference directory <root>/tests/data/reference.
const std::string kRoot = std::string(PILCO_REFERENCE_DIR) + "/../../..";

/// A trajectory table as `pilco rollout` writes it, from a reference rollout: the observed
/// states x_0..x_{H-1} are the first columns of xx, x_H the last row of yy, the controls the
/// last column of xx (0 in the last row).
TrajectoryTable tableFromReference(const YAML::Node& rollout) {
  const Mat xx = pilco::test::matrix(rollout["xx"]);
  const Mat yy = pilco::test::matrix(rollout["yy"]);
  const Index h = xx.rows();
  TrajectoryTable t;
  t.columns = {"step", "x", "v", "dtheta", "theta", "u"};
  t.values = Mat::Zero(h + 1, 6);
  for (Index i = 0; i < h; ++i) {
    t.values(i, 0) = static_cast<double>(i);
    t.values.row(i).segment(1, 4) = xx.row(i).head(4);
    t.values(i, 5) = xx(i, 6);
  }
  t.values(h, 0) = static_cast<double>(h);
  t.values.row(h).segment(1, 4) = yy.row(h - 1);
  return t;
}

}  // namespace

TEST_CASE("training data: the cart-pole rollouts give trainDynModel's inputs and targets",
          "[training_data][reference]") {
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  const auto cases = pilco::test::referenceCases("scenario_cartPole.json");
  const YAML::Node rollouts = cases.at(0)["inputs"]["rollouts"];
  std::vector<TrajectoryTable> tables;
  std::vector<std::string> sources;
  for (std::size_t k = 0; k < rollouts.size(); ++k) {
    tables.push_back(tableFromReference(rollouts[k]));
    sources.push_back("rollout " + std::to_string(k + 1));
  }
  const TrainingData data = trainingData(sc, tables, sources);
  const YAML::Node model = cases.at(0)["outputs"]["dynmodel"];
  const Mat inputs = pilco::test::matrix(model["inputs"]);
  const Mat targets = pilco::test::matrix(model["targets"]);
  REQUIRE(data.inputs.rows() == 120);
  pilco::test::requireClose(data.inputs, inputs, 1e-15, 1e-15, "inputs");
  pilco::test::requireClose(data.targets, targets, 1e-14, 1e-15, "targets");
  CHECK(data.inputNames == std::vector<std::string>{"x", "v", "dtheta", "sin(theta)", "cos(theta)", "u"});
  CHECK(data.targetNames == std::vector<std::string>{"x", "v", "dtheta", "theta"});
}

TEST_CASE("training data: absolute targets where a variable is not learned as a difference",
          "[training_data]") {
  Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  sc.layout.differenceTargets = {0, 1};  // x and v as differences, dtheta and theta absolute
  TrajectoryTable t;
  t.columns = {"x", "v", "dtheta", "theta", "u", "cost"};  // the cost is not a model input
  t.values.resize(3, 6);
  t.values << 1, 2, 3, 4, 0.5, 9,  //
      2, 4, 6, 8, -0.5, 9,         //
      4, 8, 12, 16, 0, 9;
  const TrainingData d = trainingData(sc, t, "t.csv");
  REQUIRE(d.inputs.rows() == 2);
  CHECK(d.inputs(0, 0) == 1);
  CHECK(d.inputs(0, 3) == std::sin(4.0));
  CHECK(d.inputs(0, 4) == std::cos(4.0));
  CHECK(d.inputs(1, 5) == -0.5);
  CHECK(d.targets(0, 0) == 1);   // 2 - 1
  CHECK(d.targets(0, 1) == 2);   // 4 - 2
  CHECK(d.targets(0, 2) == 6);   // absolute
  CHECK(d.targets(1, 3) == 16);  // absolute
}

TEST_CASE("training data: missing columns and too short trajectories are errors",
          "[training_data][invalid]") {
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  TrajectoryTable t;
  t.columns = {"x", "v", "dtheta", "u"};
  t.values = Mat::Zero(3, 4);
  CHECK_THROWS_WITH(trainingData(sc, t, "a.csv"), Catch::Contains("a.csv: no column 'theta'"));
  t.columns = {"x", "v", "dtheta", "theta"};
  CHECK_THROWS_WITH(trainingData(sc, t, "b.csv"), Catch::Contains("b.csv: no column 'u'"));
  t.columns = {"x", "v", "dtheta", "theta", "u"};
  t.values = Mat::Zero(1, 5);
  CHECK_THROWS_WITH(trainingData(sc, t, "c.csv"), Catch::Contains("c.csv: 1 row; a trajectory needs at least 2"));
  CHECK_THROWS_AS(trainingData(sc, std::vector<TrajectoryTable>{}, {}), InvalidArgument);
}

TEST_CASE("training data: a trajectory of another plant, or values no plant has, are refused before training",
          "[training_data]") {
  const Scenario pendulum = loadScenario(kRoot + "/configs/pendulum.yaml");
  TrajectoryTable cartPole;  // a cart-pole trajectory: it holds the pendulum's dtheta, theta and u too
  cartPole.columns = {"step", "time", "x", "v", "dtheta", "theta", "u", "cost"};
  cartPole.values = Mat::Zero(3, 8);
  CHECK_THROWS_WITH(trainingData(pendulum, cartPole, "cp.csv"), Catch::Contains("cp.csv: column 'x' is not a variable of scenario 'pendulum'"));

  TrajectoryTable huge;
  huge.columns = {"dtheta", "theta", "u"};
  huge.values = Mat::Zero(3, 3);
  huge.values(1, 1) = 1e300;
  CHECK_THROWS_WITH(trainingData(pendulum, huge, "h.csv"), Catch::Contains("h.csv: data row 2, column 'theta': 1e+300 is beyond +-1e15"));
  huge.values(1, 1) = 0;
  huge.values(2, 2) = -2e15;
  CHECK_THROWS_WITH(trainingData(pendulum, huge, "h.csv"), Catch::Contains("data row 3, column 'u'"));
  huge.values(2, 2) = 1e14;  // large, but a number a plant could report
  CHECK(trainingData(pendulum, huge, "h.csv").inputs.rows() == 2);
}

TEST_CASE("training data: steps and times must follow the scenario's sampling time", "[training_data][invalid]") {
  const Scenario pendulum = loadScenario(kRoot + "/configs/pendulum.yaml");  // dt = 0.1
  TrajectoryTable t;
  t.columns = {"step", "time", "dtheta", "theta", "u"};
  t.values = Mat::Zero(3, 5);
  t.values.col(0) << 0, 1, 2;
  t.values.col(1) << 0, 0.1, 0.2;
  CHECK(trainingData(pendulum, t, "ok.csv").inputs.rows() == 2);
  t.values(2, 1) = 0.25;
  CHECK_THROWS_WITH(trainingData(pendulum, t, "t.csv"),
                    Catch::Contains("t.csv: row 3: time 0.25 is 0.15 s after the row before; the scenario samples "
                                    "every 0.1 s (plant.sampling_time)"));
  t.values(2, 1) = 0.2;
  t.values(2, 0) = 3;
  CHECK_THROWS_WITH(trainingData(pendulum, t, "s.csv"),
                    Catch::Contains("s.csv: row 3: step 3 does not follow step 1"));
}
