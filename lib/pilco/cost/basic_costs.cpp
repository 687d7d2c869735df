#include "pilco/cost/basic_costs.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/cost/saturating_moments.hpp"

namespace pilco {
namespace {

RowVec vecRow(const Mat& a) { return vec(a).transpose(); }

double normalCdf(double u) { return 0.5 * std::erfc(-u / std::numbers::sqrt2); }

double normalPdf(double u) {
  return std::exp(-0.5 * u * u) * (0.5 * std::numbers::inv_sqrtpi * std::numbers::sqrt2);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// SaturatingCost

SaturatingCost::SaturatingCost(Mat W, Vec z) : W_(std::move(W)), z_(std::move(z)) {
  requireFinite(z_, "SaturatingCost target z");
  detail::requireSymmetricPsd(W_, z_.size(), "SaturatingCost weight W");
  W_ = symmetricPart(W_);
  factor_ = detail::psdFactor(W_);
}

CostMoments SaturatingCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  return detail::saturatingMoments(factor_, z_, m, s, derivs, true);
}

// ---------------------------------------------------------------------------------------------
// QuadraticCost

QuadraticCost::QuadraticCost(Mat W, Vec z) : z_(std::move(z)) {
  requireFinite(z_, "QuadraticCost target z");
  requireSize(W, z_.size(), z_.size(), "QuadraticCost weight W");
  requireFinite(W, "QuadraticCost weight W");
  V_ = symmetricPart(W);
}

CostMoments QuadraticCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  const Index d = m.size();
  const Vec diff = m - z_;
  const Vec vd = V_ * diff;
  const Mat vs = V_ * s;
  const Vec vsvd = vs * vd;  // V s V d

  CostMoments c;
  c.L = (V_.array() * s.array()).sum() + diff.dot(vd);
  // tr(V s V s) = sum_ij (Vs)_ij (Vs)_ji
  c.S = 2.0 * (vs.array() * vs.transpose().array()).sum() + 4.0 * vd.dot(s * vd);
  c.C = 2.0 * vd;
  if (derivs == Derivatives::None) return c;

  c.dLdm = 2.0 * vd.transpose();
  c.dLds = vecRow(V_);
  c.dSdm = 8.0 * vsvd.transpose();
  c.dSds = vecRow(4.0 * symmetricPart(vs * V_) + 4.0 * vd * vd.transpose());
  c.dCdm = 2.0 * V_;
  c.dCds = Mat::Zero(d, d * d);
  return c;
}

// ---------------------------------------------------------------------------------------------
// HingeCost

HingeCost::HingeCost(double slope, double lower, double upper) : a_(slope), b1_(lower), b2_(upper) {
  if (!std::isfinite(a_)) throw InvalidArgument("HingeCost slope must be finite");
  if (std::isnan(b1_) || std::isnan(b2_) || b1_ == std::numeric_limits<double>::infinity() ||
      b2_ == -std::numeric_limits<double>::infinity()) {
    throw InvalidArgument("HingeCost corners must satisfy -Inf <= lower, upper <= Inf (no NaN)");
  }
  if (!(b1_ <= b2_)) {
    std::ostringstream o;
    o << "HingeCost corners must satisfy lower <= upper, got " << b1_ << " > " << b2_;
    throw InvalidArgument(o.str());
  }
}

namespace {

// Moments of one hinge h = max(0, t) with t = x - b ~ N(t0, s) (the lower hinge is the same
// with t = b - x), and the derivatives with respect to t0 and s.
struct HingeMoments {
  double mean = 0, second = 0;        // E[h], E[h^2]
  double dMean = 0, dMeanS = 0;       // dE[h]/dt0, dE[h]/ds
  double dSecond = 0, dSecondS = 0;   // dE[h^2]/dt0, dE[h^2]/ds
  double dMeanSt = 0;                 // d^2 E[h] / dt0 ds
};

HingeMoments hinge(double t0, double s) {
  HingeMoments h;
  if (s == 0.0) {
    // A point mass: the limits of the Gaussian expressions away from the corner.
    const double on = t0 > 0.0 ? 1.0 : 0.0;
    h.mean = on * t0;
    h.second = on * t0 * t0;
    h.dMean = on;
    h.dSecond = 2.0 * h.mean;
    h.dSecondS = on;
    return h;
  }
  const double sigma = std::sqrt(s);
  const double u = t0 / sigma;
  const double cdf = normalCdf(u);
  const double pdf = normalPdf(u);
  h.mean = t0 * cdf + sigma * pdf;
  h.second = (t0 * t0 + s) * cdf + t0 * sigma * pdf;
  h.dMean = cdf;
  h.dMeanS = pdf / (2.0 * sigma);
  h.dSecond = 2.0 * h.mean;
  h.dSecondS = cdf;
  h.dMeanSt = -pdf * u / (2.0 * s);
  return h;
}

}  // namespace

CostMoments HingeCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  const double x = m(0);
  const double v = s(0, 0);
  // Upper hinge in t = x - b2; lower hinge in t = b1 - x, whose m-derivatives change sign.
  HingeMoments up, lo;
  if (std::isfinite(b2_)) up = hinge(x - b2_, v);
  if (std::isfinite(b1_)) lo = hinge(b1_ - x, v);

  const double a = a_;
  CostMoments c;
  c.L = a * (up.mean + lo.mean);
  const double dLdm = a * (up.dMean - lo.dMean);
  const double dLds = a * (up.dMeanS + lo.dMeanS);
  c.S = std::max(0.0, a * a * (up.second + lo.second) - c.L * c.L);
  c.C = Vec::Constant(1, dLdm);
  if (derivs == Derivatives::None) return c;

  c.dLdm = RowVec::Constant(1, dLdm);
  c.dLds = RowVec::Constant(1, dLds);
  c.dSdm = RowVec::Constant(1, a * a * (up.dSecond - lo.dSecond) - 2.0 * c.L * dLdm);
  c.dSds = RowVec::Constant(1, a * a * (up.dSecondS + lo.dSecondS) - 2.0 * c.L * dLds);
  c.dCdm = Mat::Constant(1, 1, 2.0 * dLds);
  c.dCds = Mat::Constant(1, 1, a * (up.dMeanSt - lo.dMeanSt));
  return c;
}

Eigen::RowVector2d HingeCost::dLdb(double m, double s) const {
  if (!std::isfinite(m)) throw InvalidArgument("HingeCost::dLdb: mean must be finite");
  if (!std::isfinite(s) || s < 0.0) {
    throw InvalidArgument("HingeCost::dLdb: variance must be finite and non-negative");
  }
  Eigen::RowVector2d d = Eigen::RowVector2d::Zero();
  // dE[max(0, b1 - x)]/db1 = P(x < b1), dE[max(0, x - b2)]/db2 = -P(x > b2).
  if (std::isfinite(b1_)) d(0) = a_ * hinge(b1_ - m, s).dMean;
  if (std::isfinite(b2_)) d(1) = -a_ * hinge(m - b2_, s).dMean;
  return d;
}

// ---------------------------------------------------------------------------------------------
// LinearCost

LinearCost::LinearCost(Vec a, Vec b) : a_(std::move(a)), b_(std::move(b)) {
  requireFinite(a_, "LinearCost slope a");
  requireFinite(b_, "LinearCost offset b");
  requireVectorSize(b_, a_.size(), "LinearCost offset b");
}

CostMoments LinearCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  const Index d = m.size();
  CostMoments c;
  c.L = a_.dot(m - b_);
  c.S = a_.dot(s * a_);
  c.C = a_;
  if (derivs == Derivatives::None) return c;

  c.dLdm = a_.transpose();
  c.dLds = RowVec::Zero(d * d);
  c.dSdm = RowVec::Zero(d);
  c.dSds = vecRow(a_ * a_.transpose());
  c.dCdm = Mat::Zero(d, d);
  c.dCds = Mat::Zero(d, d * d);
  return c;
}

}  // namespace pilco
