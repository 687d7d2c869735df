#include "pilco/cost/distance_cost.hpp"

#include <cmath>
#include <sstream>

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

CostMoments DistanceCost::doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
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
