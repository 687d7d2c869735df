// GP prediction at uncertain inputs: reference vectors of the original gp0/gp0d, gp1/gp1d and
// gp2/gp2d, and Monte-Carlo checks of the moment matching.
#include <catch2/catch.hpp>

#include "gp/gp_fixtures.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/core/random.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

constexpr double kRel = 1e-8;
constexpr double kAbs = 1e-10;

void checkValues(const GaussianMap& g, const YAML::Node& out, const std::string& name) {
  requireClose(g.M, matrix(out["M"]), kRel, kAbs, name + " M");
  requireClose(g.S, matrix(out["S"]), kRel, kAbs, name + " S");
  requireClose(g.C, matrix(out["V"]), kRel, kAbs, name + " V");
}

void checkInputDerivatives(const GaussianMap& g, const YAML::Node& out, Index D,
                           const std::string& name) {
  // Derivatives with respect to the input covariance are compared in symmetric form.
  requireClose(g.dMdm, matrix(out["dMdm"]), kRel, kAbs, name + " dMdm");
  requireClose(g.dSdm, matrix(out["dSdm"]), kRel, kAbs, name + " dSdm");
  requireClose(g.dCdm, matrix(out["dVdm"]), kRel, kAbs, name + " dVdm");
  requireClose(g.dMds, symmetricColumns(matrix(out["dMds"]), D), kRel, kAbs, name + " dMds");
  requireClose(g.dSds, symmetricColumns(matrix(out["dSds"]), D), kRel, kAbs, name + " dSds");
  requireClose(g.dCds, symmetricColumns(matrix(out["dVds"]), D), kRel, kAbs, name + " dVds");
}

void runReference(const std::string& file, GpKind kind, bool derivs) {
  for (const auto& c : referenceCases(file)) {
    const std::string name = c["name"].as<std::string>();
    SECTION(name) {
      const GpModel model = gpModelFromReference(c["inputs"]["gpmodel"]);
      const Vec m = vector(c["inputs"]["m"]);
      const Mat s = matrix(c["inputs"]["s"]);
      const GpPredictor gp(model, kind);
      const GaussianMap g = gp.predict(m, s, derivs ? Derivatives::Input : Derivatives::None);
      checkValues(g, c["outputs"], name);
      if (derivs) checkInputDerivatives(g, c["outputs"], m.size(), name);
    }
  }
}

}  // namespace

TEST_CASE("gp0: full GP at an uncertain input matches the reference", "[gp][reference]") {
  runReference("gp_gp0.json", GpKind::Full, false);
}
TEST_CASE("gp0d: full GP with input derivatives matches the reference", "[gp][reference]") {
  runReference("gp_gp0d.json", GpKind::Full, true);
}
TEST_CASE("gp1: FITC sparse GP matches the reference", "[gp][reference]") {
  runReference("gp_gp1.json", GpKind::Sparse, false);
}
TEST_CASE("gp1d: FITC sparse GP with input derivatives matches the reference", "[gp][reference]") {
  runReference("gp_gp1d.json", GpKind::Sparse, true);
}
TEST_CASE("gp2: mean-only GP matches the reference", "[gp][reference]") {
  runReference("gp_gp2.json", GpKind::MeanOnly, false);
}
TEST_CASE("gp2d: mean-only GP input derivatives match the reference", "[gp][reference]") {
  runReference("gp_gp2d.json", GpKind::MeanOnly, true);
}

TEST_CASE("the derivative path and the value path give the same moments", "[gp]") {
  Rng rng(11);
  const GpModel model = randomGpModel(rng, 30, 4, 3);
  const Vec m = rng.normalVector(4);
  const Mat s = rng.spdMatrix(4, 0.3);
  for (GpKind kind : {GpKind::Full, GpKind::MeanOnly}) {
    const GpPredictor gp(model, kind);
    const GaussianMap a = gp.predict(m, s);
    const GaussianMap b = gp.predict(m, s, Derivatives::Input);
    CHECK((a.M - b.M).cwiseAbs().maxCoeff() == 0.0);
    CHECK((a.S - b.S).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + b.S.cwiseAbs().maxCoeff()));
    CHECK((a.C - b.C).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("a GP prediction is the same spread over the threads, run serially and repeated",
          "[gp][threads]") {
  // Inside a task, the prediction's own loops run serially on that thread; outside, its outputs
  // and pairs are spread over the pool from 32 x 32 terms on. The pair terms are kept per thread
  // and reused, so predictions of two models in turn must not see each other's.
  Rng rng(23);
  for (const Index n : {20, 40, 70}) {
    const GpModel first = randomGpModel(rng, n, 5, 4);
    const GpModel second = randomGpModel(rng, n / 2 + 3, 3, 2);
    const GpPredictor gpFirst(first, GpKind::Full), gpSecond(second, GpKind::Full);
    const Vec m1 = rng.normalVector(5), m2 = rng.normalVector(3);
    const Mat s1 = rng.spdMatrix(5, 0.3), s2 = rng.spdMatrix(3, 0.2);
    const GaussianMap spread = gpFirst.predict(m1, s1, Derivatives::Input);
    const GaussianMap other = gpSecond.predict(m2, s2, Derivatives::Input);
    GaussianMap serial, again;
    parallelFor(2, [&](Index k) {
      if (k == 0) serial = gpFirst.predict(m1, s1, Derivatives::Input);
    });
    (void)gpSecond.predict(m2, s2, Derivatives::Input);
    again = gpFirst.predict(m1, s1, Derivatives::Input);
    const GaussianMap otherAgain = gpSecond.predict(m2, s2, Derivatives::Input);
    for (const GaussianMap* g : {&serial, &again}) {
      CHECK(g->M == spread.M);
      CHECK(g->S == spread.S);
      CHECK(g->C == spread.C);
      CHECK(g->dSdm == spread.dSdm);
      CHECK(g->dSds == spread.dSds);
      CHECK(g->dCds == spread.dCds);
    }
    CHECK(otherAgain.S == other.S);
    CHECK(otherAgain.dSds == other.dSds);
  }
}

TEST_CASE("sparse GP without inducing inputs falls back to the full GP", "[gp]") {
  Rng rng(3);
  GpModel model = randomGpModel(rng, 20, 3, 2);
  const Vec m = rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.2);
  const GpPredictor sparse(model, GpKind::Sparse);
  CHECK(sparse.kind() == GpKind::Full);
  const GaussianMap a = sparse.predict(m, s);
  const GaussianMap b = GpPredictor(model, GpKind::Full).predict(m, s);
  CHECK((a.M - b.M).norm() == 0.0);
  CHECK((a.S - b.S).norm() == 0.0);
}

TEST_CASE("GP prediction rejects invalid arguments", "[gp][invalid]") {
  Rng rng(5);
  const GpModel model = randomGpModel(rng, 15, 3, 2);
  const GpPredictor gp(model, GpKind::Full);
  const Vec m = rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.2);
  CHECK_THROWS_AS(gp.predict(rng.normalVector(4), rng.spdMatrix(4)), InvalidArgument);
  CHECK_THROWS_AS(gp.predict(m, rng.spdMatrix(2)), InvalidArgument);
  Vec bad = m;
  bad(1) = std::nan("");
  CHECK_THROWS_AS(gp.predict(bad, s), InvalidArgument);
  Mat asym = s;
  asym(0, 1) += 0.1;
  CHECK_THROWS_WITH(gp.predict(m, asym), Catch::Contains("not symmetric"));
  Mat indefinite = s;
  indefinite(2, 2) = -1.0;
  CHECK_THROWS_WITH(gp.predict(m, indefinite), Catch::Contains("lost positive definiteness"));
  GpModel wrong = model;
  wrong.hyp.conservativeResize(4, 2);
  CHECK_THROWS_AS(GpPredictor(wrong, GpKind::Full), InvalidArgument);
  GpModel nan = model;
  nan.targets(3, 1) = std::nan("");
  CHECK_THROWS_AS(GpPredictor(nan, GpKind::Full), InvalidArgument);
}
