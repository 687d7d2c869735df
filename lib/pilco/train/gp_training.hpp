#pragma once
// Training the GP dynamics model (the seed's train.m, section 7.3.1):
//  1. Full GP, one per output, independently (in parallel): minimise the penalised negative
//     log marginal likelihood (hypCurb: the evidence of an SE-ARD GP with noise plus penalties
//     on length-scales far from the input spread and on signal-to-noise ratios above the curb)
//     with Ipopt's limited-memory quasi-Newton method. Started from the previous model's
//     hyper-parameters when given, else as train.m: log std of each input, log std of the
//     target, log of a tenth of it for the noise.
//  2. FITC sparse GP, when there are more training points than inducing inputs: the
//     hyper-parameters of the full GP are kept and the inducing inputs (one set shared by the
//     outputs, or one per output) are optimised on the FITC evidence, started from the
//     previous model's inducing inputs or from k-means centres of the training inputs (then
//     with three times the iterations, as the original trains a new set longer).
// Numerical trouble never ends a run: a start point whose kernel matrix cannot be factorised
// is retried from train.m's start, then with the noise raised to where the kernel matrix
// factorises (up to three retries); failed points during the search are rejected by the
// optimiser, which keeps the best point it evaluated.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pilco/gp/gp_model.hpp"
#include "pilco/gp/training_options.hpp"
#include "pilco/opt/optimiser_status.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco {

/// Where a training is, after each optimiser iteration.
struct TrainingProgress {
  std::string stage;  ///< "dtheta" (an output's hyper-parameters) or "inducing inputs"
  Index iteration = 0, maxIterations = 0;
  double objective = 0;  ///< the stage's objective at the iterate (negative log evidence)
  double seconds = 0;    ///< since the stage began
};

/// The scenario's options (GpTrainingOptions) and what only the caller sets.
struct GpTrainingSettings : GpTrainingOptions {
  double tolerance = 1e-8;       ///< optimiser convergence tolerance
  std::uint64_t seed = 1;        ///< k-means initialisation of the inducing inputs
  /// When set and it becomes true, every optimisation stops at its next iteration and the
  /// result is marked interrupted (its model is then not the trained one: discard it).
  const std::atomic<bool>* stop = nullptr;
  /// Told after every optimiser iteration (may be empty). Outputs train in parallel, so it
  /// may be called from several threads at once.
  std::function<void(const TrainingProgress&)> progress;
};

/// What training did for one output.
struct OutputTraining {
  std::string name;
  /// Penalised negative log likelihood; both 0 when no start point could be evaluated
  /// (status Start_Point_Not_Factorisable).
  double objectiveBefore = 0, objectiveAfter = 0;
  double noiseStd = 0, signalStd = 0, signalToNoise = 0;
  Index iterations = 0;
  Index restarts = 0;  ///< start points retried (train.m's start, then more noise)
  OptimiserStatus status = OptimiserStatus::UnknownStatus;
  double seconds = 0;
};

struct GpTrainingResult {
  GpModel model;
  std::vector<OutputTraining> outputs;
  bool sparse = false;
  /// The inducing inputs' objective (FITC's or the VFE bound, GpTrainingOptions::sparseObjective),
  /// summed over outputs.
  double sparseObjectiveBefore = 0, sparseObjectiveAfter = 0;
  InducingObjective sparseObjective = InducingObjective::Fitc;
  /// Per output, the share of the prior variance the trained inducing inputs leave unexplained
  /// at the training inputs (inducingCoverageGap); empty for a full GP or when it could not be
  /// computed.
  Vec sparseCoverageGap;
  Index sparseIterations = 0;
  Index sparseEvaluations = 0;  ///< FITC evidence evaluations, the start point included
  OptimiserStatus sparseStatus = OptimiserStatus::UnknownStatus;
  bool interrupted = false;  ///< settings.stop ended an optimisation: not a trained model
  double seconds = 0;
};

/// The train.m initial hyper-parameters for a data set ((D + 2) x E). Zero-spread columns get
/// a spread of 1 (a constant input carries no information; its length-scale is then 1).
Mat initialHyperParameters(const Mat& inputs, const Mat& targets);

/// k-means centres (Lloyd's algorithm from a k-means++ start, seeded) of the rows of `points`.
Mat kMeansCentres(const Mat& points, Index k, std::uint64_t seed, Index iterations = 100);

/// Trains the model on `data`. `previous`, when non-null and of the same input and output
/// dimensions, provides the start hyper-parameters (and inducing inputs, if it has them of the
/// right size). Throws InvalidArgument for empty or non-finite data.
GpTrainingResult trainDynamicsModel(const TrainingData& data, const GpTrainingSettings& settings,
                                    const GpModel* previous = nullptr);

}  // namespace pilco
