#pragma once
// The derivative contract: every differentiable block of the library, seen as a function of
// (m, s, p), is listed here by its module's test code, and one test compares all its
// derivative blocks with central finite differences at random points.
#include <string>
#include <vector>

#include "pilco/core/gradient_check.hpp"

namespace pilco::test {

struct BlockCase {
  std::string name;
  BlockFunction eval;  ///< fills M, S, C (a cost: M = [L], S = [[V]], C) and, with derivs, all derivatives
  Vec m;
  Mat s;
  Vec p;               ///< empty when the block has no parameters
  double tolerance = 1e-6;  ///< max scaled error allowed (central differences, step 3e-5)
};

// One list per module, each defined in blocks_<module>.cpp next to this file.
std::vector<BlockCase> momentBlocks();
std::vector<BlockCase> costBlocks();
std::vector<BlockCase> gpBlocks();
std::vector<BlockCase> policyBlocks();
std::vector<BlockCase> propagationBlocks();

/// Every module's blocks, in the order above.
std::vector<BlockCase> allBlocks();

}  // namespace pilco::test
