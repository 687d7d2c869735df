#include "pilco/train/one_step.hpp"

#include <cmath>
#include <numbers>

#include "pilco/core/error.hpp"
#include "pilco/gp/moment_matching.hpp"

namespace pilco {

OneStepPrediction predictOneStep(const GpModel& model, const Mat& inputs) {
  model.validate();
  if (inputs.cols() != model.inputDim()) {
    throw InvalidArgument("one-step prediction: inputs have " + std::to_string(inputs.cols()) +
                          " columns, the model " + std::to_string(model.inputDim()) + " inputs");
  }
  if (!inputs.allFinite()) throw InvalidArgument("one-step prediction: the inputs are not finite");
  const GpPredictor gp(model, model.sparse() ? GpKind::Sparse : GpKind::Full);
  const Index n = inputs.rows(), d = model.inputDim(), e = model.outputDim();
  OneStepPrediction p{Mat(n, e), Mat(n, e)};
  const Mat zero = Mat::Zero(d, d);
  for (Index i = 0; i < n; ++i) {
    const GaussianMap g = gp.predict(inputs.row(i).transpose(), zero);
    p.mean.row(i) = g.M.transpose();
    for (Index a = 0; a < e; ++a) {
      const double noise = std::exp(2.0 * model.hyp(d + 1, a));
      p.std(i, a) = std::sqrt(std::max(g.S(a, a), 0.0) + noise);
    }
  }
  return p;
}

std::vector<OneStepError> oneStepErrors(const OneStepPrediction& p, const Mat& targets) {
  if (targets.rows() != p.mean.rows() || targets.cols() != p.mean.cols()) {
    throw InvalidArgument("one-step errors: the targets do not match the predictions");
  }
  const Index n = targets.rows();
  std::vector<OneStepError> out(static_cast<std::size_t>(targets.cols()));
  for (Index a = 0; a < targets.cols(); ++a) {
    OneStepError& e = out[static_cast<std::size_t>(a)];
    const Vec err = targets.col(a) - p.mean.col(a);
    e.rmse = std::sqrt(err.squaredNorm() / static_cast<double>(n));
    const double mean = targets.col(a).mean();
    e.targetStd = std::sqrt((targets.col(a).array() - mean).square().sum() / static_cast<double>(n));
    const Eigen::ArrayXd z = err.array() / p.std.col(a).array();
    e.meanStandardised = z.abs().mean();
    e.nlpd = (0.5 * z.square() + p.std.col(a).array().log() + 0.5 * std::log(2.0 * std::numbers::pi)).mean();
  }
  return out;
}

}  // namespace pilco
