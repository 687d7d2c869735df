// gp2d: the mean-only GP with derivatives with respect to its hyper-parameters, training
// inputs and training targets (meanGpPredictWithParameterDerivatives).
#include <catch2/catch.hpp>
#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

constexpr double kRel = 1e-8;
constexpr double kAbs = 1e-10;

GpModel referenceModel(const YAML::Node& node) {
  GpModel model;
  model.hyp = matrix(node["hyp"]);
  model.inputs = matrix(node["inputs"]);
  model.targets = matrix(node["targets"]);
  return model;
}

/// Parameters in the order of dXdp: [vec(hyp), vec(inputs), vec(targets)].
Vec packModel(const GpModel& model) {
  Vec p(model.hyp.size() + model.inputs.size() + model.targets.size());
  p << vec(model.hyp), vec(model.inputs), vec(model.targets);
  return p;
}

GpModel unpackModel(const Vec& p, Index D, Index E, Index n) {
  GpModel model;
  const Index nh = (D + 2) * E;
  model.hyp = unvec(p.head(nh), D + 2, E);
  model.inputs = unvec(p.segment(nh, n * D), n, D);
  model.targets = unvec(p.tail(n * E), n, E);
  return model;
}

GpModel randomModel(Rng& rng, Index D, Index E, Index n) {
  GpModel model;
  model.inputs = rng.normalMatrix(n, D);
  model.targets = rng.normalMatrix(n, E);
  model.hyp.resize(D + 2, E);
  for (Index a = 0; a < E; ++a) {
    for (Index d = 0; d < D; ++d) model.hyp(d, a) = std::log(rng.uniform(0.7, 2.0));
    model.hyp(D, a) = std::log(rng.uniform(0.5, 2.0));
    model.hyp(D + 1, a) = std::log(rng.uniform(0.2, 0.5));
  }
  return model;
}

}  // namespace

TEST_CASE("mean-only GP parameter derivatives match gp2d", "[gp][gp2d][reference]") {
  for (const auto& c : referenceCases("gp_gp2d.json")) {
    const std::string name = c["name"].as<std::string>();
    INFO(name);
    const GpModel model = referenceModel(c["inputs"]["gpmodel"]);
    const Vec m = vector(c["inputs"]["m"]);
    const Mat s = matrix(c["inputs"]["s"]);
    const auto& out = c["outputs"];
    const Index D = model.inputDim(), E = model.outputDim(), n = model.size();
    const Index nh = (D + 2) * E;

    const GaussianMap g = meanGpPredictWithParameterDerivatives(model, m, s);
    requireClose(g.M, matrix(out["M"]), kRel, kAbs, name + " M");
    requireClose(g.S, matrix(out["S"]), kRel, kAbs, name + " S");
    requireClose(g.C, matrix(out["V"]), kRel, kAbs, name + " V");
    requireClose(g.dMdm, matrix(out["dMdm"]), kRel, kAbs, name + " dMdm");
    requireClose(g.dSdm, matrix(out["dSdm"]), kRel, kAbs, name + " dSdm");
    requireClose(g.dCdm, matrix(out["dVdm"]), kRel, kAbs, name + " dVdm");
    // Derivatives w.r.t. the input covariance are compared in the symmetric form.
    requireClose(g.dMds, symmetricColumns(matrix(out["dMds"]), D), kRel, kAbs, name + " dMds");
    requireClose(g.dSds, symmetricColumns(matrix(out["dSds"]), D), kRel, kAbs, name + " dSds");
    requireClose(g.dCds, symmetricColumns(matrix(out["dVds"]), D), kRel, kAbs, name + " dVds");

    REQUIRE(g.dMdp.rows() == E);
    REQUIRE(g.dSdp.rows() == E * E);
    REQUIRE(g.dCdp.rows() == D * E);
    REQUIRE(g.dMdp.cols() == nh + n * D + n * E);
    const auto hypCols = [&](const Mat& d) { return Mat(d.leftCols(nh)); };
    const auto inputCols = [&](const Mat& d) { return Mat(d.middleCols(nh, n * D)); };
    const auto targetCols = [&](const Mat& d) { return Mat(d.rightCols(n * E)); };
    requireClose(hypCols(g.dMdp), matrix(out["dMdX"]), kRel, kAbs, name + " dMdX");
    requireClose(hypCols(g.dSdp), matrix(out["dSdX"]), kRel, kAbs, name + " dSdX");
    requireClose(hypCols(g.dCdp), matrix(out["dVdX"]), kRel, kAbs, name + " dVdX");
    requireClose(inputCols(g.dMdp), matrix(out["dMdi"]), kRel, kAbs, name + " dMdi");
    requireClose(inputCols(g.dSdp), matrix(out["dSdi"]), kRel, kAbs, name + " dSdi");
    requireClose(inputCols(g.dCdp), matrix(out["dVdi"]), kRel, kAbs, name + " dVdi");
    requireClose(targetCols(g.dMdp), matrix(out["dMdt"]), kRel, kAbs, name + " dMdt");
    requireClose(targetCols(g.dSdp), matrix(out["dSdt"]), kRel, kAbs, name + " dSdt");
    requireClose(targetCols(g.dCdp), matrix(out["dVdt"]), kRel, kAbs, name + " dVdt");
  }
}

TEST_CASE("mean-only GP values agree with the plain predictor", "[gp][gp2d]") {
  Rng rng(11);
  const GpModel model = randomModel(rng, 3, 2, 9);
  const Vec m = 0.3 * rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.4);
  const GaussianMap g = meanGpPredictWithParameterDerivatives(model, m, s);
  const GaussianMap plain = gpPredict(model, GpKind::MeanOnly, m, s);
  requireClose(g.M, plain.M, 1e-13, 1e-15, "M");
  requireClose(g.S, plain.S, 1e-13, 1e-15, "S");
  requireClose(g.C, plain.C, 1e-13, 1e-15, "C");
}

TEST_CASE("mean-only GP parameter derivatives match finite differences", "[gp][gp2d][fd]") {
  struct Shape {
    Index D, E, n;
  };
  // Every hyper-parameter (length-scales, signal and noise), input and target is perturbed.
  for (const Shape sh : {Shape{1, 1, 4}, Shape{2, 3, 6}, Shape{4, 2, 10}}) {
    Rng rng(100 + static_cast<std::uint64_t>(sh.D * 10 + sh.E));
    const GpModel model = randomModel(rng, sh.D, sh.E, sh.n);
    const Vec m = 0.5 * rng.normalVector(sh.D);
    const Mat s = rng.spdMatrix(sh.D, 0.5);
    const BlockFunction f = [&](const Vec& mm, const Mat& ss, const Vec& p, bool derivs) {
      const GpModel gp = unpackModel(p, sh.D, sh.E, sh.n);
      return derivs ? meanGpPredictWithParameterDerivatives(gp, mm, ss)
                    : gpPredict(gp, GpKind::MeanOnly, mm, ss);
    };
    // Step 1e-5 balances truncation and rounding (S = F - M M' cancels, leaving noise of a few
    // 1e-14 that central differences turn into ~1e-9); errors are relative to
    // max(|analytic|, |numeric|, 1e-3 max(1, max |analytic|)) (see maxScaledError).
    const auto entries = checkBlockGradients(f, m, s, packModel(model), 1e-5, 1e-3);
    REQUIRE(entries.size() == 9);
    for (const auto& e : entries) {
      INFO("D=" << sh.D << " E=" << sh.E << " n=" << sh.n << " " << e.name << ": " << e.error);
      CHECK(e.error < 1e-5);
    }
  }
}

TEST_CASE("mean-only GP parameter derivatives reject invalid arguments", "[gp][gp2d][invalid]") {
  Rng rng(5);
  const GpModel model = randomModel(rng, 2, 1, 5);
  const Vec m = Vec::Zero(2);
  const Mat s = 0.1 * Mat::Identity(2, 2);
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(model, Vec::Zero(3), Mat::Identity(3, 3)),
                  InvalidArgument);
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(model, m, Mat::Identity(3, 3)),
                  InvalidArgument);
  Mat asym = s;
  asym(0, 1) = 0.05;
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(model, m, asym), InvalidArgument);
  Mat indefinite = s;
  indefinite(0, 0) = -1.0;
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(model, m, indefinite), NumericalError);
  Vec nanMean = m;
  nanMean(1) = std::nan("");
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(model, nanMean, s), InvalidArgument);
  GpModel bad = model;
  bad.targets.conservativeResize(4, 1);
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(bad, m, s), InvalidArgument);
  bad = model;
  bad.hyp(0, 0) = std::nan("");
  CHECK_THROWS_AS(meanGpPredictWithParameterDerivatives(bad, m, s), InvalidArgument);
}

TEST_CASE("mean-only GP values and parameter derivatives stay right at extreme length-scales",
          "[gp][gp2d][fd][stable]") {
  // Length-scales an unconstrained policy search can reach (log ell from -81.5 to 43.8, seen in
  // a cart-pole optimisation without max_step), per input and output at random, with the input
  // distribution within a length-scale of a centre ("near") or anywhere ("far"). Where the
  // kernel's squared distances or the pair terms were expanded, these cases gave NaN or finite
  // but wrong derivatives (dM/dlog ell of 1e19 to 1e55 where central differences give 0.1) and
  // wrong values. Every value and derivative must be finite and match central differences of
  // the plain prediction (all hyper-parameters and targets; the inputs along length-scales of
  // at least 0.01, where a step of 1e-5 resolves the kernel).
  Rng rng(7);
  const double logElls[] = {-81.5, -40, -20, -8, -2, 0, 3, 20, 43.8};
  const Index D = 3, E = 2, n = 6;
  const Index nh = (D + 2) * E;
  const auto outputs = [](const GaussianMap& q) {
    Vec o(q.M.size() + q.S.size() + q.C.size());
    o << q.M, vec(q.S), vec(q.C);
    return o;
  };
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    GpModel model;
    model.inputs = rng.normalMatrix(n, D);
    model.targets = rng.normalMatrix(n, E);
    model.hyp.resize(D + 2, E);
    for (Index a = 0; a < E; ++a) {
      for (Index d = 0; d < D; ++d) model.hyp(d, a) = logElls[static_cast<int>(rng.uniform(0, 9))];
      model.hyp(D, a) = 0.2;
      model.hyp(D + 1, a) = std::log(0.3);
    }
    const bool near = k % 2 == 0;
    Vec m = near ? Vec(model.inputs.row(0).transpose()) : Vec(0.5 * rng.normalVector(D));
    Mat s = 0.01 * Mat::Identity(D, D);
    Vec shortest(D);
    for (Index d = 0; d < D; ++d) {
      shortest(d) = std::exp(std::min(model.hyp(d, 0), model.hyp(d, 1)));
      if (near && shortest(d) < 1) {
        m(d) += 0.3 * shortest(d);
        s(d, d) = 0.25 * shortest(d) * shortest(d);
      }
    }
    INFO("case " << k << (near ? " (near)" : " (far)") << ", log ell by output:\n" << model.hyp.topRows(D));
    const GaussianMap g = meanGpPredictWithParameterDerivatives(model, m, s);
    REQUIRE(g.M.allFinite());
    REQUIRE(g.S.allFinite());
    REQUIRE(g.dMdp.allFinite());
    REQUIRE(g.dSdp.allFinite());
    REQUIRE(g.dCdp.allFinite());
    const Vec base = outputs(g);
    REQUIRE((base - outputs(gpPredict(model, GpKind::MeanOnly, m, s))).cwiseAbs().maxCoeff() <=
            1e-12 * std::max(1.0, base.cwiseAbs().maxCoeff()));
    const Vec p0 = packModel(model);
    for (Index col = 0; col < p0.size(); ++col) {
      if (col >= nh && col < nh + n * D && shortest((col - nh) / n) < 1e-2) continue;
      const double h = 1e-5;
      Vec up = p0, down = p0;
      up(col) += h;
      down(col) -= h;
      const Vec numeric = (outputs(gpPredict(unpackModel(up, D, E, n), GpKind::MeanOnly, m, s)) -
                           outputs(gpPredict(unpackModel(down, D, E, n), GpKind::MeanOnly, m, s))) /
                          (2.0 * h);
      Vec analytic(base.size());
      analytic << g.dMdp.col(col), g.dSdp.col(col), g.dCdp.col(col);
      const double scale = std::max({analytic.cwiseAbs().maxCoeff(), numeric.cwiseAbs().maxCoeff(),
                                     1e-3 * base.cwiseAbs().maxCoeff(), 1e-300});
      const double error = (analytic - numeric).cwiseAbs().maxCoeff() / scale;
      worst = std::max(worst, error);
      INFO("column " << col);
      CHECK(error < 1e-4);
    }
  }
  INFO("largest scaled error " << worst);
  CHECK(worst < 1e-4);
}
