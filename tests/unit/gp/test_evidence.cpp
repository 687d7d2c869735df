// Training objectives of the GP model: the evidence of gpr, hypCurb's penalised evidence and
// fitc's sparse evidence, against the original package and by finite differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "gp/gp_fixtures.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "pilco/gp/evidence.hpp"
#include "pilco/gp/gp_model.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

constexpr double kRel = 1e-8;
constexpr double kAbs = 1e-10;

Mat scalar(double v) { return Mat::Constant(1, 1, v); }

/// Central differences of an objective's value, compared with its analytic gradient.
void checkGradient(const std::function<Objective(const Vec&)>& f, const Vec& x,
                   const std::string& what, double step = 1e-6) {
  const Objective analytic = f(x);
  const Mat numeric = finiteDifferenceJacobian(
      [&](const Vec& p) { return Vec::Constant(1, f(p).value); }, x, step);
  INFO(what << ": analytic " << analytic.gradient.transpose() << "\n numeric " << numeric);
  CHECK(relativeDifference(analytic.gradient.transpose(), numeric) < 1e-7);
  CHECK(maxScaledError(analytic.gradient.transpose(), numeric, 1e-3) < 1e-5);
}

/// Random log-hyper-parameters of one output: length-scales around the unit-variance inputs.
Vec randomLogHyp(Rng& rng, Index D) {
  Vec h(D + 2);
  for (Index d = 0; d < D; ++d) h(d) = std::log(0.6 + rng.uniform(0.0, 1.5));
  h(D) = std::log(0.5 + rng.uniform());
  h(D + 1) = std::log(0.05 + 0.2 * rng.uniform());
  return h;
}

}  // namespace

TEST_CASE("gpr evidence, kernel matrices and predictions match the reference",
          "[evidence][reference]") {
  for (const auto& c : referenceCases("gp_gpr_covSEard.json")) {
    const std::string name = c["name"].as<std::string>();
    SECTION(name) {
      const YAML::Node in = c["inputs"];
      const YAML::Node out = c["outputs"];
      const Vec h = vector(in["loghyper"]);
      const Mat x = matrix(in["x"]);
      const Vec y = vector(in["y"]);
      const Mat xs = matrix(in["xstar"]);
      const Index D = x.cols();

      requireClose(seArdKernel(x, x, h), matrix(out["K_SEard"]), kRel, kAbs, name + " K_SEard");
      requireClose(seArdKernel(x, xs, h), matrix(out["covSEard_test_cross"]), kRel, kAbs,
                   name + " test cross covariance");
      requireClose(Mat(seArdKernel(xs, xs, h).diagonal()),
                   matrix(out["covSEard_test_self_var"]), kRel, kAbs, name + " test self variance");
      const std::vector<Mat> dK = pages(out["dK_SEard_dloghyper"]);
      REQUIRE(static_cast<Index>(dK.size()) == D + 1);
      for (Index i = 0; i <= D; ++i) {
        requireClose(seArdKernelDerivative(x, h, i), dK[static_cast<std::size_t>(i)], kRel, kAbs,
                     name + " dK/dloghyper(" + std::to_string(i + 1) + ")");
      }
      Mat kSum = seArdKernel(x, x, h);
      kSum.diagonal().array() += std::exp(2.0 * h(D + 1));
      requireClose(kSum, matrix(out["K_covSum_SEard_Noise"]), kRel, kAbs, name + " covSum");

      const Objective nlml = gpNegLogLikelihood(x, y, h);
      requireClose(scalar(nlml.value), matrix(out["nlml"]), kRel, kAbs, name + " nlml");
      requireClose(nlml.gradient, matrix(out["dnlml"]), kRel, kAbs, name + " dnlml");

      // The reference variance is that of a noisy observation y* (covSum adds sn^2).
      const GpPointPrediction pred = gpPosterior(x, y, h, xs);
      requireClose(pred.mean, matrix(out["pred_mean"]), kRel, kAbs, name + " pred_mean");
      requireClose(pred.observationVariance, matrix(out["pred_var"]), kRel, kAbs,
                   name + " pred_var");
      requireClose(pred.latentVariance,
                   Mat(pred.observationVariance.array() - std::exp(2.0 * h(D + 1))), 1e-14,
                   1e-14, name + " latent variance");
    }
  }
}

TEST_CASE("hypCurb's penalised evidence matches the reference", "[evidence][reference]") {
  for (const auto& c : referenceCases("gp_hypCurb.json")) {
    const std::string name = c["name"].as<std::string>();
    SECTION(name) {
      const YAML::Node in = c["inputs"];
      const YAML::Node out = c["outputs"];
      const Vec h = vector(in["lh"]);
      const Mat x = matrix(in["x"]);
      const Vec y = vector(in["y"]);

      // train.m's curb, computed from the inputs, is the one the reference used.
      const CurbSettings curb = defaultCurb(x);
      CHECK(curb.snr == number(in["curb"]["snr"]));
      CHECK(curb.lengthScaleRatio == number(in["curb"]["ls"]));
      CHECK(curb.power == 30.0);
      requireClose(curb.inputStd, vector(in["curb"]["std"]), 1e-13, 1e-15, name + " curb.std");
      CurbSettings given = curb;
      given.inputStd = vector(in["curb"]["std"]);

      const Objective plain = gpNegLogLikelihood(x, y, h);
      requireClose(scalar(plain.value), matrix(out["gpr_nlml"]), kRel, kAbs, name + " gpr nlml");
      requireClose(plain.gradient, matrix(out["gpr_dnlml"]), kRel, kAbs, name + " gpr dnlml");
      const Objective f = penalisedNegLogLikelihood(x, y, h, given);
      requireClose(scalar(f.value), matrix(out["f"]), kRel, kAbs, name + " f");
      requireClose(f.gradient, matrix(out["df"]), kRel, kAbs, name + " df");
      const Objective fOwn = penalisedNegLogLikelihood(x, y, h, curb);
      requireClose(scalar(fOwn.value), matrix(out["f"]), kRel, kAbs, name + " f (own curb)");
      requireClose(fOwn.gradient, matrix(out["df"]), kRel, kAbs, name + " df (own curb)");
    }
  }
}

TEST_CASE("evidence of the trained cart-pole dynamics model matches the reference",
          "[evidence][reference]") {
  // A real training set (n = 120, D = 6, E = 4) at the hyper-parameters train.m found: a
  // larger and more ill-conditioned kernel matrix than the small cases.
  const YAML::Node dyn = referenceCases("scenario_cartPole.json").front()["outputs"]["dynmodel"];
  const Mat x = matrix(dyn["inputs"]);
  const Mat y = matrix(dyn["targets"]);
  const Mat hyp = matrix(dyn["hyp"]);
  const Mat gpr = matrix(dyn["gpr_nlml_at_final_hyp"]);
  const Mat curbed = matrix(dyn["hypCurb_at_final_hyp"]);
  const CurbSettings curb = defaultCurb(x);
  CHECK(curb.snr == number(dyn["curb"]["snr"]));
  CHECK(curb.lengthScaleRatio == number(dyn["curb"]["ls"]));
  requireClose(curb.inputStd, vector(dyn["curb"]["std"]), 1e-13, 1e-15, "cart-pole curb.std");
  for (Index a = 0; a < y.cols(); ++a) {
    const std::string name = "cart-pole output " + std::to_string(a + 1);
    requireClose(scalar(gpNegLogLikelihood(x, y.col(a), hyp.col(a)).value),
                 scalar(gpr(0, a)), kRel, kAbs, name + " gpr nlml");
    requireClose(scalar(penalisedNegLogLikelihood(x, y.col(a), hyp.col(a), curb).value),
                 scalar(curbed(0, a)), kRel, kAbs, name + " hypCurb");
  }
}

TEST_CASE("the reference's near-curb case has an active penalty", "[evidence][reference]") {
  // Guards the reference comparison above against passing with a penalty that is always ~0.
  const auto cases = referenceCases("gp_hypCurb.json");
  const YAML::Node c = cases.back();
  const double f = number(c["outputs"]["f"]);
  const double nlml = number(c["outputs"]["gpr_nlml"]);
  CHECK(std::abs(f - nlml) > 1e-3 * std::abs(nlml));
}

TEST_CASE("fitc's sparse evidence and inducing-input gradient match the reference",
          "[evidence][reference]") {
  for (const auto& c : referenceCases("gp_fitc.json")) {
    const std::string name = c["name"].as<std::string>();
    SECTION(name) {
      const GpModel model = gpModelFromReference(c["inputs"]["gpmodel"]);
      const std::vector<Mat> induce = pages(c["inputs"]["induce"]);
      const std::vector<Mat> expected = pages(c["outputs"]["dnlml"]);
      REQUIRE(induce.size() == expected.size());
      const Objective f = fitcNegLogLikelihood(induce, model.inputs, model.targets, model.hyp);
      requireClose(scalar(f.value), matrix(c["outputs"]["nlml"]), kRel, kAbs, name + " nlml");
      const std::vector<Mat> grad =
          unpackInducing(f.gradient, induce.front().rows(), model.inputDim(),
                         static_cast<Index>(induce.size()));
      for (std::size_t k = 0; k < grad.size(); ++k) {
        requireClose(grad[k], expected[k], kRel, kAbs, name + " dnlml set " + std::to_string(k));
      }
    }
  }
}

TEST_CASE("gpr evidence gradient agrees with finite differences", "[evidence][fd]") {
  Rng rng(101);
  for (const auto& [n, D] : {std::pair<Index, Index>{12, 1}, {20, 3}, {25, 5}}) {
    const Mat x = rng.normalMatrix(n, D);
    const Vec y = rng.normalVector(n);
    const Vec h = randomLogHyp(rng, D);
    checkGradient([&](const Vec& p) { return gpNegLogLikelihood(x, y, p); }, h,
                  "gpr n=" + std::to_string(n));
  }
}

TEST_CASE("penalised evidence gradient agrees with finite differences", "[evidence][fd]") {
  Rng rng(202);
  const Index n = 18, D = 3;
  const Mat x = rng.normalMatrix(n, D);
  const Vec y = rng.normalVector(n);
  CurbSettings curb = defaultCurb(x);
  // Near the curb: a long length-scale and a high signal-to-noise ratio, so the penalty and
  // its gradient are of the order of the evidence's. A lower snr curb keeps the kernel matrix
  // well conditioned enough for finite differences.
  curb.snr = 20;
  Vec h = randomLogHyp(rng, D);
  h(0) = std::log(curb.inputStd(0)) + 0.93 * std::log(curb.lengthScaleRatio);
  h(D) = 0.0;
  h(D + 1) = -0.95 * std::log(curb.snr);
  const Objective atH = penalisedNegLogLikelihood(x, y, h, curb);
  const Objective plain = gpNegLogLikelihood(x, y, h);
  REQUIRE(std::abs(atH.gradient(0) - plain.gradient(0)) > 0.1);
  REQUIRE(std::abs(atH.gradient(D + 1) - plain.gradient(D + 1)) > 0.1);
  // The evidence is large here (~2e3) and its rounding noise swamps a 1e-6 step.
  checkGradient([&](const Vec& p) { return penalisedNegLogLikelihood(x, y, p, curb); }, h,
                "penalised near the curb", 1e-4);
  for (int trial = 0; trial < 3; ++trial) {
    const Vec r = randomLogHyp(rng, D);
    checkGradient([&](const Vec& p) { return penalisedNegLogLikelihood(x, y, p, curb); }, r,
                  "penalised random");
  }
}

TEST_CASE("FITC inducing-input gradient agrees with finite differences", "[evidence][fd]") {
  // And the VFE bound's, which shares FITC's code path.
  for (const bool bound : {false, true}) {
    Rng rng(bound ? 313 : 303);
    for (const bool perOutput : {false, true}) {
      const GpModel model = randomGpModel(rng, 30, 3, 2, 7, perOutput);
      const Index m = 7, D = 3;
      const auto sets = static_cast<Index>(model.induce.size());
      const auto f = [&](const Vec& p) {
        const std::vector<Mat> u = unpackInducing(p, m, D, sets);
        return bound ? vfeNegLogLikelihood(u, model.inputs, model.targets, model.hyp)
                     : fitcNegLogLikelihood(u, model.inputs, model.targets, model.hyp);
      };
      checkGradient(f, packInducing(model.induce),
                    std::string(bound ? "VFE" : "FITC") + (perOutput ? " per output" : " shared"));
    }
  }
}

namespace {

/// The VFE bound of one output by dense n x n algebra, as its definition reads.
double denseVfe(const Mat& u, const Mat& x, const Vec& y, const Vec& h) {
  const Index n = x.rows(), D = x.cols();
  const double sig = std::exp(2.0 * h(D + 1));
  Mat kmm = seArdKernel(u, u, h);
  kmm.diagonal().array() += 1e-6;  // fitc.m's ridge
  const Mat kmn = seArdKernel(u, x, h);
  const Mat q = kmn.transpose() * kmm.llt().solve(kmn);
  Mat c = q;
  c.diagonal().array() += sig;
  const Eigen::LLT<Mat> lc(c);
  const Mat kff = seArdKernel(x, x, h);
  return 0.5 * y.dot(lc.solve(y)) + Mat(lc.matrixL()).diagonal().array().log().sum() +
         0.5 * static_cast<double>(n) * std::log(2.0 * M_PI) + 0.5 * (kff - q).trace() / sig;
}

}  // namespace

TEST_CASE("the VFE bound is its definition, and lies above the full GP's evidence", "[evidence]") {
  // F = nlml(Q + sn^2 I) + tr(K - Q) / (2 sn^2) >= nlml(K + sn^2 I) for any inducing inputs
  // (Titsias 2009); with U = X it comes down to the full GP's, up to Kmm's ridge.
  Rng rng(515);
  const GpModel model = randomGpModel(rng, 12, 2, 2, 4);
  double full = 0;
  for (Index a = 0; a < 2; ++a) {
    full += gpNegLogLikelihood(model.inputs, model.targets.col(a), model.hyp.col(a)).value;
  }
  const auto dense = [&](const Mat& u) {
    return denseVfe(u, model.inputs, model.targets.col(0), model.hyp.col(0)) +
           denseVfe(u, model.inputs, model.targets.col(1), model.hyp.col(1));
  };
  const Objective atInputs = vfeNegLogLikelihood({model.inputs}, model.inputs, model.targets, model.hyp);
  CHECK(atInputs.value == Approx(dense(model.inputs)).epsilon(1e-9));
  CHECK(atInputs.value >= full);
  CHECK(atInputs.value == Approx(full).epsilon(1e-3));
  for (int trial = 0; trial < 5; ++trial) {
    const Mat u = model.inputs.topRows(3 + trial) + 0.3 * rng.normalMatrix(3 + trial, 2);
    const Objective bound = vfeNegLogLikelihood({u}, model.inputs, model.targets, model.hyp);
    INFO("trial " << trial << ": bound " << bound.value << ", full " << full);
    CHECK(bound.value == Approx(dense(u)).epsilon(1e-9));
    CHECK(bound.value > atInputs.value);
    // FITC's objective on the same inducing inputs is another number, and no bound.
    CHECK(std::abs(fitcNegLogLikelihood({u}, model.inputs, model.targets, model.hyp).value - bound.value) > 1e-6);
  }
}

TEST_CASE("the inducing inputs' coverage gap: none at the training inputs, all far from them",
          "[evidence]") {
  Rng rng(525);
  const GpModel model = randomGpModel(rng, 15, 2, 3, 5, true);
  // At the training inputs themselves Q = K up to the ridge: nothing is left unexplained.
  const Vec none = inducingCoverageGap({model.inputs}, model.inputs, model.hyp);
  REQUIRE(none.size() == 3);
  CHECK(none.maxCoeff() < 1e-4);
  CHECK(none.minCoeff() >= -1e-12);
  // Far from every training input the inducing inputs explain none of it.
  const Vec all = inducingCoverageGap({model.inputs.array() + 100.0}, model.inputs, model.hyp);
  for (Index a = 0; a < 3; ++a) CHECK(all(a) == Approx(1.0).epsilon(1e-12));
  // In between, each output's own set: the mean of diag(K - Q) / sf^2, computed densely.
  const Vec some = inducingCoverageGap(model.induce, model.inputs, model.hyp);
  for (Index a = 0; a < 3; ++a) {
    const Mat& u = model.induce[static_cast<std::size_t>(a)];
    const Vec h = model.hyp.col(a);
    Mat kmm = seArdKernel(u, u, h);
    kmm.diagonal().array() += 1e-6;
    const Mat kmn = seArdKernel(u, model.inputs, h);
    const Mat q = kmn.transpose() * kmm.llt().solve(kmn);
    const double sf2 = std::exp(2.0 * h(2));
    const double expected = (sf2 - q.diagonal().array()).mean() / sf2;
    INFO("output " << a);
    CHECK(some(a) == Approx(expected).epsilon(1e-9));
    CHECK(some(a) > 1e-3);
    CHECK(some(a) < 1.0);
  }
  CHECK_THROWS_WITH(inducingCoverageGap({model.induce[0], model.induce[1]}, model.inputs, model.hyp),
                    Catch::Contains("one set per output"));
}

TEST_CASE("FITC: shared inducing inputs are the per-output case with equal sets",
          "[evidence]") {
  Rng rng(404);
  const GpModel model = randomGpModel(rng, 25, 2, 3, 6);
  const Objective shared =
      fitcNegLogLikelihood(model.induce, model.inputs, model.targets, model.hyp);
  const std::vector<Mat> copies(3, model.induce.front());
  const Objective each = fitcNegLogLikelihood(copies, model.inputs, model.targets, model.hyp);
  CHECK(shared.value == Approx(each.value).epsilon(1e-14));
  const std::vector<Mat> g = unpackInducing(each.gradient, 6, 2, 3);
  requireClose(shared.gradient, packInducing({g[0] + g[1] + g[2]}), 1e-12, 1e-12,
               "shared gradient = sum of per-output gradients");
  // The sum over outputs: each output alone.
  double sum = 0;
  for (Index a = 0; a < 3; ++a) {
    sum += fitcNegLogLikelihood(model.induce, model.inputs, Mat(model.targets.col(a)),
                                Mat(model.hyp.col(a)))
               .value;
  }
  CHECK(shared.value == Approx(sum).epsilon(1e-13));
}

TEST_CASE("FITC with the training inputs as inducing inputs is close to the full GP",
          "[evidence]") {
  // Q = K (K + ridge I)^{-1} K differs from K by about the ridge, and Lambda gives it back on
  // the diagonal: C = K + sn^2 I up to O(ridge^2 / lambda_min(K)).
  Rng rng(505);
  const GpModel model = randomGpModel(rng, 10, 2, 2);
  const Objective sparse =
      fitcNegLogLikelihood({model.inputs}, model.inputs, model.targets, model.hyp);
  double full = 0;
  for (Index a = 0; a < 2; ++a) {
    full += gpNegLogLikelihood(model.inputs, model.targets.col(a), model.hyp.col(a)).value;
  }
  CHECK(sparse.value == Approx(full).epsilon(1e-6));
  // With fewer inducing inputs than data the approximation, and so its value, is different.
  const Objective fewer =
      fitcNegLogLikelihood({model.inputs.topRows(3)}, model.inputs, model.targets, model.hyp);
  CHECK(std::abs(fewer.value - full) > 1e-3);
}

TEST_CASE("gpr evidence is invariant to a shift of the inputs", "[evidence]") {
  Rng rng(606);
  const Mat x = rng.normalMatrix(15, 3);
  const Vec y = rng.normalVector(15);
  const Vec h = randomLogHyp(rng, 3);
  const Objective a = gpNegLogLikelihood(x, y, h);
  const Objective b = gpNegLogLikelihood(x.array() + 1e4, y, h);
  CHECK(b.value == Approx(a.value).epsilon(1e-9));
  requireClose(b.gradient, a.gradient, 1e-7, 1e-9, "shifted gradient");
}

TEST_CASE("a numerically singular kernel matrix gives NumericalError", "[evidence]") {
  Rng rng(707);
  Mat x = rng.normalMatrix(10, 2);
  x.row(7) = x.row(2);  // duplicated input with (practically) no noise
  const Vec y = rng.normalVector(10);
  Vec h(4);
  h << 0.0, 0.2, 0.0, -460.0;
  CHECK_THROWS_AS(gpNegLogLikelihood(x, y, h), NumericalError);
  CHECK_THROWS_AS(penalisedNegLogLikelihood(x, y, h, defaultCurb(x)), NumericalError);
  CHECK_THROWS_AS(gpPosterior(x, y, h, x), NumericalError);
  h(3) = std::log(1e-200);
  CHECK_THROWS_AS(gpNegLogLikelihood(x, y, h), NumericalError);
  // With some noise the same data are fine.
  h(3) = std::log(0.1);
  CHECK(std::isfinite(gpNegLogLikelihood(x, y, h).value));

  // Duplicated inducing inputs: the 1e-6 ridge is negligible next to a huge signal variance.
  Mat u = rng.normalMatrix(5, 2);
  u.row(4) = u.row(1);
  Mat hyp(4, 1);
  hyp << 0.0, 0.2, 15.0, 0.0;
  CHECK_THROWS_AS(fitcNegLogLikelihood({u}, x, Mat(y), hyp), NumericalError);
  hyp(2) = 0.0;  // at unit signal variance the ridge keeps Kmm well conditioned
  CHECK(std::isfinite(fitcNegLogLikelihood({u}, x, Mat(y), hyp).value));
}

TEST_CASE("the evidence functions reject invalid arguments", "[evidence][invalid]") {
  Rng rng(808);
  const Index n = 12, D = 3;
  const Mat x = rng.normalMatrix(n, D);
  const Vec y = rng.normalVector(n);
  const Vec h = randomLogHyp(rng, D);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  CHECK_THROWS_AS(gpNegLogLikelihood(x, rng.normalVector(n - 1), h), InvalidArgument);
  CHECK_THROWS_AS(gpNegLogLikelihood(x, y, randomLogHyp(rng, D + 1)), InvalidArgument);
  CHECK_THROWS_AS(gpNegLogLikelihood(Mat(0, D), Vec(0), h), InvalidArgument);
  Mat xNan = x;
  xNan(3, 1) = nan;
  CHECK_THROWS_WITH(gpNegLogLikelihood(xNan, y, h), Catch::Contains("NaN"));
  Vec yNan = y;
  yNan(0) = nan;
  CHECK_THROWS_AS(gpNegLogLikelihood(x, yNan, h), InvalidArgument);
  Vec hNan = h;
  hNan(D) = nan;
  CHECK_THROWS_AS(gpNegLogLikelihood(x, y, hNan), InvalidArgument);

  CHECK_THROWS_AS(gpPosterior(x, y, h, rng.normalMatrix(4, D + 1)), InvalidArgument);
  CHECK_THROWS_AS(seArdKernelDerivative(x, h, D + 1), InvalidArgument);

  const CurbSettings curb = defaultCurb(x);
  CHECK_THROWS_AS(defaultCurb(rng.normalMatrix(1, D)), InvalidArgument);
  CurbSettings bad = curb;
  bad.inputStd = Vec::Ones(D - 1);
  CHECK_THROWS_AS(penalisedNegLogLikelihood(x, y, h, bad), InvalidArgument);
  bad = curb;
  bad.inputStd(1) = 0.0;
  CHECK_THROWS_WITH(penalisedNegLogLikelihood(x, y, h, bad), Catch::Contains("positive"));
  bad = curb;
  bad.power = 29;
  CHECK_THROWS_WITH(penalisedNegLogLikelihood(x, y, h, bad), Catch::Contains("even"));
  bad = curb;
  bad.snr = 1.0;
  CHECK_THROWS_AS(penalisedNegLogLikelihood(x, y, h, bad), InvalidArgument);
  bad = curb;
  bad.lengthScaleRatio = nan;
  CHECK_THROWS_AS(penalisedNegLogLikelihood(x, y, h, bad), InvalidArgument);

  const GpModel model = randomGpModel(rng, 20, 2, 3, 5, true);
  const auto fitc = [&](const std::vector<Mat>& u, const Mat& inputs, const Mat& targets,
                        const Mat& hyp) { return fitcNegLogLikelihood(u, inputs, targets, hyp); };
  CHECK_NOTHROW(fitc(model.induce, model.inputs, model.targets, model.hyp));
  // The bound checks its arguments the same way, and says which objective it is.
  CHECK_THROWS_WITH(vfeNegLogLikelihood({model.induce[0], model.induce[1]}, model.inputs, model.targets, model.hyp),
                    Catch::Contains("VFE bound: inducing inputs must be one shared set or one set per output"));
  CHECK_THROWS_WITH(vfeNegLogLikelihood(model.induce, model.inputs, model.targets.leftCols(2), model.hyp),
                    Catch::Contains("VFE bound hyp"));
  CHECK_THROWS_WITH(fitc({model.induce[0], model.induce[1]}, model.inputs, model.targets,
                         model.hyp),
                    Catch::Contains("one set per output"));
  CHECK_THROWS_AS(fitc({}, model.inputs, model.targets, model.hyp), InvalidArgument);
  CHECK_THROWS_AS(fitc({Mat(0, 2)}, model.inputs, model.targets, model.hyp), InvalidArgument);
  CHECK_THROWS_AS(fitc({model.induce[0], model.induce[1], model.induce[2].topRows(4)},
                       model.inputs, model.targets, model.hyp),
                  InvalidArgument);
  CHECK_THROWS_AS(fitc({rng.normalMatrix(5, 3)}, model.inputs, model.targets, model.hyp),
                  InvalidArgument);
  CHECK_THROWS_AS(fitc(model.induce, model.inputs, model.targets.topRows(19), model.hyp),
                  InvalidArgument);
  CHECK_THROWS_AS(fitc(model.induce, model.inputs, model.targets, model.hyp.topRows(3)),
                  InvalidArgument);
  std::vector<Mat> uNan = model.induce;
  uNan[2](1, 1) = nan;
  CHECK_THROWS_AS(fitc(uNan, model.inputs, model.targets, model.hyp), InvalidArgument);
  Mat tNan = model.targets;
  tNan(4, 2) = nan;
  CHECK_THROWS_AS(fitc(model.induce, model.inputs, tNan, model.hyp), InvalidArgument);

  CHECK_THROWS_AS(unpackInducing(Vec::Zero(29), 5, 2, 3), InvalidArgument);
}

TEST_CASE("inducing inputs pack and unpack column-major, set after set", "[evidence]") {
  Mat a(2, 2), b(2, 2);
  a << 1, 3, 2, 4;
  b << 5, 7, 6, 8;
  const Vec packed = packInducing({a, b});
  Vec expected(8);
  expected << 1, 2, 3, 4, 5, 6, 7, 8;
  CHECK(packed == expected);
  const std::vector<Mat> back = unpackInducing(packed, 2, 2, 2);
  REQUIRE(back.size() == 2);
  CHECK(back[0] == a);
  CHECK(back[1] == b);
}
