// Blocks of this module for the finite-difference contract (filled in with the module).
#include "contract/blocks.hpp"

namespace pilco::test {

std::vector<BlockCase> momentBlocks() { return {}; }

}  // namespace pilco::test
