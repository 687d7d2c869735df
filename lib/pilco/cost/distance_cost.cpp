#include "pilco/cost/distance_cost.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/cost/saturating_moments.hpp"
#include "pilco/moments/trig.hpp"

namespace pilco {
namespace {

RowVec vecRow(const Mat& a) { return vec(a).transpose(); }

// Gradients of a scalar with respect to the moments of the augmented state j.
struct AugmentedGradient {
  RowVec dm;  ///< 1 x D1
  RowVec ds;  ///< 1 x D1^2, symmetric form
};

}  // namespace

DistanceCost::DistanceCost(Vec target, std::vector<Index> angles, Mat Q, std::vector<double> widths,
                           double explore)
    : target_(std::move(target)),
      angles_(std::move(angles)),
      Q_(std::move(Q)),
      widths_(std::move(widths)),
      explore_(explore) {
  const Index d = target_.size();
  requireFinite(target_, "DistanceCost target");
  for (const Index a : angles_) {
    if (a < 0 || a >= d) {
      std::ostringstream o;
      o << "DistanceCost angle index " << a << " out of range for a " << d << "-dimensional state";
      throw InvalidArgument(o.str());
    }
  }
  const auto nAngles = static_cast<Index>(angles_.size());
  detail::requireSymmetricPsd(Q_, d + 2 * nAngles, "DistanceCost Q");
  if (widths_.empty()) throw InvalidArgument("DistanceCost needs at least one width");
  for (const double w : widths_) {
    if (!std::isfinite(w) || !(w > 0.0)) {
      throw InvalidArgument("DistanceCost widths must be positive and finite");
    }
  }
  if (!std::isfinite(explore_)) throw InvalidArgument("DistanceCost exploration must be finite");

  Q_ = symmetricPart(Q_);
  factor_ = detail::psdFactor(Q_);
  augmentedTarget_.resize(d + 2 * nAngles);
  augmentedTarget_.head(d) = target_;
  for (Index k = 0; k < nAngles; ++k) {
    const double t = target_(angles_[static_cast<std::size_t>(k)]);
    augmentedTarget_(d + 2 * k) = std::sin(t);
    augmentedTarget_(d + 2 * k + 1) = std::cos(t);
  }
}

Mat DistanceCost::cartPoleQ(double poleLength) {
  if (!std::isfinite(poleLength)) throw InvalidArgument("cartPoleQ: pole length must be finite");
  const double l = poleLength;
  Mat q = Mat::Zero(6, 6);  // j = (x, v, dtheta, theta, sin theta, cos theta)
  q(0, 0) = 1.0;
  q(0, 4) = l;
  q(4, 0) = l;
  q(4, 4) = l * l;
  q(5, 5) = l * l;
  return q;
}

Mat DistanceCost::pendulumQ(double length) {
  if (!std::isfinite(length)) throw InvalidArgument("pendulumQ: length must be finite");
  Mat q = Mat::Zero(4, 4);  // j = (dtheta, theta, sin theta, cos theta)
  q(2, 2) = length * length;
  q(3, 3) = length * length;
  return q;
}

namespace {

void requireLengths(double a, double b, const char* what) {
  if (!std::isfinite(a) || !std::isfinite(b)) {
    throw InvalidArgument(std::string(what) + ": lengths must be finite");
  }
}

// Q = C'C placed on the entries `at` of a dim x dim matrix: the squared norm of C times those
// entries of (j - j_target).
Mat gramOn(Index dim, const std::vector<Index>& at, const Mat& c) {
  const Mat g = c.transpose() * c;
  Mat q = Mat::Zero(dim, dim);
  for (std::size_t a = 0; a < at.size(); ++a) {
    for (std::size_t b = 0; b < at.size(); ++b) {
      q(at[a], at[b]) += g(static_cast<Index>(a), static_cast<Index>(b));
    }
  }
  return q;
}

// Positions in the 10-D unicycle state and in its 12-D image y = P x.
constexpr Index kUniXc = 5, kUniYc = 6, kUniRoll = 7, kUniYaw = 8, kUniPitch = 9;
constexpr Index kUniSum = 10, kUniDiff = 11;  // theta + psif, psif - theta
constexpr Index kUniState = 10, kUniMapped = 12;
// j = (y; sin/cos of roll; of the sum; of the difference; of pitch), in the order of the angles.
const std::vector<Index> kUniAngles = {kUniRoll, kUniSum, kUniDiff, kUniPitch};
constexpr Index kUniSinRoll = 12, kUniCosRoll = 13, kUniCosSum = 15, kUniCosDiff = 17,
                kUniSinPitch = 18;

}  // namespace

Mat DistanceCost::doublePendulumQ(double length1, double length2) {
  requireLengths(length1, length2, "doublePendulumQ");
  // j = (dtheta1, dtheta2, theta1, theta2, sin theta1, cos theta1, sin theta2, cos theta2);
  // rows of C: horizontal and vertical offsets of the outer tip (up to the sign of the first,
  // which the square does not see).
  const Mat c = (Mat(2, 4) << length1, 0.0, length2, 0.0, 0.0, length1, 0.0, length2).finished();
  return gramOn(8, {4, 5, 6, 7}, c);
}

Mat DistanceCost::cartDoublePendulumQ(double length1, double length2) {
  requireLengths(length1, length2, "cartDoublePendulumQ");
  // j = (x, v, dtheta1, dtheta2, theta1, theta2, sin theta1, cos theta1, sin theta2, cos theta2)
  const Mat c = (Mat(2, 5) << 1.0, -length1, 0.0, -length2, 0.0,  //
                 0.0, 0.0, length1, 0.0, length2)
                    .finished();
  return gramOn(10, {0, 6, 7, 8, 9}, c);
}

Mat DistanceCost::unicycleMap() {
  Mat p = Mat::Zero(kUniMapped, kUniState);
  p.topRows(kUniState).setIdentity();
  p(kUniSum, kUniRoll) = 1.0;
  p(kUniSum, kUniPitch) = 1.0;
  p(kUniDiff, kUniRoll) = -1.0;
  p(kUniDiff, kUniPitch) = 1.0;
  return p;
}

std::vector<Index> DistanceCost::unicycleAngles() { return kUniAngles; }

Mat DistanceCost::unicycleQ(double wheelRadius, double rodLength) {
  requireLengths(wheelRadius, rodLength, "unicycleQ");
  const double rw = wheelRadius;
  const double r = rodLength;
  const Index dim = kUniMapped + 2 * static_cast<Index>(kUniAngles.size());
  // Height of the rod top, (rw + r cos psif) cos theta, through the cosines of theta and
  // theta +- psif.
  Mat q = 8.0 * gramOn(dim, {kUniCosRoll, kUniCosSum, kUniCosDiff},
                       (Mat(1, 3) << rw, r / 2.0, r / 2.0).finished());
  // Horizontal offsets of the rod from the origin: pitch moves it along xc, roll along yc.
  q += 0.5 * gramOn(dim, {kUniXc, kUniSinPitch}, (Mat(1, 2) << 1.0, -r).finished());
  q += 0.5 * gramOn(dim, {kUniYc, kUniSinRoll}, (Mat(1, 2) << 1.0, -(r + rw)).finished());
  // Yaw: a full turn costs as much as a distance of 1/2.
  const double yaw = 1.0 / (4.0 * std::numbers::pi);
  q(kUniYaw, kUniYaw) = yaw * yaw;
  return q;
}

DistanceCost DistanceCost::unicycle(double wheelRadius, double rodLength, std::vector<double> widths,
                                    double explore) {
  return onLinearMap(unicycleMap(), Vec::Zero(kUniMapped), kUniAngles,
                     unicycleQ(wheelRadius, rodLength), std::move(widths), explore);
}

DistanceCost DistanceCost::onLinearMap(Mat inputMap, Vec target, std::vector<Index> angles, Mat Q,
                                       std::vector<double> widths, double explore) {
  DistanceCost cost(std::move(target), std::move(angles), std::move(Q), std::move(widths), explore);
  if (inputMap.rows() != cost.target_.size() || inputMap.cols() < 1) {
    std::ostringstream o;
    o << "DistanceCost input map must be " << cost.target_.size() << " x D with D >= 1, got "
      << inputMap.rows() << " x " << inputMap.cols();
    throw InvalidArgument(o.str());
  }
  requireFinite(inputMap, "DistanceCost input map");
  cost.map_ = std::move(inputMap);
  return cost;
}

CostMoments DistanceCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  if (map_.size() == 0) return distanceMoments(m, s, derivs);
  // y = P x: cov(y) = P s P' is singular when P has more rows than rank, which the trig and
  // saturating moments allow (they never invert it).
  const Mat sy = symmetricPart(map_ * s * map_.transpose());
  CostMoments out = distanceMoments(map_ * m, sy, derivs);
  if (derivs == Derivatives::None) return out;
  const Index dy = map_.rows();
  const auto back = [&](RowVec& dm, RowVec& ds) {
    dm = dm * map_;
    ds = vecRow(map_.transpose() * unvec(ds.transpose(), dy, dy) * map_);
  };
  back(out.dLdm, out.dLds);
  back(out.dSdm, out.dSds);
  return out;
}

CostMoments DistanceCost::distanceMoments(const Vec& m, const Mat& s, Derivatives derivs) const {
  const Index d0 = m.size();
  const Index nt = 2 * static_cast<Index>(angles_.size());
  const Index d1 = d0 + nt;
  const bool wantDerivs = derivs != Derivatives::None;

  // Moments of j = [x; trig(x)].
  Vec mj(d1);
  Mat sj(d1, d1);
  GaussianMap trig;
  mj.head(d0) = m;
  sj.topLeftCorner(d0, d0) = s;
  if (nt > 0) {
    trig = trigAugment(m, s, angles_, Vec(), derivs);
    mj.tail(nt) = trig.M;
    sj.topRightCorner(d0, nt) = s * trig.C;
    sj.bottomLeftCorner(nt, d0) = sj.topRightCorner(d0, nt).transpose();
    sj.bottomRightCorner(nt, nt) = trig.S;
  }

  // Average of the saturating costs over the widths, with gradients in terms of (E[j], cov(j)).
  CostMoments out;
  AugmentedGradient gradL{RowVec::Zero(wantDerivs ? d1 : 0), RowVec::Zero(wantDerivs ? d1 * d1 : 0)};
  AugmentedGradient gradS = gradL;
  for (const double w : widths_) {
    const CostMoments c =
        detail::saturatingMoments(factor_ / w, augmentedTarget_, mj, sj, derivs, false);
    out.L += c.L;
    out.S += c.S;
    if (wantDerivs) {
      gradL.dm += c.dLdm;
      gradL.ds += c.dLds;
      gradS.dm += c.dSdm;
      gradS.ds += c.dSds;
    }
    if (explore_ != 0.0 && c.S > 1e-12) {
      const double sd = std::sqrt(c.S);
      out.L += explore_ * sd;
      if (wantDerivs) {
        const double f = explore_ / (2.0 * sd);  // d(kappa sqrt(S)) = kappa dS / (2 sqrt(S))
        gradL.dm += f * c.dSdm;
        gradL.ds += f * c.dSds;
      }
    }
  }
  const double n = static_cast<double>(widths_.size());
  out.L /= n;
  out.S /= n;
  if (!wantDerivs) return out;

  // Chain rule from the moments of j back to (m, s); see the header.
  const auto toState = [&](const AugmentedGradient& g, RowVec& dm, RowVec& ds) {
    if (nt == 0) {
      dm = g.dm / n;
      ds = g.ds / n;
      return;
    }
    const Mat gm = unvec(g.ds.transpose(), d1, d1);
    const Mat gkk = gm.bottomRightCorner(nt, nt);
    const Mat gik = gm.topRightCorner(d0, nt);
    const RowVec gkkRow = vecRow(gkk);
    const RowVec sgikRow = 2.0 * vecRow(s * gik);
    const RowVec gk = g.dm.tail(nt);
    dm = g.dm.head(d0) + gk * trig.dMdm + gkkRow * trig.dSdm + sgikRow * trig.dCdm;
    ds = vecRow(gm.topLeftCorner(d0, d0)) + gk * trig.dMds + gkkRow * trig.dSds +
         sgikRow * trig.dCds + 2.0 * vecRow(symmetricPart(gik * trig.C.transpose()));
    dm /= n;
    ds /= n;
  };
  toState(gradL, out.dLdm, out.dLds);
  toState(gradS, out.dSdm, out.dSds);
  return out;
}

}  // namespace pilco
