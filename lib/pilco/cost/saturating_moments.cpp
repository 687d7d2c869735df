#include "pilco/cost/saturating_moments.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"

namespace pilco::detail {

void requireSymmetricPsd(const Mat& w, Index n, std::string_view what) {
  const std::string name(what);
  requireSize(w, n, n, name);
  requireFinite(w, name);
  if (n == 0) return;
  const double scale = std::max(1.0, w.cwiseAbs().maxCoeff());
  const double asym = (w - w.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-9 * scale) {
    std::ostringstream o;
    o << name << " is not symmetric (max |W - W'| = " << asym << ")";
    throw InvalidArgument(o.str());
  }
  const Eigen::SelfAdjointEigenSolver<Mat> eig(symmetricPart(w), Eigen::EigenvaluesOnly);
  const double lowest = eig.eigenvalues().minCoeff();
  if (lowest < -1e-8 * scale) {
    std::ostringstream o;
    o << name << " is not positive semi-definite (smallest eigenvalue " << lowest << ")";
    throw InvalidArgument(o.str());
  }
}

Mat psdFactor(const Mat& w) {
  const Index n = w.rows();
  if (n == 0) return Mat(0, 0);
  const Eigen::SelfAdjointEigenSolver<Mat> eig(symmetricPart(w));
  const Vec& values = eig.eigenvalues();  // ascending
  const double largest = std::max(values(n - 1), 0.0);
  Index kept = 0;
  while (kept < n && values(n - 1 - kept) > 1e-14 * largest) ++kept;
  Mat f(n, kept);
  for (Index k = 0; k < kept; ++k) {
    f.col(k) = eig.eigenvectors().col(n - 1 - k) * std::sqrt(values(n - 1 - k));
  }
  return f;
}

namespace {

// E[exp(-(x - z)' kW (x - z) / 2)] = det(B)^{-1/2} exp(-k y' B^{-1} y / 2) with
// B = I + k F's F and y = F'd, and A_k = kW (I + k sW)^{-1} = k F B^{-1} F' (symmetrised
// against rounding).
struct GaussianOverlap {
  double value;
  Mat a;
};

GaussianOverlap overlap(const Mat& factor, const Mat& fsf, const Vec& y, double k) {
  const Index r = factor.cols();
  const Mat b = Mat::Identity(r, r) + k * fsf;
  const Eigen::LLT<Mat> llt(b);  // b >= I, always positive definite
  double logDet = 0.0;
  for (Index i = 0; i < r; ++i) logDet += 2.0 * std::log(llt.matrixL()(i, i));
  const double value = std::exp(-0.5 * (logDet + k * y.dot(llt.solve(y))));
  const Mat a = k * (factor * llt.solve(factor.transpose()));
  return {value, symmetricPart(a)};
}

RowVec vecRow(const Mat& a) { return vec(a).transpose(); }

}  // namespace

CostMoments saturatingMoments(const Mat& factor, const Vec& z, const Vec& m, const Mat& s,
                              Derivatives derivs, bool crossCovariance) {
  const Index d = m.size();
  const Vec diff = m - z;
  const Vec y = factor.transpose() * diff;
  const Mat fsf = factor.transpose() * s * factor;

  const GaussianOverlap first = overlap(factor, fsf, y, 1.0);
  const GaussianOverlap second = overlap(factor, fsf, y, 2.0);  // (1 - c)^2 has weight 2W
  const double q = first.value;
  const double r2 = second.value;
  const Mat& a = first.a;
  const Mat& a2 = second.a;

  CostMoments c;
  c.L = 1.0 - q;
  c.S = r2 - q * q;
  if (c.S < 1e-12) c.S = 0.0;  // rounding noise of a difference of nearly equal numbers

  const Vec ad = a * diff;
  if (crossCovariance) c.C = q * ad;
  if (derivs == Derivatives::None) return c;

  const Vec a2d = a2 * diff;
  const Mat outer = ad * ad.transpose();     // A d d' A
  const Mat outer2 = a2d * a2d.transpose();  // A_2 d d' A_2
  c.dLdm = q * ad.transpose();
  c.dLds = vecRow(0.5 * q * (a - outer));
  c.dSdm = -r2 * a2d.transpose() + 2.0 * q * q * ad.transpose();
  c.dSds = vecRow(0.5 * r2 * (outer2 - a2) - q * q * (outer - a));
  if (!crossCovariance) return c;

  c.dCdm = q * (a - outer);
  c.dCds.resize(d, d * d);
  const Mat half = 0.5 * (outer - a);
  for (Index k = 0; k < d; ++k) {
    for (Index j = 0; j < d; ++j) {
      const Index col = vecIndex(j, k, d);
      for (Index i = 0; i < d; ++i) {
        c.dCds(i, col) = c.C(i) * half(j, k) - 0.5 * q * (a(i, j) * ad(k) + a(i, k) * ad(j));
      }
    }
  }
  return c;
}

}  // namespace pilco::detail
