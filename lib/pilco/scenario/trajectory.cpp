#include "pilco/scenario/trajectory.hpp"

#include <algorithm>

#include "pilco/core/error.hpp"
#include "pilco/scenario/spec.hpp"

namespace pilco {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

enum Stream : std::uint64_t { kStartStream = 1, kNoiseStream = 2, kActionStream = 3 };

}  // namespace

Rng streamRng(std::uint64_t seed, std::uint64_t stream) {
  return Rng(splitmix64(splitmix64(seed) ^ splitmix64(stream)));
}

ScenarioRollout runScenarioRollout(const Scenario& sc, const RolloutRequest& request) {
  const Index nOde = static_cast<Index>(sc.odeStates.size());
  const Index nu = sc.controlDim();
  ScenarioRollout result;
  result.seed = request.seed;
  if (request.start) {
    if (request.start->size() != nOde) {
      throw InvalidArgument("the start state has " + std::to_string(request.start->size()) +
                            " entries, but the " + sc.plantType + " plant has " +
                            std::to_string(nOde) + " ODE states");
    }
    result.start = *request.start;
  } else {
    Rng startRng = streamRng(request.seed, kStartStream);
    result.start = sc.startMean + sc.startStd.cwiseProduct(startRng.normalVector(nOde));
  }

  Controller controller;
  auto actionRng = std::make_shared<Rng>(streamRng(request.seed, kActionStream));
  if (request.actions) {
    if (request.actions->cols() != nu || request.actions->rows() < request.horizon) {
      throw InvalidArgument("the action sequence must have " + std::to_string(request.horizon) +
                            " rows of " + std::to_string(nu) + " controls");
    }
    const Mat actions = *request.actions;
    controller = [actions](const Vec&, Index t) -> Vec { return actions.row(t).transpose(); };
    result.actionSource = "replayed";
  } else if (request.policy) {
    std::shared_ptr<const Policy> policy(request.policy->clone());
    controller = [&sc, policy](const Vec& observed, Index) -> Vec {
      return policy->control(policyInput(sc, observed));
    };
    result.actionSource = "policy " + request.policySource;
  } else {
    const Vec maxU = sc.learning.randomActionScale * sc.maxControl;
    controller = [maxU, actionRng](const Vec&, Index) -> Vec {
      Vec u(maxU.size());
      for (Index i = 0; i < u.size(); ++i) u(i) = actionRng->uniform(-maxU(i), maxU(i));
      return u;
    };
    result.actionSource = "random";
  }

  if (request.beforeStep) {
    controller = [inner = std::move(controller), before = request.beforeStep](const Vec& observed, Index t) {
      before(t);
      return inner(observed, t);
    };
  }

  RolloutSettings settings = buildRolloutSettings(sc);
  settings.horizon = request.horizon;
  if (!request.noise) settings.noiseCovariance = Mat();
  const std::shared_ptr<const Cost> cost = buildCost(sc);
  const StateCost stateCost = buildStateCost(sc, cost);
  Rng noiseRng = streamRng(request.seed, kNoiseStream);
  const Simulator simulator = buildSimulator(sc);
  result.rollout = rollout(simulator, result.start, controller, settings, noiseRng, stateCost);
  result.startCost = Vec::Constant(1, stateCost(result.rollout.latent.row(0).transpose()));
  return result;
}

TrajectoryTable trajectoryTable(const Scenario& sc, const ScenarioRollout& result) {
  const Rollout& r = result.rollout;
  const Index steps = r.steps;
  const Index nFull = static_cast<Index>(sc.fullStates.size());
  const Index nu = sc.controlDim();
  TrajectoryTable table;
  table.comments = {
      "pilco rollout of scenario '" + sc.name + "' (" + sc.source + ")",
      "seed " + std::to_string(result.seed) + ", actions: " + result.actionSource + ", steps: " +
          std::to_string(steps) + (r.stoppedByConstraint ? " (stopped by a state constraint: " + r.constraintViolation + ")" : "") +
          (r.failure.empty() ? "" : " (stopped by a numerical failure at " + r.failure + ")"),
      "row t: observed and latent state at time t, the action applied from t to t+1 (0 in the "
      "last row), the cost of the latent state"};
  table.columns = {"step", "time"};
  for (const auto& n : sc.fullStates) table.columns.push_back(n);
  for (const auto& n : sc.controls) table.columns.push_back(n);
  for (const auto& n : sc.fullStates) table.columns.push_back("latent." + n);
  table.columns.push_back("cost");
  table.values.resize(steps + 1, static_cast<Index>(table.columns.size()));
  for (Index t = 0; t <= steps; ++t) {
    Index c = 0;
    table.values(t, c++) = static_cast<double>(t);
    table.values(t, c++) = static_cast<double>(t) * sc.simulator.dt;
    table.values.row(t).segment(c, nFull) = r.observed.row(t);
    c += nFull;
    table.values.row(t).segment(c, nu) =
        t < steps ? RowVec(r.actions.row(t)) : RowVec(RowVec::Zero(nu));
    c += nu;
    table.values.row(t).segment(c, nFull) = r.latent.row(t);
    c += nFull;
    table.values(t, c) = t == 0 ? result.startCost(0) : r.cost(t - 1);
  }
  return table;
}

Mat actionSequence(const Scenario& sc, const TrajectoryTable& table, const std::string& source,
                   Index horizon) {
  const Index nu = sc.controlDim();
  Mat actions(horizon, nu);
  for (Index j = 0; j < nu; ++j) {
    const auto& name = sc.controls[static_cast<std::size_t>(j)];
    const auto it = std::find(table.columns.begin(), table.columns.end(), name);
    if (it == table.columns.end()) {
      throw InvalidArgument(source + ": no column '" + name + "' (the scenario's controls are " +
                            spec::joinNames(sc.controls) + ")");
    }
    if (table.values.rows() < horizon) {
      throw InvalidArgument(source + ": " + std::to_string(table.values.rows()) +
                            " rows of actions, but the rollout has " + std::to_string(horizon) +
                            " steps");
    }
    actions.col(j) = table.values.col(it - table.columns.begin()).head(horizon);
  }
  return actions;
}

}  // namespace pilco
