#pragma once
// What training a GP dynamics model is told by a scenario (its dynmodel block): declared once,
// here, below both the scenario module that reads the block and the train module that trains.
#include "pilco/core/types.hpp"

namespace pilco {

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
  double signalToNoise = 1000;    ///< hypCurb's snr
  double lengthScaleRatio = 100;  ///< hypCurb's ls
};

}  // namespace pilco
