#pragma once
// What many runs say together (`pilco summary`): per configuration, the success rate with its
// 95% Wilson interval, the median and quartiles of the first solved trial and of the
// interaction time up to it, the wall time and the final real cost.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

/// One run folder's outcome.
struct RunOutcome {
  std::filesystem::path folder;
  /// What runs are grouped by: the folder's name without "-seed<N>" (sweep jobs, default run
  /// folders), else the scenario's name and the run's --set overrides.
  std::string configuration;
  std::uint64_t seed = 0;
  Index trials = 0;
  bool finished = false;             ///< every iteration ran, or it stopped when solved
  std::optional<Index> firstSolved;  ///< the first solved trial
  double interactionSeconds = 0;     ///< experience up to and including the first solved trial (NaN: none)
  double wallSeconds = 0;            ///< training, learning and rollouts, summed over the trials
  double finalRealCost = 0;          ///< of the last trial (NaN: no trial)
};

/// Reads run.yaml, scenario.yaml and trials.csv of a run folder. Throws InvalidArgument or
/// IoError naming the file.
[[nodiscard]] RunOutcome readRunOutcome(const std::filesystem::path& folder);

/// The run folders in `path`: itself when it holds run.yaml, else the run folders directly in
/// it or in its runs/ (a sweep folder). Sorted by path.
[[nodiscard]] std::vector<std::filesystem::path> runFoldersIn(const std::filesystem::path& path);

struct Spread {
  double median = 0, lower = 0, upper = 0;  ///< NaN without values
};

/// Median and quartiles, linear between order statistics (R's type 7).
[[nodiscard]] Spread spreadOf(std::vector<double> values);
[[nodiscard]] double quantile(std::vector<double> values, double q);

/// The 95% Wilson score interval of `successes` out of `n` ({0, 1} for n = 0).
[[nodiscard]] std::pair<double, double> wilsonInterval(Index successes, Index n);

struct ConfigurationSummary {
  std::string configuration;
  Index runs = 0, counted = 0, solved = 0;  ///< counted: finished or solved (a run still going is not a failure)
  double successRate = 0, successLow = 0, successHigh = 0;
  Spread firstSolved, interactionSeconds;  ///< over the solved runs
  Spread wallSeconds, finalRealCost;       ///< over all runs
};

/// Per configuration, in the order they first appear.
[[nodiscard]] std::vector<ConfigurationSummary> summarise(const std::vector<RunOutcome>& runs);

/// The summaries as CSV (a header, one row per configuration; empty fields where nothing applies).
[[nodiscard]] std::string summaryCsv(const std::vector<ConfigurationSummary>& summaries);

}  // namespace pilco
