#include "pilco/scenario/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/plant/external_system.hpp"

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

bool isExternalSystem(const Scenario& sc) {
  return dynamic_cast<const ExternalSystem*>(sc.dynamics.get()) != nullptr;
}

Mat randomActions(const Scenario& sc, std::uint64_t seed, Index horizon) {
  Rng rng = streamRng(seed, kActionStream);
  const Vec maxU = sc.learning.randomActionScale * sc.maxControl;
  Mat a(horizon, maxU.size());
  for (Index t = 0; t < horizon; ++t)
    for (Index i = 0; i < maxU.size(); ++i) a(t, i) = rng.uniform(-maxU(i), maxU(i));
  return a;
}

void requireScenarioTiming(const Scenario& sc, const TrajectoryTable& table, const std::string& source) {
  const Index step = findColumn(table, "step"), time = findColumn(table, "time");
  const double dt = sc.simulator.dt;
  for (Index r = 1; r < table.values.rows(); ++r) {
    if (step >= 0 && table.values(r, step) != table.values(r - 1, step) + 1)
      throw InvalidArgument(source + ": row " + std::to_string(r + 1) + ": step " + formatShortest(table.values(r, step)) +
                            " does not follow step " + formatShortest(table.values(r - 1, step)) +
                            " (rows must be consecutive steps)");
    if (time >= 0) {
      const double gap = table.values(r, time) - table.values(r - 1, time);
      if (std::abs(gap - dt) > 1e-6 * dt)
        throw InvalidArgument(source + ": row " + std::to_string(r + 1) + ": time " + formatShortest(table.values(r, time)) +
                              " is " + formatShortest(gap) + " s after the row before; the scenario samples every " +
                              formatShortest(dt) + " s (plant.sampling_time)");
    }
  }
}

ScenarioRollout recordedRollout(const Scenario& sc, const TrajectoryTable& table, const std::string& source,
                                Index horizon) {
  const auto column = [&](const std::string& name) {
    return requireColumn(table, name, source,
                         " (a recorded trial has a column per state of plant.parameters.state_names and per control)");
  };
  const Index rows = table.values.rows();
  if (rows < 1) throw InvalidArgument(source + ": no rows");
  if (rows > horizon + 1)
    throw InvalidArgument(source + ": " + std::to_string(rows) + " rows; a trial of horizon " + std::to_string(horizon) +
                          " has at most " + std::to_string(horizon + 1) + " (states at t = 0 .. H)");
  requireScenarioTiming(sc, table, source);
  const Index nOde = static_cast<Index>(sc.odeStates.size()), nu = sc.controlDim();
  std::vector<Index> states, controls;
  for (const auto& n : sc.odeStates) states.push_back(column(n));
  for (const auto& n : sc.controls) controls.push_back(column(n));
  for (Index r = 0; r < rows; ++r)
    for (const Index c : states)
      if (!(std::abs(table.values(r, c)) <= kMaxDataMagnitude))
        throw InvalidArgument(source + ": row " + std::to_string(r + 1) + ", column '" + table.columns[static_cast<std::size_t>(c)] +
                              "': " + formatShortest(table.values(r, c)) + " is beyond +-" + formatShortest(kMaxDataMagnitude));
  ScenarioRollout result;
  result.actionSource = "recorded on the system (" + source + ")";
  Rollout& r = result.rollout;
  r.steps = rows - 1;
  const Index nFull = static_cast<Index>(sc.fullStates.size());
  r.observed.resize(rows, nFull);
  for (Index t = 0; t < rows; ++t) {
    Vec z(nOde);
    for (Index i = 0; i < nOde; ++i) z(i) = table.values(t, states[static_cast<std::size_t>(i)]);
    r.observed.row(t).head(nOde) = z.transpose();
    if (nFull > nOde) r.observed.row(t).tail(nFull - nOde) = sc.dynamics->augment(z).transpose();
  }
  r.latent = r.observed;
  r.actions.resize(r.steps, nu);
  for (Index t = 0; t < r.steps; ++t)
    for (Index i = 0; i < nu; ++i) r.actions(t, i) = table.values(t, controls[static_cast<std::size_t>(i)]);
  const StateCost stateCost = buildStateCost(sc, buildCost(sc));
  r.cost.resize(r.steps);
  for (Index t = 1; t <= r.steps; ++t) r.cost(t - 1) = stateCost(r.latent.row(t).transpose());
  result.start = r.latent.row(0).head(nOde).transpose();
  result.startCost = Vec::Constant(1, stateCost(r.latent.row(0).transpose()));
  return result;
}

ScenarioRollout runScenarioRollout(const Scenario& sc, const RolloutRequest& request) {
  if (isExternalSystem(sc))
    throw InvalidArgument("scenario '" + sc.name + "' has an external plant (no equations of motion): its trials "
                          "come from the system; `pilco run` applies the policy through plant.parameters.command or "
                          "waits for the recorded trial (README, \"Real robots\")");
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
    // The same draws an external system is handed as its actions file (randomActions).
    const Mat actions = randomActions(sc, request.seed, request.horizon);
    controller = [actions](const Vec&, Index t) -> Vec { return actions.row(t).transpose(); };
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
