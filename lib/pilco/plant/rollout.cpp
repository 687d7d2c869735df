#include "pilco/plant/rollout.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"

namespace pilco {
namespace {

// The factor L with L L' = noiseCovariance that turns standard normal draws into measurement
// noise; empty when the covariance is empty or zero (noise-free observations). A singular
// covariance has no Cholesky factor; its eigen-decomposition gives L = V sqrt(max(Lambda, 0)).
Mat noiseFactor(const Mat& covariance, Index n) {
  if (covariance.size() == 0) return Mat();
  requireSize(covariance, n, n, "rollout: noiseCovariance");
  requireGaussian(Vec::Zero(n), covariance, "rollout: noiseCovariance");
  if ((covariance.array() == 0.0).all()) return Mat();
  const Mat sym = 0.5 * (covariance + covariance.transpose());
  const Eigen::LLT<Mat> llt(sym);
  if (llt.info() == Eigen::Success) return llt.matrixL();
  const Eigen::SelfAdjointEigenSolver<Mat> eig(sym);
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

void validateConstraints(const std::vector<StateBound>& constraints, Index n) {
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const StateBound& b = constraints[i];
    const std::string name = "rollout: constraints[" + std::to_string(i) + "]";
    if (b.state < 0 || b.state >= n) {
      throw InvalidArgument(name + ".state must be an ODE state index in [0, " +
                            std::to_string(n) + "), got " + std::to_string(b.state));
    }
    if (std::isnan(b.lower) || std::isnan(b.upper) || !(b.lower < b.upper)) {
      std::ostringstream o;
      o << name << ": lower must be below upper, got lower = " << b.lower
        << ", upper = " << b.upper;
      throw InvalidArgument(o.str());
    }
  }
}

/// The first bound `z` is outside of, if any.
const StateBound* violatedBound(const std::vector<StateBound>& constraints, const Vec& z) {
  for (const StateBound& b : constraints) {
    if (!(z(b.state) >= b.lower && z(b.state) <= b.upper)) return &b;
  }
  return nullptr;
}

}  // namespace

Rollout rollout(const Simulator& simulator, const Vec& start, const Controller& controller,
                const RolloutSettings& settings, Rng& rng, const StateCost& cost) {
  const Dynamics& dyn = simulator.dynamics();
  const Index n = dyn.stateDim();
  const Index nu = dyn.controlDim();
  const Index na = static_cast<Index>(dyn.augmentedNames().size());
  const Index full = n + na;
  const Index horizon = settings.horizon;

  if (horizon < 1) {
    throw InvalidArgument("rollout: horizon must be at least 1, got " + std::to_string(horizon));
  }
  if (!controller) throw InvalidArgument("rollout: no controller given");
  requireVectorSize(start, n, "rollout: start");
  requireFinite(start, "rollout: start");
  const Mat factor = noiseFactor(settings.noiseCovariance, n);
  validateConstraints(settings.constraints, n);

  // The full state: the ODE states, then the augmented variables computed from them.
  const auto fullState = [&dyn, n, full](const Vec& z) {
    Vec x(full);
    x.head(n) = z;
    x.tail(full - n) = dyn.augment(z);
    return x;
  };
  const auto measure = [&factor, &rng](const Vec& z) -> Vec {
    if (factor.size() == 0) return z;
    return z + factor * rng.normalVector(factor.rows());
  };

  Rollout r;
  r.observed.resize(horizon + 1, full);
  r.latent.resize(horizon + 1, full);
  r.actions.resize(horizon, nu);
  if (cost) r.cost.resize(horizon);

  Vec state = start;
  r.latent.row(0) = fullState(state).transpose();
  r.observed.row(0) = fullState(measure(state)).transpose();
  Vec applied = Vec::Zero(nu);  // the control acting before the first step

  Index steps = 0;
  for (Index t = 0; t < horizon; ++t) {
    Vec u, next;
    try {
      u = controller(r.observed.row(t).transpose(), t);
      if (u.size() == nu && u.allFinite()) next = simulator.step(state, u, applied);
    } catch (const NumericalError& e) {
      r.failure = "step " + std::to_string(t) + ": " + e.what();
      break;
    }
    if (u.size() != nu || !u.allFinite()) {
      std::ostringstream o;
      o << "rollout: the controller must return " << nu << " finite controls, got " << u.size()
        << " entries at step " << t;
      if (u.size() == nu) o << " (NaN or Inf)";
      throw InvalidArgument(o.str());
    }
    r.actions.row(t) = u.transpose();
    // As in the original, the step that leaves the constraints is not recorded.
    if (const StateBound* bound = violatedBound(settings.constraints, next)) {
      r.stoppedByConstraint = true;
      std::ostringstream o;
      o << dyn.stateNames()[static_cast<std::size_t>(bound->state)] << " = " << std::setprecision(6)
        << next(bound->state) << " left [" << bound->lower << ", " << bound->upper << "] at step " << t + 1;
      r.constraintViolation = o.str();
      break;
    }
    state = std::move(next);
    const Vec latent = fullState(state);
    r.latent.row(t + 1) = latent.transpose();
    r.observed.row(t + 1) = fullState(measure(state)).transpose();
    if (cost) r.cost(t) = cost(latent);
    steps = t + 1;
  }

  r.steps = steps;
  r.observed.conservativeResize(steps + 1, full);
  r.latent.conservativeResize(steps + 1, full);
  r.actions.conservativeResize(steps, nu);
  if (cost) r.cost.conservativeResize(steps);
  return r;
}

}  // namespace pilco
