#pragma once
// What training a GP dynamics model is told by a scenario (its dynmodel block): declared once,
// here, below both the scenario module that reads the block and the train module that trains.
#include "pilco/core/types.hpp"

namespace pilco {

/// What the inducing inputs are trained to: FITC's evidence (the original's fitc.m) or the
/// variational bound (VFE), whose inducing inputs cover the data instead of explaining the
/// uncovered points as noise (gp/evidence.hpp, items 3 and 4). Either way the model predicts
/// with FITC's equations.
enum class InducingObjective { Fitc, Variational };

/// The objective's name in scenario and model files: "fitc" or "vfe".
constexpr const char* inducingObjectiveKey(InducingObjective o) {
  return o == InducingObjective::Variational ? "vfe" : "fitc";
}

struct GpTrainingOptions {
  Index inducingPoints = 300;  ///< FITC when there are more training points than this
  bool sharedInducing = true;  ///< one set of inducing inputs for all outputs
  Index fullIterations = 300;  ///< optimiser iterations per output, full GP
  /// A full GP output's optimisation stops once its objective improved by less than
  /// fullStallTolerance of itself over fullStallIterations iterations (0: never), or when one
  /// line search needs more than fullLineSearchEvaluations evaluations (0: no limit; 20 is the
  /// cap of the original's minimize). Without them an output's evidence at 800 pendulum points
  /// crept on for all 300 iterations (184 s) without changing in its first eight digits; with
  /// them, pendulum and cart-pole seeds 1 to 10 were each solved by trial 5 (README, "Learning
  /// results").
  Index fullStallIterations = 10;
  double fullStallTolerance = 1e-6;
  Index fullLineSearchEvaluations = 20;
  Index sparseIterations = 500;   ///< optimiser iterations, inducing inputs
  /// The inducing inputs' optimisation stops once the FITC objective improved by less than
  /// sparseStallTolerance of itself over sparseStallIterations iterations (0: never).
  Index sparseStallIterations = 20;
  double sparseStallTolerance = 1e-4;
  /// Quasi-Newton pairs the inducing inputs' search keeps, and its scaling: the gradient
  /// curvature y'y / s'y (false) or the step curvature s'y / s's (true, Ipopt's scalar1). More
  /// pairs and the step scaling, without the stall rule, reach a lower FITC objective with
  /// several times the evaluations (docs/performance-history.md, "FITC training against the
  /// original's").
  Index sparseMemory = 10;
  bool sparseStepScaling = false;
  /// Line-search trial points predicted to raise the FITC objective are refused unevaluated
  /// (MinimiseSettings::skipPredictedRejections).
  bool sparseSkipPredictedRejections = false;
  InducingObjective sparseObjective = InducingObjective::Fitc;
  double signalToNoise = 1000;    ///< hypCurb's snr
  double lengthScaleRatio = 100;  ///< hypCurb's ls
};

}  // namespace pilco
