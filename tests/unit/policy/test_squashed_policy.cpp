// conCat: a policy followed by the saturation maxU (9 sin v + sin 3v) / 8.
#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/moments/saturation.hpp"
#include "policy/policy_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

std::unique_ptr<Policy> squashedFromReference(const YAML::Node& policy, bool rbf) {
  auto inner = rbf ? rbfFromReference(policy) : linearFromReference(policy);
  return std::make_unique<SquashedPolicy>(std::move(inner), vector(policy["maxU"]));
}

/// n draws of x ~ N(m, s) (s positive definite) as the columns of a matrix.
Mat drawGaussian(Rng& rng, const Vec& m, const Mat& s, int n) {
  const Mat chol = s.llt().matrixL();
  Mat xs(m.size(), n);
  for (int k = 0; k < n; ++k) xs.col(k) = m + chol * rng.normalVector(m.size());
  return xs;
}

/// Sample moments of paired draws (x_k, y_k): mean and covariance of y, cov(x, y), and the
/// standard error of every entry, estimated from the spread of the per-sample terms.
struct SampleMoments {
  Vec mean, meanSe;
  Mat cov, covSe;
  Mat cross, crossSe;  ///< cov(x, y), D x E
};

SampleMoments sampleMoments(const Mat& xs, const Mat& ys) {
  const double nn = static_cast<double>(xs.cols());
  SampleMoments r;
  r.mean = ys.rowwise().mean();
  const Mat dy = ys.colwise() - r.mean;
  const Mat dx = xs.colwise() - xs.rowwise().mean();
  r.meanSe = (dy.array().square().rowwise().sum() / (nn - 1) / nn).sqrt();
  const auto productMoments = [&](const Mat& a, const Mat& b, Mat& value, Mat& se) {
    value = a * b.transpose() / (nn - 1);
    se.resize(a.rows(), b.rows());
    for (Index i = 0; i < a.rows(); ++i)
      for (Index j = 0; j < b.rows(); ++j) {
        const Eigen::ArrayXd t = a.row(i).array() * b.row(j).array();
        se(i, j) = std::sqrt((t - t.mean()).square().sum() / (nn - 1) / nn);
      }
  };
  productMoments(dy, dy, r.cov, r.covSe);
  productMoments(dx, dy, r.cross, r.crossSe);
  return r;
}

void requireWithin(const Mat& predicted, const Mat& sampled, const Mat& se, double k,
                   const std::string& what) {
  for (Index j = 0; j < predicted.cols(); ++j)
    for (Index i = 0; i < predicted.rows(); ++i) {
      INFO(what << "(" << i << ", " << j << "): predicted " << predicted(i, j) << ", sampled "
                << sampled(i, j) << " +- " << se(i, j));
      CHECK(std::abs(predicted(i, j) - sampled(i, j)) <= k * se(i, j));
    }
}

}  // namespace

TEST_CASE("squashed linear policy matches conCat(conlin, gSat)", "[policy][squashed][reference]") {
  const auto cases = referenceCases("control_conCat_conlin_gSat.json");
  REQUIRE(cases.size() == 3);
  for (const auto& c : cases) {
    INFO(c["name"].as<std::string>());
    const auto policy = squashedFromReference(c["inputs"]["policy"], false);
    requirePolicyMatchesReference(*policy, c);
  }
}

TEST_CASE("squashed RBF policy matches conCat(congp, gSat)", "[policy][squashed][reference]") {
  const auto cases = referenceCases("control_conCat_congp_gSat.json");
  REQUIRE(cases.size() == 3);
  for (const auto& c : cases) {
    INFO(c["name"].as<std::string>());
    const auto policy = squashedFromReference(c["inputs"]["policy"], true);
    requirePolicyMatchesReference(*policy, c);
  }
}

TEST_CASE("squashed policy derivatives match finite differences", "[policy][squashed][fd]") {
  for (const auto& [D, E] : {std::pair<Index, Index>{1, 1}, {3, 2}, {4, 3}}) {
    Rng rng(400 + static_cast<std::uint64_t>(D));
    const Vec maxU = Vec::LinSpaced(E, 1.0, 3.0);
    const Vec m = 0.5 * rng.normalVector(D);
    const Mat s = rng.spdMatrix(D, 0.2);
    {
      INFO("linear D=" << D << " E=" << E);
      const SquashedPolicy policy(randomLinear(rng, D, E), maxU);
      requirePolicyGradients(policy, m, s);
    }
    {
      INFO("RBF D=" << D << " E=" << E);
      const SquashedPolicy policy(randomRbf(rng, D, E, 2 * D + 3), maxU);
      requirePolicyGradients(policy, m, s);
    }
  }
}

TEST_CASE("squashed policy control is the saturated inner control", "[policy][squashed]") {
  Rng rng(31);
  const Vec maxU = (Vec(2) << 2.0, 0.5).finished();
  const SquashedPolicy linear(randomLinear(rng, 3, 2), maxU);
  const SquashedPolicy rbf(randomRbf(rng, 3, 2, 7), maxU);
  for (int k = 0; k < 5; ++k) {
    const Vec x = rng.normalVector(3);
    // The linear policy is deterministic at a known state: u = sat(w x + b).
    requireClose(linear.control(x), saturatePoint(linear.inner().control(x), maxU), 1e-13, 1e-15,
                 "linear control");
    // The RBF policy keeps its 1e-6 variance at a known state, so its control is
    // E[sat(v)], v ~ N(mu, 1e-6): maxU (9 e^{-1e-6/2} sin mu + e^{-9e-6/2} sin 3 mu) / 8.
    const Vec mu = rbf.inner().control(x);
    Vec expected(2);
    for (Index a = 0; a < 2; ++a) {
      expected(a) = maxU(a) *
                    (9.0 * std::exp(-0.5e-6) * std::sin(mu(a)) +
                     std::exp(-4.5e-6) * std::sin(3.0 * mu(a))) / 8.0;
    }
    requireClose(rbf.control(x), expected, 1e-12, 1e-14, "RBF control");
    CHECK((rbf.control(x).array().abs() <= maxU.array()).all());
  }
}

TEST_CASE("squashed RBF policy moments agree with Monte Carlo", "[policy][squashed][montecarlo]") {
  constexpr int kSamples = 100000;
  constexpr double kSe = 4.0;
  const Index D = 3, E = 2, n = 10;
  Rng rng(77);
  // A smooth RBF network: long length-scales and targets from a linear function of the
  // centres, so that its output is close to Gaussian at a narrow state distribution.
  Mat hyp(D + 2, E);
  hyp.topRows(D) = (Mat::Constant(D, E, std::log(2.5)) + 0.2 * rng.normalMatrix(D, E));
  hyp.bottomRows(2).setZero();
  const Mat centres = rng.normalMatrix(n, D);
  const Mat targets = 0.25 * centres * rng.normalMatrix(D, E);
  const RbfPolicy inner(centres, targets, hyp);
  const Vec maxU = (Vec(E) << 2.0, 1.0).finished();
  const SquashedPolicy policy(inner.clone(), maxU);
  const Vec m = 0.3 * rng.normalVector(D);

  SECTION("at a narrow state distribution, control(x) of the RBF and the squashed policy") {
    // The RBF network's moments are exact. The squashed moments treat [x; v] as jointly
    // Gaussian, which is accurate when the state spread is small against the length-scales.
    const Mat s = rng.spdMatrix(D, 0.005);
    const Mat xs = drawGaussian(rng, m, s, kSamples);
    Mat vs(E, kSamples), us(E, kSamples);
    for (int k = 0; k < kSamples; ++k) {
      vs.col(k) = inner.control(xs.col(k));
      us.col(k) = policy.control(xs.col(k));
    }
    const GaussianMap gv = inner.predict(m, s);
    const SampleMoments mv = sampleMoments(xs, vs);
    requireWithin(gv.M, mv.mean, mv.meanSe, kSe, "RBF mean");
    requireWithin(gv.S, mv.cov, mv.covSe, kSe, "RBF covariance");
    requireWithin(s * gv.C, mv.cross, mv.crossSe, kSe, "RBF cov(x, v)");

    const GaussianMap gu = policy.predict(m, s);
    const SampleMoments mu = sampleMoments(xs, us);
    requireWithin(gu.M, mu.mean, mu.meanSe, kSe, "squashed mean");
    requireWithin(gu.S, mu.cov, mu.covSe, kSe, "squashed covariance");
    requireWithin(s * gu.C, mu.cross, mu.crossSe, kSe, "squashed cov(x, u)");
  }

  SECTION("at a wide state distribution, the saturation of the joint Gaussian [x; v]") {
    // Far into the nonlinear range the squashed moments are exact for the Gaussian
    // [x; v] ~ N([m; M], [[s, s C], [C' s, S]]) built from the RBF moments.
    const Mat s = rng.spdMatrix(D, 0.5);
    const GaussianMap gv = inner.predict(m, s);
    Vec mj(D + E);
    mj << m, gv.M;
    Mat sj(D + E, D + E);
    sj << s, s * gv.C, (s * gv.C).transpose(), gv.S;
    const Mat zs = drawGaussian(rng, mj, sj, kSamples);
    Mat us(E, kSamples);
    for (int k = 0; k < kSamples; ++k) us.col(k) = saturatePoint(zs.col(k).tail(E), maxU);
    const GaussianMap gu = policy.predict(m, s);
    const SampleMoments mu = sampleMoments(zs.topRows(D), us);
    REQUIRE(gv.S.diagonal().minCoeff() > 0.05);  // the saturation is far from linear here
    requireWithin(gu.M, mu.mean, mu.meanSe, kSe, "squashed mean");
    requireWithin(gu.S, mu.cov, mu.covSe, kSe, "squashed covariance");
    requireWithin(s * gu.C, mu.cross, mu.crossSe, kSe, "squashed cov(x, u)");
  }
}

TEST_CASE("squashed policy copies are independent", "[policy][squashed]") {
  Rng rng(9);
  SquashedPolicy a(randomRbf(rng, 2, 1, 4), Vec::Constant(1, 3.0));
  const SquashedPolicy b(a);
  const auto c = a.clone();
  const Vec p0 = a.params();
  a.setParams(p0 * 1.5);
  CHECK(b.params() == p0);
  CHECK(c->params() == p0);
  CHECK(a.params() == p0 * 1.5);
  CHECK(a.numParams() == a.inner().numParams());
  CHECK(a.outputDim() == 1);
  CHECK(a.inputDim() == 2);
}

TEST_CASE("squashed policy rejects invalid arguments", "[policy][squashed][invalid]") {
  Rng rng(12);
  CHECK_THROWS_AS(SquashedPolicy(nullptr, Vec::Ones(1)), InvalidArgument);
  CHECK_THROWS_AS(SquashedPolicy(randomLinear(rng, 3, 2), Vec::Ones(3)), InvalidArgument);
  CHECK_THROWS_AS(SquashedPolicy(randomLinear(rng, 3, 2), Vec::Constant(2, std::nan(""))),
                  InvalidArgument);
  const SquashedPolicy policy(randomRbf(rng, 3, 2, 5), Vec::Ones(2));
  const Vec m = Vec::Zero(3);
  const Mat s = 0.1 * Mat::Identity(3, 3);
  CHECK_THROWS_AS(policy.predict(Vec::Zero(5), Mat::Identity(5, 5)), InvalidArgument);
  CHECK_THROWS_AS(policy.predict(m, Mat::Identity(2, 2), Derivatives::All), InvalidArgument);
  Mat asym = s;
  asym(0, 1) = 0.2;
  CHECK_THROWS_AS(policy.predict(m, asym, Derivatives::All), InvalidArgument);
  Mat indefinite = s;
  indefinite(0, 0) = -0.1;
  CHECK_THROWS_AS(policy.predict(m, indefinite), NumericalError);  // lost definiteness
  Vec nanM = m;
  nanM(1) = std::nan("");
  CHECK_THROWS_AS(policy.predict(nanM, s), InvalidArgument);
  CHECK_THROWS_AS(policy.control(Vec::Zero(2)), InvalidArgument);
  CHECK_THROWS_AS(policy.control(nanM), InvalidArgument);
}
