// Blocks of this module for the finite-difference contract (filled in with the module).
#include "contract/blocks.hpp"

namespace pilco::test {

std::vector<BlockCase> propagationBlocks() { return {}; }

}  // namespace pilco::test
