// GP predictions at uncertain inputs for the finite-difference contract.
#include <memory>

#include "contract/blocks.hpp"
#include "gp/gp_fixtures.hpp"
#include "pilco/gp/moment_matching.hpp"

namespace pilco::test {

namespace {

BlockCase gpBlock(const std::string& name, const GpModel& model, GpKind kind, Rng& rng) {
  auto gp = std::make_shared<GpPredictor>(model, kind);
  BlockCase b;
  b.name = name;
  b.m = rng.normalVector(model.inputDim()) * 0.5;
  b.s = rng.spdMatrix(model.inputDim(), 0.2);
  // S = E[f f'] - M M' cancels, and its rounding noise over the step bounds what a central
  // difference of S can resolve: 3.3e-7 of dS/ds in the D = 3 block with AVX2/FMA, 2.4e-6 in a
  // build without them (std::exp, no fused multiply-add; measured). A wrong derivative term
  // shows as 1e-3 and more.
  b.tolerance = 1e-5;
  b.eval = [gp](const Vec& m, const Mat& s, const Vec&, bool d) {
    return gp->predict(m, s, d ? Derivatives::Input : Derivatives::None);
  };
  return b;
}

}  // namespace

std::vector<BlockCase> gpBlocks() {
  Rng rng(2024);
  std::vector<BlockCase> out;
  out.push_back(gpBlock("gp0 full GP (D=3, E=2, n=20)", randomGpModel(rng, 20, 3, 2), GpKind::Full, rng));
  out.push_back(gpBlock("gp0 full GP (D=6, E=4, n=30)", randomGpModel(rng, 30, 6, 4), GpKind::Full, rng));
  out.push_back(gpBlock("gp1 FITC shared inducing (D=3, E=2, n=30, np=8)", randomGpModel(rng, 30, 3, 2, 8), GpKind::Sparse, rng));
  out.push_back(gpBlock("gp1 FITC inducing per output (D=4, E=3, n=30, np=6)", randomGpModel(rng, 30, 4, 3, 6, true), GpKind::Sparse, rng));
  out.push_back(gpBlock("gp2 mean-only GP (D=4, E=2, n=15)", randomGpModel(rng, 15, 4, 2), GpKind::MeanOnly, rng));
  return out;
}

}  // namespace pilco::test
