// Acceptance tests of GP training (exploration build: prints measured agreements).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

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

const std::string kRoot = std::string(PILCO_REFERENCE_DIR) + "/../../..";

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Agreement {
  double meanFirst = 0, meanAll = 0;      // max |dM_i| / sqrt(M_i^2 + S_ii)
  double meanStdFirst = 0, meanStdAll = 0;  // max |dM_i| / sqrt(S_ii)
  double meanNormFirst = 0, meanNormAll = 0;  // |dM| / |M|
  double covFirst = 0, covAll = 0;        // max |dS_ij| / sqrt(S_ii S_jj)
  double covNormFirst = 0, covNormAll = 0;  // |dS|_F / |S|_F
  double costFirst = 0, costAll = 0;      // |dL|
};

Agreement compare(const Trajectory& traj, const Mat& M, const std::vector<Mat>& Sigma, const Mat& cost,
                  int H, int first) {
  Agreement a;
  for (int t = 1; t <= H; ++t) {
    const auto k = static_cast<std::size_t>(t);
    const Vec dm = traj.means[k] - M.col(t);
    const Mat ds = traj.covariances[k] - Sigma[k];
    const Vec var = Sigma[k].diagonal();
    double em = 0, ems = 0, es = 0;
    for (Index i = 0; i < dm.size(); ++i) {
      em = std::max(em, std::abs(dm(i)) / std::sqrt(M(i, t) * M(i, t) + var(i)));
      ems = std::max(ems, std::abs(dm(i)) / std::sqrt(var(i)));
      for (Index j = 0; j < dm.size(); ++j) es = std::max(es, std::abs(ds(i, j)) / std::sqrt(var(i) * var(j)));
    }
    const double emn = dm.norm() / M.col(t).norm();
    const double esn = ds.norm() / Sigma[k].norm();
    const double ec = std::abs(traj.costMean[k] - cost(0, t));
    std::printf("  t=%2d  mean %.3e  meanStd %.3e  meanNorm %.3e  cov %.3e  covNorm %.3e  cost %.3e\n", t, em, ems,
                emn, es, esn, ec);
    a.meanAll = std::max(a.meanAll, em);
    a.meanStdAll = std::max(a.meanStdAll, ems);
    a.meanNormAll = std::max(a.meanNormAll, emn);
    a.covAll = std::max(a.covAll, es);
    a.covNormAll = std::max(a.covNormAll, esn);
    a.costAll = std::max(a.costAll, ec);
    if (t <= first) {
      a.meanFirst = a.meanAll;
      a.meanStdFirst = a.meanStdAll;
      a.meanNormFirst = a.meanNormAll;
      a.covFirst = a.covAll;
      a.covNormFirst = a.covNormAll;
      a.costFirst = a.costAll;
    }
  }
  std::printf(" first: mean %.3e meanStd %.3e meanNorm %.3e cov %.3e covNorm %.3e cost %.3e\n", a.meanFirst,
              a.meanStdFirst, a.meanNormFirst, a.covFirst, a.covNormFirst, a.costFirst);
  std::printf(" all:   mean %.3e meanStd %.3e meanNorm %.3e cov %.3e covNorm %.3e cost %.3e\n", a.meanAll,
              a.meanStdAll, a.meanNormAll, a.covAll, a.covNormAll, a.costAll);
  return a;
}

TrainingData referenceData() {
  const YAML::Node model = referenceCases("scenario_cartPole.json").at(0)["outputs"]["dynmodel"];
  TrainingData data;
  data.inputs = matrix(model["inputs"]);
  data.targets = matrix(model["targets"]);
  data.targetNames = {"x", "v", "dtheta", "theta"};
  return data;
}

TrainingData rolloutData(const Scenario& sc, std::uint64_t firstSeed, int count, Index horizon) {
  std::vector<TrajectoryTable> tables;
  std::vector<std::string> sources;
  for (int k = 0; k < count; ++k) {
    RolloutRequest r;
    r.seed = firstSeed + static_cast<std::uint64_t>(k);
    r.horizon = horizon;
    tables.push_back(trajectoryTable(sc, runScenarioRollout(sc, r)));
    sources.push_back("seed " + std::to_string(r.seed));
  }
  return trainingData(sc, tables, sources);
}

}  // namespace

TEST_CASE("explore: trained cart-pole model predicts like the original's", "[gp_training][acceptance]") {
  const auto c = referenceCases("scenario_cartPole.json").front();
  const YAML::Node settings = c["inputs"]["settings"];
  const YAML::Node out = c["outputs"];
  const TrainingData data = referenceData();
  auto t0 = std::chrono::steady_clock::now();
  const GpTrainingResult r = trainDynamicsModel(data, GpTrainingSettings{});
  std::printf("training %.2f s\n", since(t0));
  std::cout << "ours\n" << r.model.hyp << "\nref\n" << matrix(out["dynmodel"]["hyp"]) << "\n";

  const StateLayout layout = layoutFromReference(settings["plant"]);
  const auto policy = squashedRbfFromReference(out["initial_policy"]["policy_p"], settings["policy_maxU"]);
  YAML::Node costNode = settings["cost"];
  costNode["fcn"] = "loss_cp";
  const auto cost = distanceCostFromReference(costNode);
  const int H = static_cast<int>(number(settings["H"]));
  const Vec m0 = vector(c["inputs"]["mu0Sim"]);
  const Mat S0 = matrix(c["inputs"]["S0Sim"]);
  const Mat M = matrix(out["initial_policy"]["M"]);
  const auto Sigma = pages(out["initial_policy"]["Sigma"]);
  const Mat fantasyMean = matrix(out["initial_policy"]["fantasy_mean"]);

  std::printf("trained:\n");
  compare(predictTrajectory(m0, S0, layout, GpPredictor(r.model, GpKind::Full), *policy, *cost, H), M, Sigma,
          fantasyMean, H, 10);
  GpModel init = r.model;
  init.hyp = initialHyperParameters(data.inputs, data.targets);
  std::printf("initial hyp:\n");
  compare(predictTrajectory(m0, S0, layout, GpPredictor(init, GpKind::Full), *policy, *cost, H), M, Sigma,
          fantasyMean, H, 10);
  GpModel refModel = r.model;
  refModel.hyp = matrix(out["dynmodel"]["hyp"]);
  std::printf("reference hyp (sanity):\n");
  compare(predictTrajectory(m0, S0, layout, GpPredictor(refModel, GpKind::Full), *policy, *cost, H), M, Sigma,
          fantasyMean, H, 10);
}

int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

TEST_CASE("explore: FITC", "[gp_training][acceptance][fitc]") {
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  const int rolls = envInt("ROLLS", 15);
  const Index m = envInt("IND", 300);
  const TrainingData train = rolloutData(sc, 1, rolls, 40);
  const TrainingData held = rolloutData(sc, 101, 2, 40);
  std::printf("train %ld held %ld\n", static_cast<long>(train.inputs.rows()), static_cast<long>(held.inputs.rows()));
  GpTrainingSettings fullSettings;
  fullSettings.inducingPoints = 10000;
  fullSettings.fullIterations = envInt("FULLIT", 300);
  auto t0 = std::chrono::steady_clock::now();
  const GpTrainingResult full = trainDynamicsModel(train, fullSettings);
  std::printf("full training %.2f s\n", since(t0));
  for (const auto& o : full.outputs)
    std::printf("  %s: %ld it %s %.2f s  %.6g -> %.6g\n", o.name.c_str(), static_cast<long>(o.iterations),
                o.status.c_str(), o.seconds, o.objectiveBefore, o.objectiveAfter);
  GpTrainingSettings sparseSettings;
  sparseSettings.inducingPoints = m;
  sparseSettings.fullIterations = fullSettings.fullIterations;
  sparseSettings.sparseIterations = envInt("SPIT", 500);
  t0 = std::chrono::steady_clock::now();
  const GpTrainingResult sparse = trainDynamicsModel(train, sparseSettings);
  std::printf("sparse training %.2f s (fitc %ld iterations, %s, %.6g -> %.6g)\n", since(t0),
              static_cast<long>(sparse.sparseIterations), sparse.sparseStatus.c_str(), sparse.sparseObjectiveBefore,
              sparse.sparseObjectiveAfter);
  std::printf("hyp diff %.3e\n", (full.model.hyp - sparse.model.hyp).cwiseAbs().maxCoeff());
  {
    t0 = std::chrono::steady_clock::now();
    const Objective f = fitcNegLogLikelihood(sparse.model.induce, train.inputs, train.targets, sparse.model.hyp);
    std::printf("one fitc eval %.3f s\n", since(t0));
    t0 = std::chrono::steady_clock::now();
    const Objective g = penalisedNegLogLikelihood(train.inputs, train.targets.col(0), sparse.model.hyp.col(0), defaultCurb(train.inputs));
    std::printf("one full eval %.3f s (%g %g)\n", since(t0), f.value, g.value);
  }

  const Mat ms = GpPredictor(sparse.model, GpKind::Sparse).mean(held.inputs);
  const Mat mf = GpPredictor(full.model, GpKind::Full).mean(held.inputs);
  GpModel untrained = sparse.model;
  untrained.induce = {kMeansCentres(train.inputs, m, 1)};
  const Mat mu = GpPredictor(untrained, GpKind::Sparse).mean(held.inputs);
  const auto rms = [](const Mat& a) { return Mat(a.array().square().colwise().mean().sqrt()); };
  std::cout << "rms targets " << rms(held.targets) << "\n";
  std::cout << "rms sparse-full " << rms(ms - mf) << "\n";
  std::cout << "rms untrained-full " << rms(mu - mf) << "\n";
  std::cout << "rmse sparse " << rms(ms - held.targets) << "\n";
  std::cout << "rmse full " << rms(mf - held.targets) << "\n";
  std::cout << "rmse untrained " << rms(mu - held.targets) << "\n";
  std::cout << std::flush;
  const Index D = held.inputs.cols();
  const GpPredictor ps(sparse.model, GpKind::Sparse);
  double maxd = 0;
  for (Index i = 0; i < 5; ++i) {
    const GaussianMap g = ps.predict(held.inputs.row(i).transpose(), Mat::Zero(D, D));
    maxd = std::max(maxd, (g.M - ms.row(i).transpose()).cwiseAbs().maxCoeff());
  }
  std::printf("predict vs mean %.3e\n", maxd);
}
