#include <cmath>
#include <cstring>
#include <memory>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/policy/policy.hpp"

namespace pilco {
namespace {

// The fixed hyper-parameters of the RBF policy (log signal std, log noise std).
constexpr double kLogSignalStd = 0.0;
const double kLogNoiseStd = std::log(0.01);

bool sameValues(const Mat& a, const Mat& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

/// The mean-only GP predictor of the last model seen on this thread, with the values it was
/// built from: consecutive predictions with unchanged parameters (the time steps of one
/// rollout or policy evaluation) reuse its factorisation; any change of values rebuilds it.
/// Per thread, so concurrent predictions on a shared const policy never share state.
const GpPredictor& cachedPredictor(const GpModel& model) {
  struct Cache {
    Mat hyp, inputs, targets;
    std::unique_ptr<GpPredictor> predictor;
  };
  thread_local Cache cache;
  if (cache.predictor && sameValues(cache.hyp, model.hyp) &&
      sameValues(cache.inputs, model.inputs) && sameValues(cache.targets, model.targets)) {
    return *cache.predictor;
  }
  cache.predictor.reset();  // invalid until complete (construction may throw)
  auto predictor = std::make_unique<GpPredictor>(model, GpKind::MeanOnly);
  cache.hyp = model.hyp;
  cache.inputs = model.inputs;
  cache.targets = model.targets;
  cache.predictor = std::move(predictor);
  return *cache.predictor;
}

}  // namespace

RbfPolicy::RbfPolicy(Mat centres, Mat targets, Mat hyp)
    : centres_(std::move(centres)), targets_(std::move(targets)), hyp_(std::move(hyp)) {
  if (centres_.rows() == 0 || centres_.cols() == 0 || targets_.cols() == 0) {
    throw InvalidArgument("RBF policy: needs at least one centre, one input and one output");
  }
  requireSize(targets_, centres_.rows(), targets_.cols(),
              "RBF policy: targets (one row per centre)");
  requireSize(hyp_, centres_.cols() + 2, targets_.cols(), "RBF policy: hyp ((D + 2) x E)");
  requireFinite(centres_, "RBF policy: centres");
  requireFinite(targets_, "RBF policy: targets");
  requireFinite(hyp_, "RBF policy: hyp");
}

Vec RbfPolicy::params() const {
  Vec p(numParams());
  p << vec(hyp_), vec(centres_), vec(targets_);
  return p;
}

std::vector<Index> RbfPolicy::logLengthScaleIndices() const {
  // params() starts with vec(hyp): rows 0..D-1 of each output's column are its log length-scales.
  const Index D = centres_.cols(), rows = hyp_.rows();
  std::vector<Index> out;
  for (Index a = 0; a < hyp_.cols(); ++a)
    for (Index r = 0; r < D; ++r) out.push_back(vecIndex(r, a, rows));
  return out;
}

void RbfPolicy::setParams(const Vec& p) {
  requireVectorSize(p, numParams(), "RBF policy: parameters");
  requireFinite(p, "RBF policy: parameters");
  const Index nh = hyp_.size(), nc = centres_.size(), nt = targets_.size();
  hyp_ = unvec(p.head(nh), hyp_.rows(), hyp_.cols());
  centres_ = unvec(p.segment(nh, nc), centres_.rows(), centres_.cols());
  targets_ = unvec(p.tail(nt), targets_.rows(), targets_.cols());
}

GpModel RbfPolicy::model() const {
  GpModel gp;
  gp.hyp = hyp_;
  const Index D = centres_.cols();
  gp.hyp.row(D).setConstant(kLogSignalStd);
  gp.hyp.row(D + 1).setConstant(kLogNoiseStd);
  gp.inputs = centres_;
  gp.targets = targets_;
  return gp;
}

Policy::PointControl RbfPolicy::doPointControl(const Vec& x) const {
  PointControl u;
  u.mean = cachedPredictor(model()).mean(x.transpose()).row(0).transpose();
  u.variance = Vec::Constant(targets_.cols(), kMeanOnlyVariance);
  return u;
}

GaussianMap RbfPolicy::doPredict(const Vec& m, const Mat& s, Derivatives derivs) const {
  if (derivs != Derivatives::All) {
    return cachedPredictor(model()).predict(m, s, derivs);
  }
  GaussianMap g = meanGpPredictWithParameterDerivatives(model(), m, s);
  // The signal and noise hyper-parameters are fixed: no derivative flows to them.
  const Index D = centres_.cols(), rows = hyp_.rows();
  for (Index a = 0; a < hyp_.cols(); ++a) {
    for (Index r : {D, D + 1}) {
      const Index col = vecIndex(r, a, rows);
      g.dMdp.col(col).setZero();
      g.dSdp.col(col).setZero();
      g.dCdp.col(col).setZero();
    }
  }
  return g;
}

GaussianMap RbfPolicy::doPredictWithPullback(const Vec& m, const Mat& s, ParameterPullback& pullback) const {
  pullback = [this, m, s](const Vec& w) {
    const Index D = centres_.cols(), E = targets_.cols();
    const Vec wM = w.head(E);
    const Mat wS = unvec(w.segment(E, E * E), E, E);
    const Mat wC = unvec(w.tail(D * E), D, E);
    Vec g = meanGpParameterGradient(model(), m, s, wM, wS, wC);
    const Index rows = hyp_.rows();
    for (Index a = 0; a < E; ++a) {
      g(vecIndex(D, a, rows)) = 0.0;  // the fixed signal and noise hyper-parameters
      g(vecIndex(D + 1, a, rows)) = 0.0;
    }
    return g;
  };
  return cachedPredictor(model()).predict(m, s, Derivatives::Input);
}

}  // namespace pilco
