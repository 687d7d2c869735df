#pragma once
// Policy evaluation (seed, section 7.1.5): the expected cumulative discounted cost
//   J(p) = sum_{t=1}^{H} gamma^t E[c(x_t)],  x_0 ~ N(m0, S0),
// by propagating the state distribution over the horizon, and its exact gradient dJ/dp,
// chained forward through time: dm_t/dp = dm_t/dm_{t-1} dm_{t-1}/dp + dm_t/ds_{t-1} ds_{t-1}/dp
// + dm_t/dp|direct, and likewise for s_t. The start state is not costed.
// With several start means (columns of m0) J is their average.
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

/// Expected cumulative cost and, with `gradient`, dJ/dp in the policy's parameter order.
ValueResult value(const Mat& m0, const Mat& S0, const StateLayout& layout,
                  const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                  int horizon, double gamma, bool gradient);

/// Predicted state and cost distribution over the horizon from N(m0, S0) (pred + calcCost).
Trajectory predictTrajectory(const Vec& m0, const Mat& S0, const StateLayout& layout,
                             const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                             int horizon);

}  // namespace pilco
