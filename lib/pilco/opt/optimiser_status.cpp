#include "pilco/opt/optimiser_status.hpp"

#include <array>
#include <ostream>
#include <utility>

namespace pilco {
namespace {

using Named = std::pair<OptimiserStatus, std::string_view>;
using S = OptimiserStatus;
constexpr std::array<Named, 29> kNames = {{
    {S::SolveSucceeded, "Solve_Succeeded"},
    {S::SolvedToAcceptableLevel, "Solved_To_Acceptable_Level"},
    {S::InfeasibleProblemDetected, "Infeasible_Problem_Detected"},
    {S::SearchDirectionBecomesTooSmall, "Search_Direction_Becomes_Too_Small"},
    {S::DivergingIterates, "Diverging_Iterates"},
    {S::UserRequestedStop, "User_Requested_Stop"},
    {S::FeasiblePointFound, "Feasible_Point_Found"},
    {S::MaximumIterationsExceeded, "Maximum_Iterations_Exceeded"},
    {S::RestorationFailed, "Restoration_Failed"},
    {S::ErrorInStepComputation, "Error_In_Step_Computation"},
    {S::MaximumCpuTimeExceeded, "Maximum_CpuTime_Exceeded"},
    {S::NotEnoughDegreesOfFreedom, "Not_Enough_Degrees_Of_Freedom"},
    {S::InvalidProblemDefinition, "Invalid_Problem_Definition"},
    {S::InvalidOption, "Invalid_Option"},
    {S::InvalidNumberDetected, "Invalid_Number_Detected"},
    {S::UnrecoverableException, "Unrecoverable_Exception"},
    {S::NonIpoptExceptionThrown, "NonIpopt_Exception_Thrown"},
    {S::InsufficientMemory, "Insufficient_Memory"},
    {S::InternalError, "Internal_Error"},
    {S::UnknownStatus, "Unknown_Status"},
    {S::MaximumEvaluationsExceeded, "Maximum_Evaluations_Exceeded"},
    {S::LineSearchStalled, "Line_Search_Stalled"},
    {S::StoppedByCaller, "Stopped_By_Caller"},
    {S::Stalled, "Stalled"},
    {S::TimeLimit, "Time_Limit"},
    {S::StartPointFailed, "Start_Point_Failed"},
    {S::StartPointNotFactorisable, "Start_Point_Not_Factorisable"},
    {S::TrainingFailed, "Training_Failed"},
    {S::Failed, "Failed"},
}};

}  // namespace

std::string_view statusName(OptimiserStatus status) {
  for (const auto& [s, name] : kNames)
    if (s == status) return name;
  return "Unknown_Status";
}

std::optional<OptimiserStatus> parseOptimiserStatus(std::string_view name) {
  for (const auto& [s, n] : kNames)
    if (n == name) return s;
  return std::nullopt;
}

bool converged(OptimiserStatus status) {
  return status == OptimiserStatus::SolveSucceeded || status == OptimiserStatus::SolvedToAcceptableLevel;
}

std::string statusText(OptimiserStatus status) { return std::string(statusName(status)); }

std::ostream& operator<<(std::ostream& out, OptimiserStatus status) { return out << statusName(status); }

}  // namespace pilco
