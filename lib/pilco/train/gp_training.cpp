#include "pilco/train/gp_training.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <mutex>

#include "pilco/core/error.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/core/random.hpp"
#include "pilco/gp/evidence.hpp"
#include "pilco/opt/minimise.hpp"

namespace pilco {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Vec columnStd(const Mat& a) {
  const Index n = a.rows();
  Vec s(a.cols());
  for (Index j = 0; j < a.cols(); ++j) {
    const double mean = a.col(j).mean();
    const double var = n > 1 ? (a.col(j).array() - mean).square().sum() / static_cast<double>(n - 1) : 0.0;
    s(j) = std::sqrt(var);
  }
  return s;
}

Vec positiveSpread(Vec s) {
  for (Index j = 0; j < s.size(); ++j) {
    if (!(s(j) > 0.0) || !std::isfinite(s(j))) s(j) = 1.0;
  }
  return s;
}

/// Trains one output from `start`, which it leaves at the trained hyper-parameters.
OutputTraining trainOutput(const Mat& inputs, const Vec& targets, Vec& start, const Vec& fallback,
                           const CurbSettings& curb, const GpTrainingSettings& settings,
                           const std::string& name) {
  const auto t0 = std::chrono::steady_clock::now();
  const Index d = inputs.cols();
  OutputTraining out;
  const auto objective = [&](const Vec& h, Vec* gradient) {
    const Objective o = penalisedNegLogLikelihood(inputs, targets, h, curb);
    if (gradient) *gradient = o.gradient;
    return o.value;
  };
  MinimiseSettings ms;
  // As for the inducing inputs below: with the s'y/s's scaling, Ipopt's line search on the
  // evidence of 800 pendulum transitions went on for more than 10 minutes; this way, 12 s.
  ms.initialScaling = QuasiNewtonScaling::GradientCurvature;
  ms.maxIterations = settings.fullIterations;
  ms.tolerance = settings.tolerance;
  // The evidence is a sum of n terms: its rounding noise keeps the gradient from reaching a
  // tight tolerance, so also stop once it is small and the objective no longer moves.
  ms.acceptableTolerance = 1e-3;
  ms.acceptableIterations = 5;
  ms.objectiveChangeTolerance = 1e-10;
  // The evidence of hundreds of points can creep down by 1e-7 of itself per iteration for
  // hundreds of iterations (a pendulum output at n = 640: 300 iterations, 234 s, for 3e-5):
  // stop once it stalls, and end line searches lost in its rounding noise (both by default).
  ms.maxEvaluationsPerIteration = settings.fullLineSearchEvaluations;
  bool stalled = false;
  StallRule stall(settings.fullStallIterations, settings.fullStallTolerance);
  ms.progress = [&](const MinimiseProgress& p) {
    if (settings.progress) settings.progress({name, p.iteration, ms.maxIterations, p.value, secondsSince(t0)});
    if (settings.stop != nullptr && settings.stop->load()) return false;
    stalled = stall.stalled(p.bestValue);
    return !stalled;
  };
  for (int attempt = 0;; ++attempt) {
    try {
      stall = StallRule(settings.fullStallIterations, settings.fullStallTolerance);
      stalled = false;
      const MinimiseResult r = minimise(objective, start, ms);
      out.objectiveBefore = r.initialValue;
      out.objectiveAfter = r.value;
      out.iterations = r.iterations;
      out.status = stalled ? OptimiserStatus::Stalled : r.status;
      start = r.x;
      break;
    } catch (const NumericalError&) {
      // The start point's kernel matrix cannot be factorised. First fall back to train.m's
      // start (a previous model may carry a degenerate noise level), then raise the noise to
      // where the kernel matrix factorises (noise/signal of about sqrt(n eps)) and beyond.
      if (attempt == 3) {
        out.status = OptimiserStatus::StartPointNotFactorisable;
        out.objectiveBefore = out.objectiveAfter = 0.0;  // not evaluated; the status says so
        break;
      }
      if (attempt == 0 && !start.isApprox(fallback)) {
        start = fallback;
      } else {
        const double floor = start(d) + 0.5 * std::log(static_cast<double>(inputs.rows()) *
                                                       std::numeric_limits<double>::epsilon());
        start(d + 1) = std::max(start(d + 1), floor) + std::log(10.0);
      }
      ++out.restarts;
    }
  }
  out.signalStd = std::exp(start(d));
  out.noiseStd = std::exp(start(d + 1));
  out.signalToNoise = out.signalStd / out.noiseStd;
  out.seconds = secondsSince(t0);
  return out;
}

}  // namespace

Mat initialHyperParameters(const Mat& inputs, const Mat& targets) {
  const Index d = inputs.cols(), e = targets.cols();
  const Vec inputStd = positiveSpread(columnStd(inputs));
  const Vec targetStd = positiveSpread(columnStd(targets));
  Mat hyp(d + 2, e);
  for (Index a = 0; a < e; ++a) {
    hyp.col(a).head(d) = inputStd.array().log().matrix();
    hyp(d, a) = std::log(targetStd(a));
    hyp(d + 1, a) = std::log(targetStd(a) / 10.0);
  }
  return hyp;
}

Mat kMeansCentres(const Mat& points, Index k, std::uint64_t seed, Index iterations) {
  const Index n = points.rows();
  if (k < 1 || k > n) throw InvalidArgument("kMeansCentres: k must be in [1, number of points]");
  Rng rng(seed);
  Mat centres(k, points.cols());
  // k-means++: each new centre drawn with probability proportional to the squared distance
  // to the nearest centre so far.
  Vec nearest = Vec::Constant(n, std::numeric_limits<double>::infinity());
  Index first = std::min<Index>(n - 1, static_cast<Index>(rng.uniform() * static_cast<double>(n)));
  centres.row(0) = points.row(first);
  for (Index c = 1; c < k; ++c) {
    nearest = nearest.cwiseMin((points.rowwise() - centres.row(c - 1)).rowwise().squaredNorm());
    const double total = nearest.sum();
    Index pick = n - 1;
    if (total > 0.0) {
      double u = rng.uniform() * total;
      for (Index i = 0; i < n; ++i) {
        u -= nearest(i);
        if (u <= 0.0) {
          pick = i;
          break;
        }
      }
    } else {
      pick = std::min<Index>(n - 1, static_cast<Index>(rng.uniform() * static_cast<double>(n)));
    }
    centres.row(c) = points.row(pick);
  }
  std::vector<Index> assignment(static_cast<std::size_t>(n), -1);
  for (Index it = 0; it < iterations; ++it) {
    bool changed = false;
    for (Index i = 0; i < n; ++i) {
      Index best = 0;
      (centres.rowwise() - points.row(i)).rowwise().squaredNorm().minCoeff(&best);
      if (assignment[static_cast<std::size_t>(i)] != best) {
        assignment[static_cast<std::size_t>(i)] = best;
        changed = true;
      }
    }
    if (!changed) break;
    Mat sums = Mat::Zero(k, points.cols());
    Vec counts = Vec::Zero(k);
    for (Index i = 0; i < n; ++i) {
      sums.row(assignment[static_cast<std::size_t>(i)]) += points.row(i);
      counts(assignment[static_cast<std::size_t>(i)]) += 1.0;
    }
    for (Index c = 0; c < k; ++c) {
      if (counts(c) > 0) centres.row(c) = sums.row(c) / counts(c);  // empty clusters keep their centre
    }
  }
  return centres;
}

GpTrainingResult trainDynamicsModel(const TrainingData& data, const GpTrainingSettings& settings,
                                    const GpModel* previous) {
  const auto t0 = std::chrono::steady_clock::now();
  const Mat& x = data.inputs;
  const Mat& y = data.targets;
  if (x.rows() < 2 || x.rows() != y.rows() || x.cols() < 1 || y.cols() < 1) {
    throw InvalidArgument("GP training: need at least 2 training points with matching inputs and targets");
  }
  if (!x.allFinite() || !y.allFinite()) throw InvalidArgument("GP training: the training data are not finite");
  const Index d = x.cols(), e = y.cols(), n = x.rows();

  const Mat trainStart = initialHyperParameters(x, y);
  Mat start = trainStart;
  if (previous && previous->hyp.rows() == d + 2 && previous->hyp.cols() == e &&
      previous->hyp.allFinite()) {
    start = previous->hyp;
  }
  CurbSettings curb;
  curb.snr = settings.signalToNoise;
  curb.lengthScaleRatio = settings.lengthScaleRatio;
  curb.inputStd = positiveSpread(columnStd(x));

  GpTrainingResult result;
  result.outputs.resize(static_cast<std::size_t>(e));
  Mat hyp = start;
  parallelFor(e, [&](Index a) {
    // Each output reads and writes only its own column and entry.
    Vec column = start.col(a);
    const Vec fallback = trainStart.col(a);
    const std::string name = a < static_cast<Index>(data.targetNames.size())
                                 ? data.targetNames[static_cast<std::size_t>(a)]
                                 : "output " + std::to_string(a + 1);
    OutputTraining o = trainOutput(x, y.col(a), column, fallback, curb, settings, name);
    o.name = name;
    hyp.col(a) = column;
    result.outputs[static_cast<std::size_t>(a)] = std::move(o);
  });
  result.model.hyp = hyp;
  result.model.inputs = x;
  result.model.targets = y;

  const Index m = settings.inducingPoints;
  if (n > m) {
    // FITC: optimise the inducing inputs with the full GP's hyper-parameters.
    const Index sets = settings.sharedInducing ? 1 : e;
    std::vector<Mat> inducing;
    Index iterations = settings.sparseIterations;
    const bool reuse = previous && static_cast<Index>(previous->induce.size()) == sets &&
                       std::all_of(previous->induce.begin(), previous->induce.end(),
                                   [&](const Mat& u) { return u.rows() == m && u.cols() == d && u.allFinite(); });
    if (reuse) {
      inducing = previous->induce;
    } else {
      const Mat centres = kMeansCentres(x, m, settings.seed);
      inducing.assign(static_cast<std::size_t>(sets), centres);
      iterations *= 3;  // a new set is trained longer, as the original does
    }
    const bool variational = settings.sparseObjective == InducingObjective::Variational;
    const auto objective = [&](const Vec& packed, Vec* gradient) {
      const std::vector<Mat> u = unpackInducing(packed, m, d, sets);
      const Objective o = variational ? vfeNegLogLikelihood(u, x, y, hyp) : fitcNegLogLikelihood(u, x, y, hyp);
      if (gradient) *gradient = o.gradient;
      return o.value;
    };
    MinimiseSettings ms;
    ms.maxIterations = iterations;
    // Hundreds of inducing inputs have curvatures far apart; with the step scaling Ipopt
    // backtracked 3-4 times per iteration (cart-pole sizes: 4.5 evaluations per iteration,
    // against 1.05 with the gradient scaling, the default).
    ms.initialScaling = settings.sparseStepScaling ? QuasiNewtonScaling::StepCurvature
                                                   : QuasiNewtonScaling::GradientCurvature;
    ms.memory = settings.sparseMemory;
    ms.skipPredictedRejections = settings.sparseSkipPredictedRejections;
    ms.tolerance = settings.tolerance;
    // Hundreds of inducing inputs improve the evidence by ever smaller steps: stop once five
    // iterations in a row change it by less than 1e-8 of its size.
    ms.acceptableTolerance = 1e-3;
    ms.acceptableIterations = 5;
    ms.objectiveChangeTolerance = 1e-8;
    // And once the evidence stops improving: by less than sparseStallTolerance of itself over
    // sparseStallIterations iterations.
    StallRule stall(settings.sparseStallIterations, settings.sparseStallTolerance);
    bool stalled = false;
    const auto sparseStart = std::chrono::steady_clock::now();
    ms.progress = [&](const MinimiseProgress& p) {
      if (settings.progress)
        settings.progress({"inducing inputs", p.iteration, ms.maxIterations, p.value, secondsSince(sparseStart)});
      if (settings.stop != nullptr && settings.stop->load()) return false;
      stalled = stall.stalled(p.bestValue);
      return !stalled;
    };
    try {
      const MinimiseResult r = minimise(objective, packInducing(inducing), ms);
      inducing = unpackInducing(r.x, m, d, sets);
      result.sparseObjectiveBefore = r.initialValue;
      result.sparseObjectiveAfter = r.value;
      result.sparseIterations = r.iterations;
      result.sparseEvaluations = r.evaluations;
      result.sparseStatus = stalled ? OptimiserStatus::Stalled : r.status;
    } catch (const NumericalError&) {
      // The start set cannot be used (e.g. coinciding inducing inputs): keep it untrained
      // rather than stop; the FITC posterior adds a ridge to Kmm.
      result.sparseStatus = OptimiserStatus::StartPointNotFactorisable;
    }
    try {
      result.sparseCoverageGap = inducingCoverageGap(inducing, x, hyp);
    } catch (const NumericalError&) {
      // A diagnostic only: the model stands without it.
    }
    result.model.induce = std::move(inducing);
    result.sparse = true;
    result.sparseObjective = settings.sparseObjective;
  }
  result.interrupted = result.sparseStatus == OptimiserStatus::StoppedByCaller;
  for (const auto& o : result.outputs)
    if (o.status == OptimiserStatus::StoppedByCaller) result.interrupted = true;
  result.seconds = secondsSince(t0);
  return result;
}

}  // namespace pilco
