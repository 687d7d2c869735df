#pragma once
// Immediate costs c(x) of a Gaussian state x ~ N(m, s): the expected cost, its variance and
// s^{-1} cov(x, c), with derivatives (see CostMoments in core/gaussian_map.hpp).
#include <memory>
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

class Cost {
 public:
  virtual ~Cost() = default;

  /// Dimension of the state the cost takes.
  [[nodiscard]] virtual Index dim() const = 0;

  /// Moments of the cost. With Derivatives::None only L and S are filled; otherwise every
  /// derivative the cost has. Validates (m, s) and throws InvalidArgument on bad input.
  [[nodiscard]] CostMoments evaluate(const Vec& m, const Mat& s,
                                     Derivatives derivs = Derivatives::None) const;

  /// The cost of a known state (zero covariance).
  [[nodiscard]] double pointCost(const Vec& x) const;

 protected:
  [[nodiscard]] virtual CostMoments doEvaluate(const Vec& m, const Mat& s,
                                               Derivatives derivs) const = 0;
};

}  // namespace pilco
