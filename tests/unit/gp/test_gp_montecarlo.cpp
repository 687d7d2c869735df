// Moment matching of GP predictions against Monte-Carlo sampling: for x ~ N(m, s),
//   E[f(x)] = E_x[mu(x)],  cov(f(x)) = cov_x(mu(x)) + diag(E_x[sigma^2(x)]),
//   cov(x, f(x)) = cov_x(x, mu(x)),
// where mu and sigma^2 are the posterior mean and variance (the outputs are independent GPs).
// Moment matching computes these exactly, so the sample estimates must agree within their
// standard errors.
#include <catch2/catch.hpp>

#include "gp/gp_fixtures.hpp"
#include "pilco/gp/moment_matching.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

struct Samples {
  Mat x;   // N x D
  Mat mu;  // N x E posterior means
  Mat var; // N x E posterior variances (zero for the mean-only GP)
};

Samples sample(const GpPredictor& gp, const Vec& m, const Mat& s, Index N, Rng& rng) {
  const Index D = m.size();
  const Mat L = s.llt().matrixL();
  Samples out;
  out.x = (rng.normalMatrix(N, D) * L.transpose()).rowwise() + m.transpose();
  out.mu = gp.mean(out.x);
  out.var.setZero(N, gp.outputDim());
  for (Index a = 0; a < gp.outputDim(); ++a) {
    const auto& o = gp.outputs()[static_cast<std::size_t>(a)];
    if (o.invK.size() == 0) continue;
    Vec h(D + 1);
    h << o.logEll, o.logSf;
    const Mat k = seArdKernel(out.x, o.centres, h);
    out.var.col(a) = (std::exp(2.0 * o.logSf) - ((k * o.invK).array() * k.array()).rowwise().sum()).matrix();
  }
  return out;
}

void compareWithMonteCarlo(const GpPredictor& gp, const Vec& m, const Mat& s, Rng& rng) {
  const Index N = 200000;
  const Index D = m.size(), E = gp.outputDim();
  const GaussianMap g = gp.predict(m, s);
  const Samples smp = sample(gp, m, s, N, rng);
  const double n = static_cast<double>(N);

  const RowVec muMean = smp.mu.colwise().mean();
  const Mat centred = smp.mu.rowwise() - muMean;
  const Mat xc = smp.x.rowwise() - smp.x.colwise().mean();
  Mat covMC = centred.transpose() * centred / (n - 1.0);
  covMC.diagonal() += smp.var.colwise().mean().transpose();
  const Mat crossMC = xc.transpose() * centred / (n - 1.0);  // cov(x, f)

  for (Index a = 0; a < E; ++a) {
    // Mean: the standard error of the sample mean of f(x) = mu(x) + noise-free GP draw.
    const double sdMean = std::sqrt(covMC(a, a) / n);
    INFO("output " << a << " mean: moment matching " << g.M(a) << ", Monte Carlo " << muMean(a) << " +- " << sdMean);
    CHECK(std::abs(g.M(a) - muMean(a)) < 4.0 * sdMean);
    for (Index b = 0; b <= a; ++b) {
      // Standard error of a sample covariance ~ sqrt((var_a var_b + cov_ab^2) / N).
      const double se = std::sqrt((covMC(a, a) * covMC(b, b) + covMC(a, b) * covMC(a, b)) / n);
      INFO("cov(" << a << ", " << b << "): moment matching " << g.S(a, b) << ", Monte Carlo " << covMC(a, b) << " +- " << se);
      CHECK(std::abs(g.S(a, b) - covMC(a, b)) < 5.0 * se);
    }
    const Vec crossMM = s * g.C.col(a);
    for (Index i = 0; i < D; ++i) {
      const double se = std::sqrt((s(i, i) * covMC(a, a) + crossMC(i, a) * crossMC(i, a)) / n);
      INFO("cov(x" << i << ", f" << a << "): moment matching " << crossMM(i) << ", Monte Carlo " << crossMC(i, a) << " +- " << se);
      CHECK(std::abs(crossMM(i) - crossMC(i, a)) < 5.0 * se);
    }
  }
}

}  // namespace

TEST_CASE("GP at an uncertain input agrees with Monte-Carlo sampling", "[gp][montecarlo]") {
  Rng rng(77);
  const Vec m = rng.normalVector(3) * 0.3;
  const Mat s = rng.spdMatrix(3, 0.4);
  SECTION("full GP") {
    const GpPredictor gp(randomGpModel(rng, 25, 3, 2), GpKind::Full);
    compareWithMonteCarlo(gp, m, s, rng);
  }
  SECTION("FITC sparse GP") {
    const GpPredictor gp(randomGpModel(rng, 40, 3, 2, 10), GpKind::Sparse);
    compareWithMonteCarlo(gp, m, s, rng);
  }
  SECTION("mean-only GP") {
    const GpPredictor gp(randomGpModel(rng, 20, 3, 2), GpKind::MeanOnly);
    compareWithMonteCarlo(gp, m, s, rng);
  }
}
