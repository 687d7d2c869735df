// One-step propagation and the horizon value against the original package (base_propagated,
// base_value and the cart-pole pipeline).
#include <catch2/catch.hpp>

#include "pilco/core/error.hpp"
#include "pilco/propagation/value.hpp"
#include "propagation/fixtures.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {
// The original's derivative path (gp0d) and value path (gp0) differ by about 1e-11 relative;
// GP-based values are compared at 1e-9 (reference README, item 7).
constexpr double kRel = 1e-9;
constexpr double kAbs = 1e-10;
}  // namespace

TEST_CASE("propagate: one step matches propagated.m, values and all derivatives", "[propagation][reference]") {
  for (const auto& c : referenceCases("base_propagated.json")) {
    const std::string name = c["name"].as<std::string>();
    SECTION(name) {
      const YAML::Node in = c["inputs"];
      const YAML::Node out = c["outputs"];
      const StateLayout layout = layoutFromReference(in["plant"]);
      const GpModel model = gpModelFromReference(in["dynmodel"]);
      const GpPredictor gp(model, kindFromReference(in["dynmodel"]));
      const auto policy = squashedRbfFromReference(in["policy"]["p"], in["policy"]["maxU"]);
      const Vec m = vector(in["m"]);
      const Mat s = matrix(in["s"]);
      const Index D = m.size();

      const StepPrediction p = propagate(m, s, layout, gp, *policy, Derivatives::All);
      requireClose(p.M, matrix(out["Mnext"]), kRel, kAbs, name + " Mnext");
      requireClose(p.S, matrix(out["Snext"]), kRel, kAbs, name + " Snext");
      requireClose(p.dMdm, matrix(out["dMdm"]), kRel, kAbs, name + " dMdm");
      requireClose(p.dSdm, matrix(out["dSdm"]), kRel, kAbs, name + " dSdm");
      requireClose(p.dMds, symmetricColumns(matrix(out["dMds"]), D), kRel, kAbs, name + " dMds");
      requireClose(p.dSds, symmetricColumns(matrix(out["dSds"]), D), kRel, kAbs, name + " dSds");
      requireClose(p.dMdp, matrix(out["dMdp"]), kRel, kAbs, name + " dMdp");
      requireClose(p.dSdp, matrix(out["dSdp"]), kRel, kAbs, name + " dSdp");

      const StepPrediction v = propagate(m, s, layout, gp, *policy);
      requireClose(v.M, matrix(out["Mnext_propagate"]), kRel, kAbs, name + " Mnext (propagate)");
      requireClose(v.S, matrix(out["Snext_propagate"]), kRel, kAbs, name + " Snext (propagate)");
      CHECK(v.dMdm.size() == 0);
    }
  }
}

TEST_CASE("value: J and dJ/dp over H = 5 match value.m", "[propagation][reference]") {
  for (const auto& c : referenceCases("base_value.json")) {
    const std::string name = c["name"].as<std::string>();
    SECTION(name) {
      const YAML::Node in = c["inputs"];
      const YAML::Node out = c["outputs"];
      const StateLayout layout = layoutFromReference(in["plant"]);
      const GpPredictor gp(gpModelFromReference(in["dynmodel"]), kindFromReference(in["dynmodel"]));
      const auto policy = squashedRbfFromReference(in["p"], in["policy"]["maxU"]);
      const auto cost = distanceCostFromReference(in["cost"]);
      const int H = static_cast<int>(number(in["H"]));
      const double gamma = number(in["cost"]["gamma"]);
      const Vec m0 = vector(in["m0"]);
      const Mat S0 = matrix(in["S0"]);

      // The parameter vector in our order is the original's unwrap order.
      requireClose(policy->params(), matrix(out["p_unwrapped"]), 0.0, 0.0, name + " parameter order");

      for (const GradientMode mode : {GradientMode::Reverse, GradientMode::Forward}) {
        const std::string how = mode == GradientMode::Reverse ? " (reverse mode)" : " (forward mode)";
        const ValueResult withGrad = value(m0, S0, layout, gp, *policy, *cost, H, gamma, true, mode);
        requireClose(Mat::Constant(1, 1, withGrad.J), matrix(out["J"]), kRel, kAbs, name + " J" + how);
        requireClose(withGrad.dJdp, matrix(out["dJdp_unwrapped"]), kRel, kAbs, name + " dJdp" + how);
      }

      const ValueResult plain = value(m0, S0, layout, gp, *policy, *cost, H, gamma, false);
      requireClose(Mat::Constant(1, 1, plain.J), matrix(out["J_no_derivs"]), kRel, kAbs, name + " J (no derivatives)");
      CHECK(plain.dJdp.size() == 0);

      const Trajectory traj = predictTrajectory(m0, S0, layout, gp, *policy, *cost, H);
      const Mat means = matrix(out["step_means"]);
      const auto covs = pages(out["step_covs"]);
      const Mat costs = matrix(out["step_costs_undiscounted"]);
      REQUIRE(static_cast<Index>(traj.means.size()) == H + 1);
      for (int t = 1; t <= H; ++t) {
        requireClose(traj.means[static_cast<std::size_t>(t)], means.col(t - 1), kRel, kAbs, name + " step mean " + std::to_string(t));
        requireClose(traj.covariances[static_cast<std::size_t>(t)], covs[static_cast<std::size_t>(t - 1)], kRel, kAbs, name + " step covariance " + std::to_string(t));
        requireClose(Mat::Constant(1, 1, traj.costMean[static_cast<std::size_t>(t)]), Mat::Constant(1, 1, costs(0, t - 1)), kRel, kAbs, name + " step cost " + std::to_string(t));
      }
    }
  }
}

TEST_CASE("value: the cart-pole pipeline's trained model and initial policy over H = 40", "[propagation][reference]") {
  const auto c = referenceCases("scenario_cartPole.json").front();
  const YAML::Node settings = c["inputs"]["settings"];
  const YAML::Node out = c["outputs"];
  GpModel model;
  model.inputs = matrix(out["dynmodel"]["inputs"]);
  model.targets = matrix(out["dynmodel"]["targets"]);
  model.hyp = matrix(out["dynmodel"]["hyp"]);
  const GpPredictor gp(model, GpKind::Full);
  const StateLayout layout = layoutFromReference(settings["plant"]);
  const auto policy = squashedRbfFromReference(out["initial_policy"]["policy_p"], settings["policy_maxU"]);
  YAML::Node costNode = settings["cost"];
  costNode["fcn"] = "loss_cp";
  const auto cost = distanceCostFromReference(costNode);
  const int H = static_cast<int>(number(settings["H"]));
  const Vec m0 = vector(c["inputs"]["mu0Sim"]);
  const Mat S0 = matrix(c["inputs"]["S0Sim"]);

  // The trained model is ill-conditioned enough (signal-to-noise ratios near 100, length-scales
  // up to 270) that perturbing its training targets by 1e-16 relative moves the predicted means
  // by up to 4e-8 over the horizon: the per-step predictions are compared at 1e-7 relative / 1e-7
  // absolute, the value, which sums them, at 1e-8.
  constexpr double kPipelineRel = 1e-7;
  constexpr double kPipelineAbs = 1e-7;
  const Trajectory traj = predictTrajectory(m0, S0, layout, gp, *policy, *cost, H);
  const Mat M = matrix(out["initial_policy"]["M"]);
  const auto Sigma = pages(out["initial_policy"]["Sigma"]);
  const Mat fantasyMean = matrix(out["initial_policy"]["fantasy_mean"]);
  const Mat fantasyStd = matrix(out["initial_policy"]["fantasy_std"]);
  for (int t = 0; t <= H; ++t) {
    const auto k = static_cast<std::size_t>(t);
    requireClose(traj.means[k], M.col(t), kPipelineRel, kPipelineAbs, "pred M step " + std::to_string(t));
    requireClose(traj.covariances[k], Sigma[k], kPipelineRel, kPipelineAbs, "pred Sigma step " + std::to_string(t));
    requireClose(Mat::Constant(1, 1, traj.costMean[k]), Mat::Constant(1, 1, fantasyMean(0, t)), kPipelineRel, kPipelineAbs, "fantasy mean step " + std::to_string(t));
    requireClose(Mat::Constant(1, 1, traj.costStd[k]), Mat::Constant(1, 1, fantasyStd(0, t)), kPipelineRel, kPipelineAbs, "fantasy std step " + std::to_string(t));
  }

  for (const GradientMode mode : {GradientMode::Reverse, GradientMode::Forward}) {
    const ValueResult r = value(m0, S0, layout, gp, *policy, *cost, H, 1.0, true, mode);
    requireClose(Mat::Constant(1, 1, r.J), matrix(out["initial_policy"]["J"]), 1e-8, 1e-10, "J");
    // Gradient entries are compared relative to the gradient's scale (the conditioning above).
    const Mat dJdpRef = matrix(out["initial_policy"]["dJdp_unwrapped"]);
    requireClose(r.dJdp, dJdpRef, kPipelineRel, kPipelineRel * dJdpRef.cwiseAbs().maxCoeff(), "dJdp");
  }
  const ValueResult plain = value(m0, S0, layout, gp, *policy, *cost, H, 1.0, false);
  requireClose(Mat::Constant(1, 1, plain.J), matrix(out["initial_policy"]["J_no_derivs"]), 1e-8, 1e-10, "J (no derivatives)");
}
