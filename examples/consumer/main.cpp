// Uses the installed pilco library: loads a scenario, applies its initial (random) policy to
// the plant for one trial, and prints the trial's real cost and whether it solved the task.
#include <cstdio>
#include <exception>

#include "pilco/learn/learning_run.hpp"
#include "pilco/learn/trial_outcome.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/scenario/trajectory.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: pilco_consumer SCENARIO.yaml\n");
    return 2;
  }
  try {
    const pilco::Scenario scenario = pilco::loadScenario(argv[1]);
    pilco::RolloutRequest request;
    request.seed = scenario.seed;
    request.horizon = scenario.learning.horizon;
    request.policy = pilco::initialPolicy(scenario, scenario.seed);
    const pilco::ScenarioRollout trial = pilco::runScenarioRollout(scenario, request);
    const pilco::TrialOutcome outcome = pilco::assessTrial(pilco::trialScoring(scenario), trial);
    std::printf("%s: %zu state variables; the initial policy's trial: real cost %.6g over %ld steps, %s\n",
                scenario.name.c_str(), scenario.predicted.size(), outcome.realCost,
                static_cast<long>(outcome.steps), outcome.solved ? "solved" : "not solved");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pilco_consumer: %s\n", e.what());
    return 1;
  }
}
