// conlin: the affine policy u = w x + b.
#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "policy/policy_testing.hpp"

using namespace pilco;
using namespace pilco::test;

TEST_CASE("linear policy matches conlin", "[policy][linear][reference]") {
  const auto cases = referenceCases("control_conlin.json");
  REQUIRE(cases.size() == 3);
  for (const auto& c : cases) {
    INFO(c["name"].as<std::string>());
    const auto policy = linearFromReference(c["inputs"]["policy"]);
    requirePolicyMatchesReference(*policy, c);
  }
}

TEST_CASE("linear policy derivatives match finite differences", "[policy][linear][fd]") {
  for (const auto& [D, E] : {std::pair<Index, Index>{1, 1}, {3, 2}, {5, 3}}) {
    Rng rng(200 + static_cast<std::uint64_t>(D));
    const auto policy = randomLinear(rng, D, E);
    const Vec m = rng.normalVector(D);
    const Mat s = rng.spdMatrix(D, 0.5);
    INFO("D=" << D << " E=" << E);
    requirePolicyGradients(*policy, m, s);
  }
}

TEST_CASE("linear policy parameters are [b; vec(w)]", "[policy][linear]") {
  Mat w(2, 3);
  w << 1, 2, 3, 4, 5, 6;
  const Vec b = Vec::LinSpaced(2, -1, -2);
  LinearPolicy policy(w, b);
  REQUIRE(policy.numParams() == 8);
  Vec expected(8);
  expected << -1, -2, 1, 4, 2, 5, 3, 6;
  CHECK(policy.params() == expected);

  Vec p = Vec::LinSpaced(8, 0.5, 4.0);
  policy.setParams(p);
  CHECK(policy.bias() == p.head(2));
  CHECK(policy.weights() == unvec(p.tail(6), 2, 3));
  CHECK(policy.params() == p);

  const Vec x(Vec::LinSpaced(3, 0.1, 0.3));
  const Vec u = policy.control(x);
  REQUIRE(u.size() == 2);
  CHECK((u - (policy.weights() * x + policy.bias())).norm() < 1e-14);
}

TEST_CASE("linear policy moments are exact", "[policy][linear]") {
  Rng rng(3);
  const LinearPolicy policy(rng.normalMatrix(2, 4), rng.normalVector(2));
  const Vec m = rng.normalVector(4);
  const Mat s = rng.spdMatrix(4);
  const GaussianMap g = policy.predict(m, s);
  // E[u] = w m + b, V[u] = w s w', s^{-1} cov(x, u) = s^{-1} s w' = w'.
  CHECK((g.M - (policy.weights() * m + policy.bias())).norm() < 1e-12);
  CHECK((g.S - policy.weights() * s * policy.weights().transpose()).norm() < 1e-12);
  CHECK((g.C - policy.weights().transpose()).norm() == 0.0);
  CHECK(g.dMdm.size() == 0);
}

TEST_CASE("linear policy rejects invalid arguments", "[policy][linear][invalid]") {
  CHECK_THROWS_AS(LinearPolicy(Mat::Ones(2, 3), Vec::Ones(3)), InvalidArgument);
  Mat nanW = Mat::Ones(2, 3);
  nanW(1, 1) = std::nan("");
  CHECK_THROWS_AS(LinearPolicy(nanW, Vec::Ones(2)), InvalidArgument);

  LinearPolicy policy(Mat::Ones(2, 3), Vec::Ones(2));
  const Vec m = Vec::Zero(3);
  const Mat s = Mat::Identity(3, 3);
  CHECK_THROWS_AS(policy.predict(Vec::Zero(2), Mat::Identity(2, 2)), InvalidArgument);
  CHECK_THROWS_AS(policy.predict(m, Mat::Identity(2, 2)), InvalidArgument);
  Mat asym = s;
  asym(0, 2) = 0.5;
  CHECK_THROWS_AS(policy.predict(m, asym, Derivatives::All), InvalidArgument);
  Mat indefinite = s;
  indefinite(1, 1) = -0.5;
  CHECK_THROWS_AS(policy.predict(m, indefinite), NumericalError);  // lost definiteness
  Vec nanM = m;
  nanM(0) = std::nan("");
  CHECK_THROWS_AS(policy.predict(nanM, s), InvalidArgument);
  CHECK_THROWS_AS(policy.control(Vec::Zero(4)), InvalidArgument);
  CHECK_THROWS_AS(policy.control(nanM), InvalidArgument);
  CHECK_THROWS_AS(policy.setParams(Vec::Zero(7)), InvalidArgument);
  CHECK_THROWS_AS(policy.setParams(Vec::Constant(8, std::nan(""))), InvalidArgument);
  CHECK_THROWS_WITH(policy.predict(Vec::Zero(2), Mat::Identity(2, 2)),
                    Catch::Contains("policy: state mean"));
}
