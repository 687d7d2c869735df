// One propagation step against Monte-Carlo sampling. With an affine policy and no angles the
// joint input of the GP is exactly Gaussian, and moment matching is exact: the next state's
// mean E[mu(x, u) + P x] and covariance cov(mu + P x) + diag(E[sigma^2]) must agree with the
// sample estimates within their standard errors.
#include <catch2/catch.hpp>

#include "gp/gp_fixtures.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/propagation/propagate.hpp"

using namespace pilco;
using namespace pilco::test;

TEST_CASE("one propagation step agrees with Monte-Carlo sampling", "[propagation][montecarlo]") {
  Rng rng(4242);
  StateLayout layout;
  layout.stateDim = 2;
  layout.policyInputs = {0, 1};
  layout.dynamicsInputs = {0, 1};
  layout.differenceTargets = {0};  // the first variable is learned as a difference
  GpModel model = randomGpModel(rng, 30, 3, 2);
  model.inputs.col(2) *= 2.0;  // control spread
  const GpPredictor gp(model, GpKind::Full);
  const LinearPolicy policy((Mat(1, 2) << 0.8, -0.5).finished(), Vec::Constant(1, 0.2));
  const Vec m = (Vec(2) << 0.2, -0.1).finished();
  const Mat s = (Mat(2, 2) << 0.3, 0.1, 0.1, 0.2).finished();

  const StepPrediction pred = propagate(m, s, layout, gp, policy);

  const Index N = 200000;
  const Mat L = s.llt().matrixL();
  const Mat x = (rng.normalMatrix(N, 2) * L.transpose()).rowwise() + m.transpose();
  Mat in(N, 3);
  in.leftCols(2) = x;
  in.col(2) = (x * policy.weights().transpose()).col(0).array() + policy.bias()(0);
  const Mat mu = gp.mean(in);
  Mat next = mu;
  next.col(0) += x.col(0);
  Vec meanVariance(2);
  for (Index a = 0; a < 2; ++a) {
    const auto& o = gp.outputs()[static_cast<std::size_t>(a)];
    Vec h(4);
    h << o.logEll, o.logSf;
    const Mat k = seArdKernel(in, o.centres, h);
    meanVariance(a) = (std::exp(2.0 * o.logSf) - ((k * o.invK).array() * k.array()).rowwise().sum()).mean();
  }
  const double n = static_cast<double>(N);
  const RowVec mean = next.colwise().mean();
  const Mat c = next.rowwise() - mean;
  Mat cov = c.transpose() * c / (n - 1.0);
  cov.diagonal() += meanVariance;

  for (Index a = 0; a < 2; ++a) {
    const double se = std::sqrt(cov(a, a) / n);
    INFO("mean " << a << ": propagate " << pred.M(a) << ", Monte Carlo " << mean(a) << " +- " << se);
    CHECK(std::abs(pred.M(a) - mean(a)) < 4.0 * se);
    for (Index b = 0; b < 2; ++b) {
      const double seCov = std::sqrt((cov(a, a) * cov(b, b) + cov(a, b) * cov(a, b)) / n);
      INFO("cov(" << a << ", " << b << "): propagate " << pred.S(a, b) << ", Monte Carlo " << cov(a, b) << " +- " << seCov);
      CHECK(std::abs(pred.S(a, b) - cov(a, b)) < 5.0 * seCov);
    }
  }
}
