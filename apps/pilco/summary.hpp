#pragma once
// The summary table of `pilco summary`, also printed by `pilco sweep` when its jobs are done.
#include <string>
#include <vector>

#include "pilco/sweep/run_statistics.hpp"

namespace pilco::app {

/// The summaries of the run folders in `folders` (run or sweep folders).
std::vector<ConfigurationSummary> summariseFolders(const std::vector<std::string>& folders);

/// One line per configuration on stdout.
void printSummaryTable(const std::vector<ConfigurationSummary>& summaries);

}  // namespace pilco::app
