#pragma once
// A rollout on the simulated plant (the original's base/rollout.m): from a start state, choose a
// control from the observed state at every step, simulate one sampling interval, stop early
// when a state constraint is violated, add Gaussian measurement noise to what is observed.
#include <functional>
#include <string>
#include <vector>

#include "pilco/core/random.hpp"
#include "pilco/core/types.hpp"
#include "pilco/plant/simulator.hpp"

namespace pilco {

/// A bound on one ODE state; the rollout ends when the state leaves [lower, upper].
struct StateBound {
  Index state = 0;
  double lower = -1.0;
  double upper = 1.0;
};

struct RolloutSettings {
  Index horizon = 1;            ///< number of control steps H, >= 1
  Mat noiseCovariance;          ///< measurement noise on the ODE states (stateDim square, PSD);
                                ///< empty or zero: noise-free observations
  std::vector<StateBound> constraints;
};

/// The control for step t from the observed full state (ODE states, then augmented ones).
using Controller = std::function<Vec(const Vec& observed, Index step)>;
/// The cost of a latent (noise-free) full state.
using StateCost = std::function<double(const Vec& latent)>;

/// Full state = the ODE states followed by the plant's augmented variables.
struct Rollout {
  Mat observed;   ///< (T+1) x full: measured states, x_0 ... x_T
  Mat latent;     ///< (T+1) x full: noise-free states
  Mat actions;    ///< T x controlDim: the control chosen at each step
  Vec cost;       ///< T: the cost of latent state t+1 (empty without a StateCost)
  Index steps = 0;               ///< T, <= horizon; smaller when a constraint stopped the run
  bool stoppedByConstraint = false;
  /// When a constraint stopped it: which state left which bound, and when ("theta = 1.62 left
  /// [-1.5, 1.5] at step 12").
  std::string constraintViolation;
  /// Non-empty when a numerical failure of the controller or the simulator ended the rollout
  /// at step `steps` (what went wrong); the steps before it are kept.
  std::string failure;
};

/// Runs one rollout from the latent ODE state `start`. All randomness (measurement noise) is
/// drawn from `rng`, in a fixed order. Throws InvalidArgument on bad sizes or settings. A
/// NumericalError of the controller or of the simulator ends the rollout at that step, as a
/// constraint does, and is reported in Rollout::failure: the data gathered so far is kept.
[[nodiscard]] Rollout rollout(const Simulator& simulator, const Vec& start,
                              const Controller& controller, const RolloutSettings& settings,
                              Rng& rng, const StateCost& cost = {});

}  // namespace pilco
