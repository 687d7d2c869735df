// GP training against the original's train.m on the cart-pole pipeline of the reference
// vectors (scenario_cartPole.json: 120 points, 6 inputs, 4 outputs, full GP).
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/gp/evidence.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/train/model_io.hpp"
#include "support/reference.hpp"

using namespace pilco;

namespace {

TrainingData referenceData() {
  const auto cases = pilco::test::referenceCases("scenario_cartPole.json");
  const YAML::Node model = cases.at(0)["outputs"]["dynmodel"];
  TrainingData data;
  data.inputs = pilco::test::matrix(model["inputs"]);
  data.targets = pilco::test::matrix(model["targets"]);
  data.targetNames = {"x", "v", "dtheta", "theta"};
  return data;
}

}  // namespace

TEST_CASE("GP training: the start point is train.m's", "[gp_training][reference]") {
  const auto cases = pilco::test::referenceCases("scenario_cartPole.json");
  const YAML::Node model = cases.at(0)["outputs"]["dynmodel"];
  const TrainingData data = referenceData();
  pilco::test::requireClose(initialHyperParameters(data.inputs, data.targets),
                            pilco::test::matrix(model["hyp_init"]), 1e-13, 1e-14, "hyp_init");
}

TEST_CASE("GP training: the cart-pole model reaches the original's penalised objective",
          "[gp_training][reference]") {
  const auto cases = pilco::test::referenceCases("scenario_cartPole.json");
  const YAML::Node model = cases.at(0)["outputs"]["dynmodel"];
  const Mat final = pilco::test::matrix(model["nlml_train_final"]);
  const TrainingData data = referenceData();
  GpTrainingSettings settings;  // the original's 300 iterations, curb snr 1000, ls 100
  const GpTrainingResult r = trainDynamicsModel(data, settings);
  REQUIRE_FALSE(r.sparse);
  REQUIRE(r.outputs.size() == 4);
  const CurbSettings curb = defaultCurb(data.inputs);
  for (Index a = 0; a < 4; ++a) {
    const auto& o = r.outputs[static_cast<std::size_t>(a)];
    INFO("output " << a << ": ours " << o.objectiveAfter << ", original " << final(0, a)
                   << ", status " << o.status << ", iterations " << o.iterations);
    // No worse than the original by more than 1e-3 relative.
    CHECK(o.objectiveAfter <= final(0, a) + 1e-3 * std::abs(final(0, a)));
    CHECK(o.objectiveAfter < o.objectiveBefore);
    // The reported objective is the penalised objective at the returned hyper-parameters.
    const Objective check = penalisedNegLogLikelihood(data.inputs, data.targets.col(a),
                                                      r.model.hyp.col(a), curb);
    CHECK(check.value == Approx(o.objectiveAfter).epsilon(1e-12));
    CHECK(o.noiseStd == Approx(std::exp(r.model.hyp(7, a))));
    CHECK(o.signalToNoise == Approx(std::exp(r.model.hyp(6, a) - r.model.hyp(7, a))));
  }
}

TEST_CASE("GP training: a stop request ends the optimisations and marks the result", "[gp_training]") {
  const TrainingData data = referenceData();
  std::atomic<bool> stop{true};
  GpTrainingSettings settings;
  settings.stop = &stop;
  const GpTrainingResult stopped = trainDynamicsModel(data, settings);
  CHECK(stopped.interrupted);
  for (const auto& o : stopped.outputs) CHECK(o.status == OptimiserStatus::StoppedByCaller);
  stop = false;
  const GpTrainingResult whole = trainDynamicsModel(data, settings);
  CHECK_FALSE(whole.interrupted);
}

TEST_CASE("GP training: the full GP's stall rule ends an output once its objective stops moving",
          "[gp_training]") {
  const TrainingData data = referenceData();
  GpTrainingSettings settings;
  settings.fullStallIterations = 0;  // every output to its iteration limit or convergence
  settings.fullLineSearchEvaluations = 0;
  const GpTrainingResult whole = trainDynamicsModel(data, settings);
  // Loose enough that every output's progress falls below it within the 300 iterations.
  settings.fullStallIterations = 3;
  settings.fullStallTolerance = 1e-2;
  const GpTrainingResult stalled = trainDynamicsModel(data, settings);
  REQUIRE(stalled.outputs.size() == whole.outputs.size());
  bool anyStalled = false;
  for (std::size_t a = 0; a < whole.outputs.size(); ++a) {
    const OutputTraining& w = whole.outputs[a];
    const OutputTraining& s = stalled.outputs[a];
    INFO("output " << a << ": " << s.iterations << " iterations (" << s.status << ") against " << w.iterations);
    CHECK(s.iterations <= w.iterations);
    CHECK(s.objectiveAfter < s.objectiveBefore);
    if (s.status == OptimiserStatus::Stalled) {
      anyStalled = true;
      CHECK(s.iterations < w.iterations);
    }
  }
  CHECK(anyStalled);
}

TEST_CASE("GP training: the scenario's dynmodel block sets the full GP's stopping rules", "[gp_training]") {
  DynamicsModelSettings m;
  m.fullStallIterations = 7;
  m.fullStallTolerance = 1e-5;
  m.fullLineSearchEvaluations = 15;
  Scenario sc;
  sc.dynamicsModel = m;
  const GpTrainingSettings s = trainingSettings(sc);
  CHECK(s.fullStallIterations == 7);
  CHECK(s.fullStallTolerance == 1e-5);
  CHECK(s.fullLineSearchEvaluations == 15);
}
