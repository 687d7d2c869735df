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

/// Sample moments of y = f(x), x ~ N(m, s): mean, covariance, cov(x, y) and the standard error
/// of every entry, estimated from the spread of the per-sample terms.
struct SampleMoments {
  Vec mean, meanSe;
  Mat cov, covSe;
  Mat cross, crossSe;  ///< cov(x, y), D x E
};

SampleMoments sampleMoments(const std::function<Vec(const Vec&)>& f, const Vec& m, const Mat& s,
                            int n, std::uint64_t seed) {
  Rng rng(seed);
  const Mat chol = s.llt().matrixL();
  const Index D = m.size();
  Mat xs(D, n);
  for (int k = 0; k < n; ++k) xs.col(k) = m + chol * rng.normalVector(D);
  const Index E = f(m).size();
  Mat ys(E, n);
  for (int k = 0; k < n; ++k) ys.col(k) = f(xs.col(k));

  const double nn = n;
  SampleMoments r;
  r.mean = ys.rowwise().mean();
  const Mat dy = ys.colwise() - r.mean;
  const Mat dx = xs.colwise() - xs.rowwise().mean();
  r.meanSe = (dy.array().square().rowwise().sum() / (nn - 1) / nn).sqrt();
  r.cov = dy * dy.transpose() / (nn - 1);
  r.covSe.resize(E, E);
  for (Index a = 0; a < E; ++a)
    for (Index b = 0; b < E; ++b) {
      const Eigen::ArrayXd t = dy.row(a).array() * dy.row(b).array();
      r.covSe(a, b) = std::sqrt((t - t.mean()).square().sum() / (nn - 1) / nn);
    }
  r.cross = dx * dy.transpose() / (nn - 1);
  r.crossSe.resize(D, E);
  for (Index i = 0; i < D; ++i)
    for (Index a = 0; a < E; ++a) {
      const Eigen::ArrayXd t = dx.row(i).array() * dy.row(a).array();
      r.crossSe(i, a) = std::sqrt((t - t.mean()).square().sum() / (nn - 1) / nn);
    }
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
  Rng rng(77);
  const Index D = 3, E = 2;
  auto inner = randomRbf(rng, D, E, 10);
  const Vec maxU = (Vec(E) << 2.0, 1.0).finished();
  const SquashedPolicy policy(inner->clone(), maxU);
  const Vec m = 0.3 * rng.normalVector(D);
  const Mat s = rng.spdMatrix(D, 0.05);
  constexpr int kSamples = 200000;

  // The RBF network's moments are exact: mean, covariance and cov(x, v) = s C.
  {
    const GaussianMap g = inner->predict(m, s);
    const SampleMoments mc =
        sampleMoments([&](const Vec& x) { return inner->control(x); }, m, s, kSamples, 1);
    requireWithin(g.M, mc.mean, mc.meanSe, 4.0, "RBF mean");
    requireWithin(g.S, mc.cov, mc.covSe, 4.0, "RBF covariance");
    requireWithin(s * g.C, mc.cross, mc.crossSe, 4.0, "RBF cov(x, v)");
  }
  // The squashed moments treat [x; v] as jointly Gaussian; with a state spread small against
  // the length-scales the RBF output is close to Gaussian and the moments agree.
  {
    const GaussianMap g = policy.predict(m, s);
    const SampleMoments mc =
        sampleMoments([&](const Vec& x) { return policy.control(x); }, m, s, kSamples, 2);
    requireWithin(g.M, mc.mean, mc.meanSe, 4.0, "squashed mean");
    requireWithin(g.S, mc.cov, mc.covSe, 4.0, "squashed covariance");
    requireWithin(s * g.C, mc.cross, mc.crossSe, 4.0, "squashed cov(x, u)");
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
  CHECK_THROWS_AS(policy.predict(m, indefinite), InvalidArgument);
  Vec nanM = m;
  nanM(1) = std::nan("");
  CHECK_THROWS_AS(policy.predict(nanM, s), InvalidArgument);
  CHECK_THROWS_AS(policy.control(Vec::Zero(2)), InvalidArgument);
  CHECK_THROWS_AS(policy.control(nanM), InvalidArgument);
}
