#pragma once
// Policy evaluation (seed, section 7.1.5): the expected cumulative discounted cost
//   J(p) = sum_{t=1}^{H} gamma^t E[c(x_t)],  x_0 ~ N(m0, S0),
// by propagating the state distribution over the horizon, and its exact gradient dJ/dp.
// The start state is not costed. With several start means (columns of m0) J is their average.
//
// The gradient, by default in reverse (adjoint) mode: the forward pass keeps each step's
// Jacobian of (m_t, s_t) with respect to (m_{t-1}, s_{t-1}) and to the policy's output moments
// (U + U^2 + D_pi U of them), and the policy outputs' direct derivatives with respect to p;
// the backward pass carries the adjoint lambda_t = dJ/d(m_t, s_t),
//   lambda_{t-1} = lambda_t d(m_t, s_t)/d(m_{t-1}, s_{t-1}) + gamma^{t-1} dc_{t-1}/d(m, s),
//   dJ/dp += lambda_t d(m_t, s_t)/d(policy outputs_t) d(policy outputs_t)/dp,
// so the P parameters are met only in a vector-matrix product per step. Forward mode carries
// dm_t/dp and ds_t/dp (D x P and D^2 x P) through every block instead; it gives the same
// numbers (to rounding) and serves as the test oracle.
#include <vector>

#include "pilco/cost/cost.hpp"
#include "pilco/propagation/propagate.hpp"

namespace pilco {

struct Trajectory {
  std::vector<Vec> means;         ///< H + 1 state means, m_0 .. m_H
  std::vector<Mat> covariances;   ///< H + 1 state covariances
  std::vector<double> costMean;   ///< H + 1 undiscounted expected immediate costs (t = 0 .. H)
  std::vector<double> costStd;    ///< H + 1 standard deviations of the immediate cost
};

struct ValueResult {
  double J = 0.0;
  Vec dJdp;  ///< empty unless requested
};

enum class GradientMode { Reverse, Forward };

/// Expected cumulative cost and, with `gradient`, dJ/dp in the policy's parameter order.
ValueResult value(const Mat& m0, const Mat& S0, const StateLayout& layout,
                  const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                  int horizon, double gamma, bool gradient,
                  GradientMode mode = GradientMode::Reverse);

/// Predicted state and cost distribution over the horizon from N(m0, S0) (pred + calcCost).
Trajectory predictTrajectory(const Vec& m0, const Mat& S0, const StateLayout& layout,
                             const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                             int horizon);

}  // namespace pilco
