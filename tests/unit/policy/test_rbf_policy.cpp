// congp: the RBF policy, the mean of a GP with pseudo training set and fixed signal / noise.
#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "policy/policy_testing.hpp"

using namespace pilco;
using namespace pilco::test;

TEST_CASE("RBF policy matches congp", "[policy][rbf][reference]") {
  const auto cases = referenceCases("control_congp.json");
  REQUIRE(cases.size() == 3);
  for (const auto& c : cases) {
    INFO(c["name"].as<std::string>());
    const auto policy = rbfFromReference(c["inputs"]["policy"]);
    requirePolicyMatchesReference(*policy, c);
  }
}

TEST_CASE("RBF policy derivatives match finite differences", "[policy][rbf][fd]") {
  struct Shape {
    Index D, E, n;
  };
  for (const Shape sh : {Shape{1, 1, 4}, Shape{3, 2, 8}, Shape{5, 1, 12}}) {
    Rng rng(300 + static_cast<std::uint64_t>(sh.D));
    const auto policy = randomRbf(rng, sh.D, sh.E, sh.n);
    const Vec m = 0.5 * rng.normalVector(sh.D);
    const Mat s = rng.spdMatrix(sh.D, 0.3);
    INFO("D=" << sh.D << " E=" << sh.E << " n=" << sh.n);
    requirePolicyGradients(*policy, m, s);
  }
}

TEST_CASE("RBF policy fixes the signal and noise hyper-parameters", "[policy][rbf]") {
  Rng rng(17);
  const auto policy = randomRbf(rng, 3, 2, 6);
  const Vec m = 0.3 * rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.3);
  const GaussianMap g = policy->predict(m, s, Derivatives::All);

  const GpModel model = policy->model();
  CHECK(model.hyp.topRows(3) == policy->hyp().topRows(3));
  CHECK((model.hyp.row(3).array() == 0.0).all());
  CHECK((model.hyp.row(4).array() == std::log(0.01)).all());

  // Other values in the fixed rows change nothing, and their derivative columns are zero.
  auto other = policy->clone();
  Vec p = policy->params();
  for (Index a = 0; a < 2; ++a) {
    p(vecIndex(3, a, 5)) += 0.7;
    p(vecIndex(4, a, 5)) -= 0.4;
  }
  other->setParams(p);
  const GaussianMap g0 = policy->predict(m, s);
  const GaussianMap h = other->predict(m, s);
  CHECK(h.M == g0.M);
  CHECK(h.S == g0.S);
  CHECK(h.C == g0.C);
  for (Index a = 0; a < 2; ++a) {
    for (Index r : {3, 4}) {
      const Index col = vecIndex(r, a, 5);
      CHECK(g.dMdp.col(col).isZero(0.0));
      CHECK(g.dSdp.col(col).isZero(0.0));
      CHECK(g.dCdp.col(col).isZero(0.0));
    }
  }
  // The learned hyper-parameters (length-scales) do have an effect.
  CHECK(g.dMdp.col(vecIndex(0, 0, 5)).norm() > 0.0);
}

TEST_CASE("RBF policy parameters are [vec(hyp); vec(centres); vec(targets)]", "[policy][rbf]") {
  Rng rng(4);
  auto policy = randomRbf(rng, 2, 2, 3);
  REQUIRE(policy->numParams() == 8 + 6 + 6);
  Vec expected(20);
  expected << vec(policy->hyp()), vec(policy->centres()), vec(policy->targets());
  CHECK(policy->params() == expected);
  const Vec p = Vec::LinSpaced(20, -1.0, 1.0);
  policy->setParams(p);
  CHECK(policy->hyp() == unvec(p.head(8), 4, 2));
  CHECK(policy->centres() == unvec(p.segment(8, 6), 3, 2));
  CHECK(policy->targets() == unvec(p.tail(6), 3, 2));
}

TEST_CASE("RBF policy: its log length-scales are the first D rows of hyp in the parameters",
          "[policy][rbf]") {
  Rng rng(5);
  auto policy = randomRbf(rng, 3, 2, 4);  // D = 3 inputs, 2 outputs: hyp is 5 x 2
  const std::vector<Index> idx = policy->logLengthScaleIndices();
  REQUIRE(idx.size() == 6);
  const Vec p = policy->params();
  Index k = 0;
  for (Index a = 0; a < 2; ++a)
    for (Index r = 0; r < 3; ++r) CHECK(p(idx[static_cast<std::size_t>(k++)]) == policy->hyp()(r, a));
  // The squashed policy passes its inner policy's on; a linear policy has none.
  const SquashedPolicy squashed(policy->clone(), Vec::Ones(2));
  CHECK(squashed.logLengthScaleIndices() == idx);
  CHECK(LinearPolicy(Mat::Ones(2, 3), Vec::Zero(2)).logLengthScaleIndices().empty());
}

TEST_CASE("RBF policy control is the GP mean at the state", "[policy][rbf]") {
  Rng rng(21);
  const auto policy = randomRbf(rng, 4, 2, 10);
  const GpPredictor gp(policy->model(), GpKind::MeanOnly);
  for (int k = 0; k < 5; ++k) {
    const Vec x = rng.normalVector(4);
    const Vec u = policy->control(x);
    const Vec ref = gp.mean(x.transpose()).transpose();
    requireClose(u, ref, 1e-11, 1e-13, "control");
  }
}

TEST_CASE("RBF policy rejects invalid arguments", "[policy][rbf][invalid]") {
  CHECK_THROWS_AS(RbfPolicy(Mat::Ones(4, 2), Mat::Ones(3, 1), Mat::Zero(4, 1)), InvalidArgument);
  CHECK_THROWS_AS(RbfPolicy(Mat::Ones(4, 2), Mat::Ones(4, 1), Mat::Zero(3, 1)), InvalidArgument);
  CHECK_THROWS_AS(RbfPolicy(Mat::Ones(4, 2), Mat::Ones(4, 1), Mat::Zero(4, 2)), InvalidArgument);
  CHECK_THROWS_AS(RbfPolicy(Mat(0, 2), Mat(0, 1), Mat::Zero(4, 1)), InvalidArgument);
  Mat nanCentres = Mat::Ones(4, 2);
  nanCentres(2, 1) = std::nan("");
  CHECK_THROWS_AS(RbfPolicy(nanCentres, Mat::Ones(4, 1), Mat::Zero(4, 1)), InvalidArgument);

  Rng rng(8);
  auto policy = randomRbf(rng, 3, 1, 5);
  const Vec m = Vec::Zero(3);
  const Mat s = 0.1 * Mat::Identity(3, 3);
  CHECK_THROWS_AS(policy->predict(Vec::Zero(2), Mat::Identity(2, 2)), InvalidArgument);
  CHECK_THROWS_AS(policy->predict(m, Mat::Identity(4, 4), Derivatives::All), InvalidArgument);
  Mat asym = s;
  asym(1, 0) = 0.3;
  CHECK_THROWS_AS(policy->predict(m, asym, Derivatives::All), InvalidArgument);
  Mat indefinite = s;
  indefinite(2, 2) = -1.0;
  CHECK_THROWS_AS(policy->predict(m, indefinite), NumericalError);  // lost definiteness
  Vec nanM = m;
  nanM(2) = std::nan("");
  CHECK_THROWS_AS(policy->predict(nanM, s, Derivatives::Input), InvalidArgument);
  CHECK_THROWS_AS(policy->control(Vec::Zero(2)), InvalidArgument);
  CHECK_THROWS_AS(policy->setParams(Vec::Zero(policy->numParams() + 1)), InvalidArgument);
  Vec bad = policy->params();
  bad(0) = std::nan("");
  CHECK_THROWS_AS(policy->setParams(bad), InvalidArgument);
}

TEST_CASE("RBF policy: finite moments and derivatives at extreme length-scales", "[policy][rbf][stable]") {
  // A log length-scale of 800 overflows ell^2; mathematically the kernel is then constant along
  // that input, as it nearly is at log length-scale 40. Both must give the same finite numbers.
  Rng rng(404);
  const Index D = 4, E = 1, n = 12;
  auto policy = randomRbf(rng, D, E, n);
  const Vec m = 0.3 * rng.normalVector(D);
  const Mat s = rng.spdMatrix(D, 0.05);
  Mat hyp = policy->hyp();
  hyp(1, 0) = 800.0;
  const RbfPolicy extreme(policy->centres(), policy->targets(), hyp);
  hyp(1, 0) = 40.0;
  const RbfPolicy longScale(policy->centres(), policy->targets(), hyp);
  const GaussianMap a = extreme.predict(m, s, Derivatives::All);
  const GaussianMap b = longScale.predict(m, s, Derivatives::All);
  CHECK(a.M.allFinite());
  for (const Mat* x : {&a.S, &a.C, &a.dMdm, &a.dMds, &a.dSdm, &a.dSds, &a.dCdm, &a.dCds, &a.dMdp, &a.dSdp, &a.dCdp})
    CHECK(x->allFinite());
  CHECK((a.M - b.M).cwiseAbs().maxCoeff() <= 1e-12);
  CHECK((a.S - b.S).cwiseAbs().maxCoeff() <= 1e-12);
  CHECK((a.dMdp - b.dMdp).cwiseAbs().maxCoeff() <= 1e-10 * std::max(1.0, b.dMdp.cwiseAbs().maxCoeff()));
  CHECK((a.dSdp - b.dSdp).cwiseAbs().maxCoeff() <= 1e-10 * std::max(1.0, b.dSdp.cwiseAbs().maxCoeff()));
  CHECK((a.dCdp - b.dCdp).cwiseAbs().maxCoeff() <= 1e-10 * std::max(1.0, b.dCdp.cwiseAbs().maxCoeff()));
  // The derivative with respect to that log length-scale vanishes in the limit.
  CHECK(std::abs(a.dMdp(0, 1)) <= 1e-12);
}
