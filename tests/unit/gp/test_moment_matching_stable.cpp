// Moment matching at extreme length-scales: narrow basis functions (log length-scales down to
// -178) whose kernel terms, written as separate quadratic forms per centre, cancel at 1e40 and
// beyond. The moments are compared with a direct evaluation of the Gaussian integrals, one pair
// of centres at a time (product of two Gaussians, then its expectation), which has no such
// cancellation, and the derivatives with central differences.
#include <catch2/catch.hpp>

#include <cmath>

#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "pilco/gp/gp_model.hpp"
#include "pilco/gp/moment_matching.hpp"

using namespace pilco;

namespace {

struct DirectMoments {
  Vec M;
  Mat S;
  Mat C;  // s^{-1} cov(x, f), as GaussianMap::C
};

// log det of a symmetric positive definite matrix.
double logDet(const Mat& a) {
  const Eigen::LLT<Mat> llt(a);
  REQUIRE(llt.info() == Eigen::Success);
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

// The full GP's predictive moments at x ~ N(m, s), pair of centres by pair of centres:
//   E[k_a(x, x_p)] = sf_a^2 |I + Lambda_a^{-1} s|^{-1/2} exp(-zeta_p' (s + Lambda_a)^{-1} zeta_p / 2),
//   E[k_a(x, x_p) k_b(x, x_r)] = sf_a^2 sf_b^2 |I + Lambda_c^{-1} s|^{-1/2}
//       exp(-d' (Lambda_a + Lambda_b)^{-1} d / 2 - e' (s + Lambda_c)^{-1} e / 2),
// with d = x_p - x_r, Lambda_c = (Lambda_a^{-1} + Lambda_b^{-1})^{-1} and e the mean of the
// product Gaussian minus m: e = alpha o zeta_p + (1 - alpha) o zeta_r, alpha = Lambda_b / (Lambda_a + Lambda_b).
// The determinants are taken of I + Lambda^{-1/2} s Lambda^{-1/2} (symmetric, same determinant).
DirectMoments directMoments(const GpModel& model, const Vec& m, const Mat& s) {
  const Index n = model.inputs.rows(), D = model.inputDim(), E = model.outputDim();
  std::vector<Vec> beta(E);
  std::vector<Mat> invK(E);
  std::vector<Eigen::ArrayXd> lambda(E);
  for (Index a = 0; a < E; ++a) {
    const Vec h = model.hyp.col(a);
    Mat k = seArdKernel(model.inputs, model.inputs, h);
    k.diagonal().array() += std::exp(2.0 * h(D + 1));
    const Eigen::LLT<Mat> llt(k);
    beta[a] = llt.solve(model.targets.col(a));
    invK[a] = llt.solve(Mat::Identity(n, n));
    lambda[a] = (2.0 * h.head(D).array()).exp();
  }
  const auto logDetScaled = [&](const Eigen::ArrayXd& lam) {
    const Eigen::ArrayXd r = lam.rsqrt();
    Mat b = r.matrix().asDiagonal() * s * r.matrix().asDiagonal();
    b.diagonal().array() += 1.0;
    return logDet(b);
  };
  DirectMoments out;
  out.M.setZero(E);
  out.C.setZero(D, E);
  out.S.setZero(E, E);
  for (Index a = 0; a < E; ++a) {
    const double logSf2 = 2.0 * model.hyp(D, a);
    Mat sl = s;
    sl.diagonal() += lambda[a].matrix();
    const Eigen::LLT<Mat> llt(sl);
    const double logT = -0.5 * logDetScaled(lambda[a]);
    for (Index p = 0; p < n; ++p) {
      const Vec zeta = model.inputs.row(p).transpose() - m;
      const Vec solved = llt.solve(zeta);
      const double q = std::exp(logSf2 + logT - 0.5 * zeta.dot(solved));
      out.M(a) += beta[a](p) * q;
      out.C.col(a) += beta[a](p) * q * solved;
    }
  }
  for (Index a = 0; a < E; ++a) {
    for (Index b = 0; b <= a; ++b) {
      const Eigen::ArrayXd lsum = lambda[a] + lambda[b];
      const Eigen::ArrayXd lc = lambda[a] * lambda[b] / lsum;
      const Eigen::ArrayXd alpha = lambda[b] / lsum;
      Mat sc = s;
      sc.diagonal() += lc.matrix();
      const Eigen::LLT<Mat> llt(sc);
      const double c0 = 2.0 * model.hyp(D, a) + 2.0 * model.hyp(D, b) - 0.5 * logDetScaled(lc);
      double e = 0.0;
      for (Index p = 0; p < n; ++p) {
        const Vec zp = model.inputs.row(p).transpose() - m;
        for (Index r = 0; r < n; ++r) {
          const Vec zr = model.inputs.row(r).transpose() - m;
          const Vec d = zp - zr;
          const Vec mid = (alpha * zp.array() + (1.0 - alpha) * zr.array()).matrix();
          const double q = std::exp(c0 - 0.5 * (d.array().square() / lsum).sum() -
                                    0.5 * mid.dot(llt.solve(mid)));
          const double w = a == b ? beta[a](p) * beta[a](r) - invK[a](p, r) : beta[a](p) * beta[b](r);
          e += w * q;
        }
      }
      if (a == b) e += std::exp(2.0 * model.hyp(D, a));
      out.S(a, b) = out.S(b, a) = e - out.M(a) * out.M(b);
    }
  }
  return out;
}

// Three outputs over two inputs: output 0 narrow along input 0 (log length-scale logEll),
// output 1 smooth, output 2 narrow along input 1 (log length-scale logEll / 2).
GpModel narrowModel(double logEll) {
  Rng rng(77);
  const Index n = 7, D = 2, E = 3;
  GpModel model;
  model.inputs = 1.5 * rng.normalMatrix(n, D);
  model.targets = rng.normalMatrix(n, E);
  model.hyp.resize(D + 2, E);
  model.hyp.col(0) << logEll, std::log(0.9), std::log(1.3), std::log(0.1);
  model.hyp.col(1) << std::log(1.1), std::log(0.7), std::log(0.8), std::log(0.05);
  model.hyp.col(2) << std::log(1.4), 0.5 * logEll, std::log(1.1), std::log(0.2);
  return model;
}

const Vec kMean = (Vec(2) << 0.2, -0.1).finished();
const Mat kCov = (Mat(2, 2) << 0.8, 0.2, 0.2, 0.5).finished();

template <typename T>
double maxAbs(const Eigen::MatrixBase<T>& a) {
  return a.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("GP moments of narrow basis functions equal the direct Gaussian integrals",
          "[gp][stable]") {
  for (const double logEll : {0.0, -5.0, -20.0, -40.0, -90.0, -178.0}) {
    CAPTURE(logEll);
    const GpModel model = narrowModel(logEll);
    const GpPredictor gp(model, GpKind::Full);
    const GaussianMap g = gp.predict(kMean, kCov, Derivatives::Input);
    const DirectMoments direct = directMoments(model, kMean, kCov);
    // Entry by entry, relative to the entry (the narrow outputs' moments are 1e-18 and less),
    // and for a covariance to the products it is the difference of.
    for (Index a = 0; a < 3; ++a) {
      CAPTURE(a);
      CHECK(std::abs(g.M(a) - direct.M(a)) <= 1e-10 * std::abs(direct.M(a)));
      for (Index i = 0; i < 2; ++i) CHECK(std::abs(g.C(i, a) - direct.C(i, a)) <= 1e-9 * maxAbs(direct.C.col(a)));
      for (Index b = 0; b < 3; ++b) {
        CAPTURE(b);
        const double scale = std::abs(direct.S(a, b)) + std::abs(direct.M(a) * direct.M(b));
        CHECK(std::abs(g.S(a, b) - direct.S(a, b)) <= 1e-10 * scale);
      }
    }
    for (const Mat* x : {&g.dMdm, &g.dMds, &g.dSdm, &g.dSds, &g.dCdm, &g.dCds}) CHECK(x->allFinite());
  }
}

TEST_CASE("GP moments of narrow basis functions: derivatives match central differences",
          "[gp][stable]") {
  // The narrow outputs vary with m and s on the scale of s (they integrate a near-delta
  // against the input density), so central differences of step 1e-6 resolve them.
  for (const double logEll : {-20.0, -40.0, -90.0}) {
    CAPTURE(logEll);
    const GpPredictor gp(narrowModel(logEll), GpKind::Full);
    const BlockFunction block = [&](const Vec& m, const Mat& s, const Vec&, bool derivs) {
      return gp.predict(m, s, derivs ? Derivatives::Input : Derivatives::None);
    };
    for (const GradientCheckEntry& e : checkBlockGradients(block, kMean, kCov, Vec())) {
      CAPTURE(e.name);
      CHECK(e.error <= 1e-5);
    }
  }
}

namespace {

// Output 0 narrow along input 0, output 1 very wide along input 0 (log length-scale logWide:
// constant in that input to double precision beyond about 40), output 2 smooth. The pair
// (0, 1) takes the direct form of the exponent, which needs Lambda_0 + Lambda_1.
GpModel wideModel(double logWide) {
  GpModel model = narrowModel(-90.0);
  model.hyp(0, 1) = logWide;
  return model;
}

}  // namespace

TEST_CASE("GP moments of very wide basis functions equal those of a constant one",
          "[gp][stable]") {
  // Policy searches reach log length-scales of 400 and more (exp(2 * 422) overflows); such a
  // basis function does not vary along that input, exactly as one of log length-scale 40.
  for (const GpKind kind : {GpKind::Full, GpKind::MeanOnly}) {
    const GpPredictor reference(wideModel(40.0), kind);
    const GaussianMap r = reference.predict(kMean, kCov, Derivatives::Input);
    for (const double logWide : {345.0, 422.0, 800.0}) {
      CAPTURE(kind == GpKind::Full, logWide);
      const GpPredictor gp(wideModel(logWide), kind);
      const GaussianMap g = gp.predict(kMean, kCov, Derivatives::Input);
      CHECK(maxAbs(g.M - r.M) <= 1e-12 * maxAbs(r.M));
      CHECK(maxAbs(g.S - r.S) <= 1e-12 * (maxAbs(r.S) + maxAbs(r.M) * maxAbs(r.M)));
      CHECK(maxAbs(g.C - r.C) <= 1e-12 * maxAbs(r.C));
      const std::pair<const Mat*, const Mat*> derivatives[] = {
          {&g.dMdm, &r.dMdm}, {&g.dMds, &r.dMds}, {&g.dSdm, &r.dSdm},
          {&g.dSds, &r.dSds}, {&g.dCdm, &r.dCdm}, {&g.dCds, &r.dCds}};
      for (const auto& [x, y] : derivatives) {
        REQUIRE(x->allFinite());
        CHECK(maxAbs(*x - *y) <= 1e-9 * std::max(1.0, maxAbs(*y)));
      }
    }
  }
}
