// Acceptance tests of GP training: what a trained model does downstream, rather than the
// objective values alone.
//  * The cart-pole model trained on the reference training set drives the same horizon
//    predictions (state means and covariances, expected cost) as the original's trained model,
//    and a model at the untrained start hyper-parameters does not.
//  * Above the inducing-point count FITC takes over and predicts held-out transitions of the
//    cart-pole plant like the full GP on the same data.
//  * Shared and per-output inducing inputs, recovery from a start point whose kernel matrix
//    cannot be factorised, and warm starts from a previous model.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/gp/evidence.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/propagation/value.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/train/training_data.hpp"
#include "propagation/fixtures.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

// The repository's root, from the reference directory <root>/tests/data/reference.
const std::string kRoot = std::string(PILCO_REFERENCE_DIR) + "/../../..";

/// The reference training set: dynmodel inputs / targets of the cart-pole pipeline (120 points
/// from 3 rollouts of 40 steps; 6 inputs, 4 outputs).
TrainingData referenceData() {
  const YAML::Node model = referenceCases("scenario_cartPole.json").at(0)["outputs"]["dynmodel"];
  TrainingData data;
  data.inputs = matrix(model["inputs"]);
  data.targets = matrix(model["targets"]);
  data.targetNames = {"x", "v", "dtheta", "theta"};
  return data;
}

/// The first `rows` transitions of a data set.
TrainingData head(const TrainingData& data, Index rows) {
  TrainingData out = data;
  out.inputs = data.inputs.topRows(rows);
  out.targets = data.targets.topRows(rows);
  return out;
}

/// Transitions of `count` random-action rollouts of `horizon` steps, seeds firstSeed, ...
TrainingData rolloutData(const Scenario& sc, std::uint64_t firstSeed, int count, Index horizon) {
  std::vector<TrajectoryTable> tables;
  std::vector<std::string> sources;
  for (int k = 0; k < count; ++k) {
    RolloutRequest request;
    request.seed = firstSeed + static_cast<std::uint64_t>(k);
    request.horizon = horizon;
    tables.push_back(trajectoryTable(sc, runScenarioRollout(sc, request)));
    sources.push_back("seed " + std::to_string(request.seed));
  }
  return trainingData(sc, tables, sources);
}

/// Column-wise root mean square.
Vec rms(const Mat& a) { return a.array().square().colwise().mean().sqrt().transpose(); }

/// How far the horizon predictions of a dynamics model are from the reference initial_policy
/// predictions (made with the original's trained model), over steps 1..kFirstSteps and 1..H.
///  * means: max_i |dM_i| / sqrt(M_i^2 + Sigma_ii), relative to the root mean square of the
///    variable under the reference prediction (a mean near zero is judged against its spread);
///  * covariances: max_ij |dSigma_ij| / sqrt(Sigma_ii Sigma_jj), i.e. relative variance errors
///    on the diagonal and correlation errors off it;
///  * expected cost: max |dL| (the cost lies in [0, 1]).
constexpr int kFirstSteps = 10;
struct PipelineAgreement {
  double meanFirst = 0, meanAll = 0;
  double covFirst = 0, covAll = 0;
  double costAll = 0;
};

PipelineAgreement pipelineAgreement(const GpModel& model) {
  const auto c = referenceCases("scenario_cartPole.json").front();
  const YAML::Node settings = c["inputs"]["settings"];
  const YAML::Node out = c["outputs"];
  const StateLayout layout = layoutFromReference(settings["plant"]);
  const auto policy = squashedRbfFromReference(out["initial_policy"]["policy_p"], settings["policy_maxU"]);
  YAML::Node costNode = settings["cost"];
  costNode["fcn"] = "loss_cp";
  const auto cost = distanceCostFromReference(costNode);
  const int H = static_cast<int>(number(settings["H"]));
  const Mat M = matrix(out["initial_policy"]["M"]);
  const auto Sigma = pages(out["initial_policy"]["Sigma"]);
  const Mat fantasyMean = matrix(out["initial_policy"]["fantasy_mean"]);

  const Trajectory traj = predictTrajectory(vector(c["inputs"]["mu0Sim"]), matrix(c["inputs"]["S0Sim"]), layout,
                                            GpPredictor(model, GpKind::Full), *policy, *cost, H);
  REQUIRE(static_cast<int>(traj.means.size()) == H + 1);
  PipelineAgreement a;
  for (int t = 1; t <= H; ++t) {
    const auto k = static_cast<std::size_t>(t);
    const Vec dm = traj.means[k] - M.col(t);
    const Mat ds = traj.covariances[k] - Sigma[k];
    const Vec var = Sigma[k].diagonal();
    double em = 0, es = 0;
    for (Index i = 0; i < dm.size(); ++i) {
      em = std::max(em, std::abs(dm(i)) / std::sqrt(M(i, t) * M(i, t) + var(i)));
      for (Index j = 0; j < dm.size(); ++j) es = std::max(es, std::abs(ds(i, j)) / std::sqrt(var(i) * var(j)));
    }
    a.meanAll = std::max(a.meanAll, em);
    a.covAll = std::max(a.covAll, es);
    a.costAll = std::max(a.costAll, std::abs(traj.costMean[k] - fantasyMean(0, t)));
    if (t <= kFirstSteps) {
      a.meanFirst = a.meanAll;
      a.covFirst = a.covAll;
    }
  }
  return a;
}

}  // namespace

TEST_CASE("GP training: trained cart-pole model predicts like the original's", "[gp_training][acceptance]") {
  // Two trainings of a non-convex objective may stop at slightly different optima, so the
  // bounds are those of "the same model" rather than of "the same numbers": 1e-2 relative over
  // the first 10 steps, 5e-2 over the horizon of 40, where differences grow through the
  // dynamics, and 1e-2 absolute on the expected cost. Measured: our training reaches the
  // original's optimum (hyper-parameters equal to about 1e-7), and the predictions agree to
  // 1.2e-8 (means) / 8.5e-8 (covariances) over the first 10 steps, 8.4e-8 / 4.7e-7 over the
  // horizon, 3e-9 on the cost: the rounding level of this ill-conditioned pipeline (see
  // test_propagation_reference.cpp). The untrained start hyper-parameters give 0.24 / 0.71 over
  // the first 10 steps, 0.77 / 1.67 over the horizon and 2.7e-2 on the cost: each bound fails.
  constexpr double kFirstRel = 1e-2, kAllRel = 5e-2, kCostAbs = 1e-2;
  const TrainingData data = referenceData();
  const GpTrainingResult r = trainDynamicsModel(data, GpTrainingSettings{});
  REQUIRE_FALSE(r.sparse);
  REQUIRE(r.model.hyp.allFinite());

  const PipelineAgreement trained = pipelineAgreement(r.model);
  INFO("trained: means " << trained.meanFirst << " (first " << kFirstSteps << " steps), " << trained.meanAll
                         << " (horizon); covariances " << trained.covFirst << ", " << trained.covAll
                         << "; cost " << trained.costAll);
  CHECK(trained.meanFirst < kFirstRel);
  CHECK(trained.covFirst < kFirstRel);
  CHECK(trained.meanAll < kAllRel);
  CHECK(trained.covAll < kAllRel);
  CHECK(trained.costAll < kCostAbs);

  // The same assertions fail for the model at the start point of training.
  GpModel untrainedModel = r.model;
  untrainedModel.hyp = initialHyperParameters(data.inputs, data.targets);
  const PipelineAgreement untrained = pipelineAgreement(untrainedModel);
  INFO("untrained: means " << untrained.meanFirst << ", " << untrained.meanAll << "; covariances "
                           << untrained.covFirst << ", " << untrained.covAll << "; cost " << untrained.costAll);
  CHECK_FALSE(untrained.meanFirst < kFirstRel);
  CHECK_FALSE(untrained.covFirst < kFirstRel);
  CHECK_FALSE(untrained.meanAll < kAllRel);
  CHECK_FALSE(untrained.covAll < kAllRel);
  CHECK_FALSE(untrained.costAll < kCostAbs);
}

TEST_CASE("GP training: FITC kicks in above the inducing-point count and predicts like the full GP",
          "[gp_training][acceptance]") {
  // 600 transitions from 15 random-action cart-pole rollouts of 40 steps (seeds 1..15) and 80
  // held-out ones (seeds 101, 102). The inducing inputs get 10 x 3 = 30 optimiser iterations
  // (a new set is trained three times longer): the default 1500 would take about ten minutes
  // here (0.2 s per FITC evaluation at 600 points and 300 inducing inputs); with 30 the test
  // takes about 30 s, most of it the two full-GP trainings on 600 points.
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  const TrainingData train = rolloutData(sc, 1, 15, 40);
  const TrainingData held = rolloutData(sc, 101, 2, 40);
  REQUIRE(train.inputs.rows() == 600);
  REQUIRE(held.inputs.rows() == 80);
  const Index D = train.inputs.cols(), E = train.targets.cols();

  GpTrainingSettings sparseSettings;
  sparseSettings.inducingPoints = 300;
  sparseSettings.sparseIterations = 10;
  GpTrainingSettings fullSettings = sparseSettings;
  fullSettings.inducingPoints = 10000;
  const GpTrainingResult sparse = trainDynamicsModel(train, sparseSettings);
  const GpTrainingResult full = trainDynamicsModel(train, fullSettings);

  REQUIRE(sparse.sparse);
  REQUIRE(sparse.model.induce.size() == 1);
  CHECK(sparse.model.induce[0].rows() == 300);
  CHECK(sparse.model.induce[0].cols() == D);
  CHECK(sparse.model.induce[0].allFinite());
  INFO("FITC objective " << sparse.sparseObjectiveBefore << " -> " << sparse.sparseObjectiveAfter << " ("
                         << sparse.sparseIterations << " iterations, " << sparse.sparseStatus << ")");
  CHECK(sparse.sparseObjectiveAfter < sparse.sparseObjectiveBefore);  // measured -4903 -> -4989
  CHECK(sparse.sparseIterations > 0);
  CHECK(sparse.sparseIterations <= 3 * sparseSettings.sparseIterations);
  REQUIRE_FALSE(full.sparse);
  CHECK(full.model.induce.empty());
  // The hyper-parameters come from the full GP in both cases, whatever the inducing settings.
  CHECK((sparse.model.hyp - full.model.hyp).cwiseAbs().maxCoeff() <= 1e-12);

  const Mat sparseMean = GpPredictor(sparse.model, GpKind::Sparse).mean(held.inputs);
  const Mat fullMean = GpPredictor(full.model, GpKind::Full).mean(held.inputs);
  const Vec scale = rms(held.targets);
  const Vec difference = rms(sparseMean - fullMean);
  const Vec sparseError = rms(sparseMean - held.targets);
  const Vec fullError = rms(fullMean - held.targets);
  for (Index a = 0; a < E; ++a) {
    INFO(train.targetNames[static_cast<std::size_t>(a)]
         << ": targets rms " << scale(a) << ", rms(sparse - full) " << difference(a) << ", rmse sparse "
         << sparseError(a) << ", full " << fullError(a));
    // Measured: rms(sparse - full) / rms(targets) = 1.8e-4 (x), 1.3e-2 (v), 1.3e-2 (dtheta),
    // 5.8e-4 (theta); the bound 0.1 leaves a factor 7 or more.
    CHECK(difference(a) < 0.1 * scale(a));
    // Measured rmse ratios sparse / full: 1.000, 1.029, 0.922, 1.002.
    CHECK(sparseError(a) < 1.25 * fullError(a));
    CHECK(fullError(a) < 1.25 * sparseError(a));
    // Both models carry information (measured rmse / rms(targets): 0.09 for x, whose one-step
    // change is mostly measurement noise, 0.02 to 0.03 for the others).
    CHECK(fullError(a) < 0.25 * scale(a));
  }
}

TEST_CASE("GP training: shared vs per-output inducing inputs", "[gp_training][acceptance]") {
  const TrainingData data = referenceData();  // 120 points
  const Index D = data.inputs.cols(), E = data.targets.cols();
  GpTrainingSettings settings;
  settings.inducingPoints = 40;
  settings.sparseIterations = 10;

  settings.sharedInducing = true;
  const GpTrainingResult shared = trainDynamicsModel(data, settings);
  REQUIRE(shared.sparse);
  REQUIRE(shared.model.induce.size() == 1);
  CHECK(shared.model.induce[0].rows() == 40);
  CHECK(shared.model.induce[0].cols() == D);
  CHECK(shared.sparseObjectiveAfter < shared.sparseObjectiveBefore);

  settings.sharedInducing = false;
  const GpTrainingResult perOutput = trainDynamicsModel(data, settings);
  REQUIRE(perOutput.sparse);
  REQUIRE(static_cast<Index>(perOutput.model.induce.size()) == E);
  for (const Mat& u : perOutput.model.induce) {
    CHECK(u.rows() == 40);
    CHECK(u.cols() == D);
    CHECK(u.allFinite());
  }
  CHECK(perOutput.sparseObjectiveAfter < perOutput.sparseObjectiveBefore);
  // All sets start at the same k-means centres, so the start objective is the shared one; each
  // set then follows its own output's gradient and they part.
  CHECK(perOutput.sparseObjectiveBefore == Approx(shared.sparseObjectiveBefore).epsilon(1e-12));
  for (Index a = 1; a < E; ++a) {
    CHECK((perOutput.model.induce[static_cast<std::size_t>(a)] - perOutput.model.induce[0]).cwiseAbs().maxCoeff() >
          1e-2);  // measured 1.1 to 1.2
  }
  // The reported objective is the FITC objective of the returned sets.
  CHECK(fitcNegLogLikelihood(perOutput.model.induce, data.inputs, data.targets, perOutput.model.hyp).value ==
        Approx(perOutput.sparseObjectiveAfter).epsilon(1e-10));
  // Both layouts give a working predictor.
  const Mat x = data.inputs.topRows(5);
  CHECK(GpPredictor(shared.model, GpKind::Sparse).mean(x).allFinite());
  CHECK(GpPredictor(perOutput.model, GpKind::Sparse).mean(x).allFinite());
}

TEST_CASE("GP training: training recovers from a start point that cannot be factorised",
          "[gp_training][acceptance]") {
  // 30 distinct inputs, each twice with different noisy targets: k(X, X) has 30 pairs of equal
  // rows, so the kernel matrix is singular up to the noise term.
  Rng rng(7);
  const Mat distinct = rng.normalMatrix(30, 2);
  TrainingData data;
  data.inputs.resize(60, 2);
  data.inputs << distinct, distinct;
  data.targets.resize(60, 1);
  for (Index i = 0; i < 60; ++i) {
    data.targets(i, 0) = std::sin(data.inputs(i, 0)) + 0.5 * data.inputs(i, 1) + 0.05 * rng.normal();
  }
  GpModel previous;
  previous.inputs = data.inputs;
  previous.targets = data.targets;
  previous.hyp = initialHyperParameters(data.inputs, data.targets);
  const Index noise = 3;  // row of log sn

  SECTION("log noise -50: the start point cannot be used") {
    previous.hyp(noise, 0) = -50.0;
    // Singular at the start: the evidence refuses it.
    CHECK_THROWS_AS(gpNegLogLikelihood(data.inputs, data.targets.col(0), previous.hyp.col(0)), NumericalError);
    GpTrainingResult r;
    REQUIRE_NOTHROW(r = trainDynamicsModel(data, GpTrainingSettings{}, &previous));
    REQUIRE(r.outputs.size() == 1);
    const OutputTraining& o = r.outputs[0];
    INFO("restarts " << o.restarts << ", status " << o.status << ", objective " << o.objectiveBefore << " -> "
                     << o.objectiveAfter << ", log noise " << r.model.hyp(noise, 0));
    CHECK(o.restarts > 0);
    CHECK(o.status != OptimiserStatus::UnknownStatus);
    CHECK(r.model.hyp.allFinite());
    CHECK(std::isfinite(o.noiseStd));
  }

  SECTION("noise 1e-9 of the signal: more noise makes it trainable") {
    // Pivots of the duplicated rows are about sn^2, which must exceed about n eps sf^2
    // (1.3e-14 sf^2 here): sn / sf = 1e-9 and 1e-8 are refused; measured: accepted after 2
    // restarts, at 1e-7.
    previous.hyp(noise, 0) = previous.hyp(2, 0) + std::log(1e-9);
    CHECK_THROWS_AS(gpNegLogLikelihood(data.inputs, data.targets.col(0), previous.hyp.col(0)), NumericalError);
    GpTrainingResult r;
    REQUIRE_NOTHROW(r = trainDynamicsModel(data, GpTrainingSettings{}, &previous));
    const OutputTraining& o = r.outputs[0];
    INFO("restarts " << o.restarts << ", status " << o.status << ", objective " << o.objectiveBefore << " -> "
                     << o.objectiveAfter << ", noise std " << o.noiseStd);
    CHECK(o.restarts > 0);
    CHECK(o.restarts <= 3);
    REQUIRE(std::isfinite(o.objectiveBefore));
    CHECK(o.objectiveAfter < o.objectiveBefore);
    CHECK(r.model.hyp.allFinite());
    // The trained noise explains the differences between duplicated targets (std 0.05).
    CHECK(o.noiseStd > 0.02);
    CHECK(o.noiseStd < 0.1);
    CHECK(penalisedNegLogLikelihood(data.inputs, data.targets.col(0), r.model.hyp.col(0), defaultCurb(data.inputs))
              .value == Approx(o.objectiveAfter).epsilon(1e-12));
  }
}

TEST_CASE("GP training: training from a previous model starts there", "[gp_training][acceptance]") {
  const TrainingData all = referenceData();
  const TrainingData firstTwo = head(all, 80);  // the first two rollouts
  const GpTrainingResult previous = trainDynamicsModel(firstTwo, GpTrainingSettings{});
  const CurbSettings curb = defaultCurb(all.inputs);

  GpTrainingSettings few;
  few.fullIterations = 3;
  const GpTrainingResult r = trainDynamicsModel(all, few, &previous.model);
  const Mat start = initialHyperParameters(all.inputs, all.targets);
  for (Index a = 0; a < all.targets.cols(); ++a) {
    const auto& o = r.outputs[static_cast<std::size_t>(a)];
    const double atPrevious =
        penalisedNegLogLikelihood(all.inputs, all.targets.col(a), previous.model.hyp.col(a), curb).value;
    const double atStart = penalisedNegLogLikelihood(all.inputs, all.targets.col(a), start.col(a), curb).value;
    INFO("output " << a << ": before " << o.objectiveBefore << ", at the previous hyp " << atPrevious
                   << ", at train.m's start " << atStart);
    CHECK(o.objectiveBefore == Approx(atPrevious).epsilon(1e-12));
    CHECK(std::abs(atStart - atPrevious) > 1.0);  // the check can tell the two start points apart
    CHECK(o.objectiveAfter <= o.objectiveBefore);
    CHECK(o.iterations <= 3);
  }

  // A previous model of other dimensions is ignored: training starts at train.m's point.
  GpModel other = previous.model;
  other.hyp = Mat::Zero(all.inputs.cols() + 1, all.targets.cols());
  const GpTrainingResult fresh = trainDynamicsModel(all, few, &other);
  for (Index a = 0; a < all.targets.cols(); ++a) {
    CHECK(fresh.outputs[static_cast<std::size_t>(a)].objectiveBefore ==
          Approx(penalisedNegLogLikelihood(all.inputs, all.targets.col(a), start.col(a), curb).value).epsilon(1e-12));
  }

  SECTION("inducing inputs of the right size are reused, and trained the normal length") {
    GpTrainingSettings sparse;
    sparse.inducingPoints = 40;
    sparse.sparseIterations = 5;
    const GpTrainingResult first = trainDynamicsModel(all, sparse);
    REQUIRE(first.sparse);
    sparse.fullIterations = 3;
    const GpTrainingResult again = trainDynamicsModel(all, sparse, &first.model);
    REQUIRE(again.sparse);
    CHECK(again.sparseObjectiveBefore ==
          Approx(fitcNegLogLikelihood(first.model.induce, all.inputs, all.targets, again.model.hyp).value)
              .epsilon(1e-12));
    CHECK(again.sparseIterations <= 5);  // not the tripled count of a new set
  }
}
