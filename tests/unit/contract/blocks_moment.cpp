// Blocks of the moments module for the finite-difference contract: gTrig, gSin and gSat at
// random Gaussian inputs (seeded), including repeated indices.
#include "contract/blocks.hpp"

#include "pilco/core/random.hpp"
#include "pilco/moments/saturation.hpp"
#include "pilco/moments/trig.hpp"

namespace pilco::test {
namespace {

Derivatives wanted(bool d) { return d ? Derivatives::Input : Derivatives::None; }

BlockCase trigCase(const std::string& name, Rng& rng, Index dim, std::vector<Index> angles,
                   Vec scale) {
  BlockFunction f = [angles, scale](const Vec& m, const Mat& s, const Vec&, bool d) {
    return trigAugment(m, s, angles, scale, wanted(d));
  };
  return {name, f, rng.normalVector(dim), rng.spdMatrix(dim, 0.5), Vec()};
}

BlockCase sinCase(const std::string& name, Rng& rng, Index dim, std::vector<Index> indices,
                  Vec scale) {
  BlockFunction f = [indices, scale](const Vec& m, const Mat& s, const Vec&, bool d) {
    return sineMoments(m, s, indices, scale, wanted(d));
  };
  return {name, f, rng.normalVector(dim), rng.spdMatrix(dim, 0.5), Vec()};
}

BlockCase satCase(const std::string& name, Rng& rng, Index dim, std::vector<Index> indices,
                  Vec maxU) {
  BlockFunction f = [indices, maxU](const Vec& m, const Mat& s, const Vec&, bool d) {
    return saturate(m, s, indices, maxU, wanted(d));
  };
  return {name, f, rng.normalVector(dim), rng.spdMatrix(dim, 0.5), Vec()};
}

}  // namespace

std::vector<BlockCase> momentBlocks() {
  Rng rng(20240611);
  std::vector<BlockCase> out;
  out.push_back(trigCase("gTrig D3 one angle", rng, 3, {2}, Vec()));
  out.push_back(trigCase("gTrig D5 three angles, scaled", rng, 5, {0, 3, 4},
                         (Vec(3) << 1.0, 2.0, 0.5).finished()));
  out.push_back(trigCase("gTrig D2 repeated angle", rng, 2, {1, 1}, Vec()));
  out.push_back(sinCase("gSin D4 two indices, scaled", rng, 4, {0, 2},
                        (Vec(2) << 1.0, 3.0).finished()));
  out.push_back(sinCase("gSin D3 repeated index", rng, 3, {1, 1, 0}, Vec()));
  out.push_back(satCase("gSat D2 one control", rng, 2, {1}, Vec::Constant(1, 10.0)));
  out.push_back(satCase("gSat D5 three controls", rng, 5, {1, 2, 4},
                        (Vec(3) << 10.0, 2.5, 5.0).finished()));
  out.push_back(satCase("gSat D3 repeated index", rng, 3, {0, 0}, (Vec(2) << 2.0, 1.0).finished()));
  return out;
}

}  // namespace pilco::test
