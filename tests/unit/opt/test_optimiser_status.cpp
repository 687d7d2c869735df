// Optimiser statuses: one name each, read back to the same status.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "pilco/opt/optimiser_status.hpp"

using namespace pilco;

TEST_CASE("every optimiser status has its own name, which reads back as that status", "[opt][status]") {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(OptimiserStatus::Failed); ++k) {
    const auto status = static_cast<OptimiserStatus>(k);
    const std::string name = statusText(status);
    INFO(k << " " << name);
    CHECK(names.insert(name).second);
    REQUIRE(parseOptimiserStatus(name).has_value());
    CHECK(*parseOptimiserStatus(name) == status);
  }
  CHECK(statusName(OptimiserStatus::MaximumIterationsExceeded) == "Maximum_Iterations_Exceeded");
  CHECK(statusName(OptimiserStatus::StartPointFailed) == "Start_Point_Failed");
  CHECK_FALSE(parseOptimiserStatus("Solve Succeeded").has_value());
  CHECK_FALSE(parseOptimiserStatus("").has_value());
}

TEST_CASE("only Ipopt's two success statuses count as converged", "[opt][status]") {
  for (int k = 0; k <= static_cast<int>(OptimiserStatus::Failed); ++k) {
    const auto status = static_cast<OptimiserStatus>(k);
    INFO(statusName(status));
    CHECK(converged(status) == (status == OptimiserStatus::SolveSucceeded ||
                                status == OptimiserStatus::SolvedToAcceptableLevel));
  }
}
