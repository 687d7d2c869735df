#pragma once
// How an optimisation ended: Ipopt's return statuses and the project's own stopping rules, as
// one type. Files and logs carry the names ("Solve_Succeeded", ...), code compares the values.
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace pilco {

enum class OptimiserStatus {
  // Ipopt's return statuses
  SolveSucceeded,
  SolvedToAcceptableLevel,
  InfeasibleProblemDetected,
  SearchDirectionBecomesTooSmall,
  DivergingIterates,
  UserRequestedStop,
  FeasiblePointFound,
  MaximumIterationsExceeded,
  RestorationFailed,
  ErrorInStepComputation,
  MaximumCpuTimeExceeded,
  NotEnoughDegreesOfFreedom,
  InvalidProblemDefinition,
  InvalidOption,
  InvalidNumberDetected,
  UnrecoverableException,
  NonIpoptExceptionThrown,
  InsufficientMemory,
  InternalError,
  UnknownStatus,
  // The optimiser's own limits (opt/minimise)
  MaximumEvaluationsExceeded,  ///< MinimiseSettings::maxEvaluations reached
  LineSearchStalled,           ///< one iteration used maxEvaluationsPerIteration
  StoppedByCaller,             ///< the progress callback asked to stop
  // The stopping rules and outcomes of policy learning and GP training
  Stalled,                    ///< the relative improvement over a window fell below the tolerance
  TimeLimit,                  ///< the wall-time cap was reached
  StartPointFailed,           ///< the start could not be evaluated; the start is the result
  StartPointNotFactorisable,  ///< a FITC start whose matrices cannot be factorised
  TrainingFailed,             ///< no training took place (the start hyper-parameters are kept)
  Failed,                     ///< the search threw a numerical error; the start is kept
};

/// The status's name as files and logs show it, e.g. "Maximum_Iterations_Exceeded".
[[nodiscard]] std::string_view statusName(OptimiserStatus status);

/// The status of a name (std::nullopt for a name that is none).
[[nodiscard]] std::optional<OptimiserStatus> parseOptimiserStatus(std::string_view name);

/// Solve_Succeeded or Solved_To_Acceptable_Level.
[[nodiscard]] bool converged(OptimiserStatus status);

/// statusName as a std::string, for messages.
[[nodiscard]] std::string statusText(OptimiserStatus status);
std::ostream& operator<<(std::ostream& out, OptimiserStatus status);

}  // namespace pilco
