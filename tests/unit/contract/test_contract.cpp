// One finite-difference contract over every registered block (see blocks.hpp), and a proof
// that the check catches a wrong derivative.
#include <catch2/catch.hpp>

#include "contract/blocks.hpp"
#include "pilco/core/random.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

constexpr double kStep = 3e-5;


void requireGradientsMatch(const BlockCase& block) {
  // Step 3e-5: the GP moments carry rounding noise of ~1e-12 (cancellation in E[ff] - M M'),
  // which a central difference divides by the step; truncation error grows with its square.
  // Near the cube root of the noise both stay well below the tolerance (at 1e-5 the noise of
  // a GP with larger weights already reaches 3e-6, at 2e-6 1e-5).
  const auto entries = checkBlockGradients(block.eval, block.m, block.s, block.p, kStep);
  REQUIRE(!entries.empty());
  for (const auto& e : entries) {
    INFO(block.name << " " << e.name << ": max scaled error " << e.error);
    CHECK(e.error <= block.tolerance);
  }
}

}  // namespace

TEST_CASE("finite-difference contract: every block's analytic derivatives match", "[contract][fd]") {
  const auto blocks = allBlocks();
  REQUIRE(blocks.size() >= 10);
  for (const auto& block : blocks) {
    SECTION(block.name) { requireGradientsMatch(block); }
  }
}

TEST_CASE("finite-difference contract: a deliberately wrong derivative is caught", "[contract][fd]") {
  const auto blocks = allBlocks();
  REQUIRE(!blocks.empty());
  for (const auto& block : blocks) {
    // Perturb one entry of each derivative block in turn; the check must flag that block.
    for (int target = 0; target < 3; ++target) {
      BlockFunction wrong = [&, target](const Vec& m, const Mat& s, const Vec& p, bool d) {
        GaussianMap g = block.eval(m, s, p, d);
        if (d) {
          Mat* blk[3] = {&g.dMdm, &g.dSds, &g.dCdm};
          if (blk[target]->size() > 0) (*blk[target])(0, 0) += 1e-3 + 0.1 * std::abs((*blk[target])(0, 0));
        }
        return g;
      };
      const GaussianMap probe = block.eval(block.m, block.s, block.p, true);
      const Mat* blk[3] = {&probe.dMdm, &probe.dSds, &probe.dCdm};
      if (blk[target]->size() == 0) continue;
      const char* names[3] = {"dMdm", "dSds", "dCdm"};
      const auto entries = checkBlockGradients(wrong, block.m, block.s, block.p, kStep);
      bool flagged = false;
      for (const auto& e : entries) {
        if (e.name == names[target] && e.error > block.tolerance) flagged = true;
      }
      INFO(block.name << ": corrupted " << names[target]);
      CHECK(flagged);
    }
  }
}
