#pragma once
// Sweep files: many runs from one declaration, expanded into jobs with stable, readable names.
//
//   # pilco sweep
//   scenarios: [../configs/pendulum.yaml]     # paths relative to the sweep file
//   seeds: [1, 2, 3]                          # or {from: 1, to: 10}
//   set: {learning.optimiser.max_iterations: 50}    # overrides every job gets (optional)
//   grid:                                     # every combination of these (optional)
//     learning.horizon: [30, 40]
//     learning.optimiser.fresh_starts: [0, 2]
//   variants:                                 # or/and: named sets of overrides (optional)
//     - {name: short, set: {learning.horizon: 20}}
//   iterations: 10                            # pilco run --iterations (optional)
//   stop_when_solved: true                    # (optional, default false)
//
// One job per scenario x (grid combination or variant) x seed, named
// "<scenario name>[-<last key>-<value>...|-<variant>]-seed<N>", e.g. "pendulum-horizon-30-seed1".
// Every job's scenario is loaded with its overrides before anything runs, so an unknown path
// or a bad value is an error naming the sweep file and the job.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pilco/core/shell_quote.hpp"
#include "pilco/core/types.hpp"

namespace pilco {

namespace spec {
struct Node;
}

struct SweepJob {
  std::string name;           ///< unique within the sweep; also its run folder's name
  std::string configuration;  ///< the name without the seed: what the summary groups by
  std::filesystem::path scenario;  ///< absolute
  std::uint64_t seed = 1;
  std::vector<std::string> overrides;  ///< PATH=VALUE, the sweep's `set` first
};

struct SweepPlan {
  std::filesystem::path source;  ///< the sweep file
  std::string text;              ///< its contents (a sweep folder keeps them to refuse another sweep)
  std::vector<SweepJob> jobs;
  Index iterations = 0;  ///< 0: each scenario's learning.iterations
  bool stopWhenSolved = false;
};

/// What a sweep file may contain: the one description that reads it (spec::validate) and gives
/// its JSON Schema.
[[nodiscard]] const spec::Node& sweepSpec();
/// The JSON Schema of sweep files (schemas/sweep.schema.json), from sweepSpec().
[[nodiscard]] std::string sweepJsonSchema();

/// Reads, expands and checks a sweep file. Throws InvalidArgument (spec::InputError) naming the
/// file, the line and the field (what sweepSpec() refuses: unknown fields, wrong types, empty
/// lists; then a seed twice, duplicate job names, scenarios that do not load with their
/// overrides).
[[nodiscard]] SweepPlan readSweepPlan(const std::filesystem::path& path);

/// The shell command of a job: `pilco run` into `folder/runs/<name>` with --continue, so that a
/// job run again resumes (or skips) its run; its output goes to `folder/logs/<name>.{out,err}`.
[[nodiscard]] std::string jobCommand(const SweepPlan& plan, const SweepJob& job,
                                     const std::filesystem::path& pilco, const std::filesystem::path& folder);

/// A Slurm batch script that runs job k (1-based, the line of jobs.txt) as array task k, with
/// `cpus` CPUs per task (the job's threads, from SLURM_CPUS_PER_TASK).
[[nodiscard]] std::string slurmScript(const SweepPlan& plan, const std::filesystem::path& folder, int cpus);

}  // namespace pilco
