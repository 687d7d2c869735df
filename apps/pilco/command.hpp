#pragma once
// What every subcommand file provides: a setup function that registers the CLI11 subcommand
// (with its options struct captured) and returns how to run it. main() parses the command
// line, then runs the one subcommand that was given and maps exceptions to exit codes.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace pilco::app {

/// Exit codes of the pilco program (also listed in `pilco --help`).
enum ExitCode : int {
  kSuccess = 0,       ///< the command did what was asked
  kFailure = 1,       ///< a check failed, or an unexpected error
  kUsage = 2,         ///< bad command line or bad input (pilco::InvalidArgument)
  kWaitingForTrial = 3,  ///< pilco run: an external system's trial is to be recorded by hand
  kNumerical = 4,     ///< a computation failed numerically (pilco::NumericalError)
  kInterrupted = 130, ///< stopped by Ctrl-C after saving (as shells report SIGINT)
};

struct Command {
  CLI::App* app = nullptr;   ///< the registered subcommand, owned by the parent CLI::App
  std::function<int()> run;  ///< runs it with the parsed options; returns the exit code
};

// One per file, in the order they appear in `pilco --help`.
Command setupCheck(CLI::App& parent);
Command setupList(CLI::App& parent);
Command setupSchema(CLI::App& parent);
Command setupRollout(CLI::App& parent);
Command setupTrain(CLI::App& parent);
Command setupPredict(CLI::App& parent);
Command setupLearn(CLI::App& parent);
Command setupEvaluate(CLI::App& parent);
Command setupRun(CLI::App& parent);
Command setupReport(CLI::App& parent);
Command setupSweep(CLI::App& parent);
Command setupSummary(CLI::App& parent);
Command setupExport(CLI::App& parent);
Command setupAct(CLI::App& parent);
Command setupCheckGradients(CLI::App& parent);

}  // namespace pilco::app
