#include "pilco/core/gradient_check.hpp"

#include <algorithm>
#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"

namespace pilco {

Mat finiteDifferenceJacobian(const std::function<Vec(const Vec&)>& f, const Vec& x, double h) {
  const Vec f0 = f(x);
  Mat jac(f0.size(), x.size());
  Vec xp = x;
  for (Index k = 0; k < x.size(); ++k) {
    xp(k) = x(k) + h;
    const Vec fp = f(xp);
    xp(k) = x(k) - h;
    const Vec fm = f(xp);
    xp(k) = x(k);
    jac.col(k) = (fp - fm) / (2.0 * h);
  }
  return jac;
}

Mat finiteDifferenceCovarianceJacobian(const std::function<Vec(const Mat&)>& f, const Mat& s,
                                       double h) {
  const Index d = s.rows();
  const Vec f0 = f(s);
  Mat jac(f0.size(), d * d);
  for (Index j = 0; j < d; ++j) {
    for (Index i = j; i < d; ++i) {
      Mat sp = s;
      Mat sm = s;
      sp(i, j) += h;
      sm(i, j) -= h;
      if (i != j) {
        sp(j, i) += h;
        sm(j, i) -= h;
      }
      Vec col = (f(sp) - f(sm)) / (2.0 * h);
      if (i != j) col *= 0.5;
      jac.col(vecIndex(i, j, d)) = col;
      jac.col(vecIndex(j, i, d)) = col;
    }
  }
  return jac;
}

double relativeDifference(const Mat& analytic, const Mat& numeric) {
  const double den = (analytic + numeric).norm();
  const double num = (analytic - numeric).norm();
  if (den == 0.0) return num == 0.0 ? 0.0 : INFINITY;
  return num / den;
}

double maxScaledError(const Mat& analytic, const Mat& numeric, double floor) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols()) return INFINITY;
  // Entries far below the block's largest are compared on the block's scale: central
  // differences carry an absolute rounding error proportional to the function's size.
  const double blockFloor = floor * std::max(1.0, analytic.cwiseAbs().maxCoeff());
  double worst = 0.0;
  for (Index j = 0; j < analytic.cols(); ++j) {
    for (Index i = 0; i < analytic.rows(); ++i) {
      const double a = analytic(i, j);
      const double n = numeric(i, j);
      const double scale = std::max({std::abs(a), std::abs(n), blockFloor});
      worst = std::max(worst, std::abs(a - n) / scale);
    }
  }
  return worst;
}

namespace {

Vec stack(const GaussianMap& g) {
  Vec out(g.M.size() + g.S.size() + g.C.size());
  out << g.M, vec(g.S), vec(g.C);
  return out;
}

void compare(std::vector<GradientCheckEntry>& out, const std::string& what, const Mat& m,
             const Mat& s, const Mat& c, const Mat& numeric, Index nM, Index nS, Index nC,
             double floor) {
  const Mat* blocks[3] = {&m, &s, &c};
  const char* names[3] = {"dM", "dS", "dC"};
  const Index offsets[3] = {0, nM, nM + nS};
  const Index sizes[3] = {nM, nS, nC};
  for (int b = 0; b < 3; ++b) {
    if (sizes[b] == 0 || numeric.cols() == 0) continue;  // no such output, or no such input
    const Mat& analytic = *blocks[b];
    const Mat num = numeric.middleRows(offsets[b], sizes[b]);
    GradientCheckEntry e{std::string(names[b]) + what, 0.0};
    if (analytic.rows() != num.rows() || analytic.cols() != num.cols()) {
      e.error = INFINITY;  // missing or misshapen block
    } else {
      e.error = maxScaledError(analytic, num, floor);
    }
    out.push_back(e);
  }
}

}  // namespace

std::vector<GradientCheckEntry> checkBlockGradients(const BlockFunction& f, const Vec& m,
                                                    const Mat& s, const Vec& p, double h,
                                                    double floor) {
  if (!(floor > 0.0)) throw InvalidArgument("gradient check: the floor must be positive");
  const GaussianMap g = f(m, s, p, true);
  const Index nM = g.M.size(), nS = g.S.size(), nC = g.C.size();
  std::vector<GradientCheckEntry> out;

  const Mat numM = finiteDifferenceJacobian(
      [&](const Vec& x) { return stack(f(x, s, p, false)); }, m, h);
  compare(out, "dm", g.dMdm, g.dSdm, g.dCdm, numM, nM, nS, nC, floor);

  const Mat numS = finiteDifferenceCovarianceJacobian(
      [&](const Mat& x) { return stack(f(m, x, p, false)); }, s, h);
  compare(out, "ds", g.dMds, g.dSds, g.dCds, numS, nM, nS, nC, floor);

  if (p.size() > 0) {
    const Mat numP = finiteDifferenceJacobian(
        [&](const Vec& x) { return stack(f(m, s, x, false)); }, p, h);
    compare(out, "dp", g.dMdp, g.dSdp, g.dCdp, numP, nM, nS, nC, floor);
  }
  return out;
}

}  // namespace pilco
