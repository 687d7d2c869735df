#pragma once
// Immediate costs c(x) of a Gaussian state x ~ N(m, s): the expected cost, its variance and
// s^{-1} cov(x, c), with derivatives (see CostMoments in core/gaussian_map.hpp).
//
// For every cost, Stein's lemma gives s^{-1} cov(x, c(x)) = E[grad c(x)] = (dE[c]/dm)', so C
// is the transposed mean gradient of the plain expected cost (without exploration terms).
#include <memory>
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

class Cost {
 public:
  virtual ~Cost() = default;

  /// Dimension of the state the cost takes.
  [[nodiscard]] virtual Index dim() const = 0;

  /// Moments of the cost. With Derivatives::None only L, S and C (where the cost provides C)
  /// are filled; otherwise also every derivative the cost has (costs have no parameters, so
  /// Input and All are the same). Validates (m, s) (size dim(), finite, symmetric, positive
  /// semi-definite) and throws InvalidArgument on bad input.
  [[nodiscard]] CostMoments evaluate(const Vec& m, const Mat& s,
                                     Derivatives derivs = Derivatives::None) const;

  /// The cost of a known state (zero covariance). Throws InvalidArgument for a state of the
  /// wrong size or with NaN/Inf entries.
  [[nodiscard]] double pointCost(const Vec& x) const;

 protected:
  /// Called with validated arguments only.
  [[nodiscard]] virtual CostMoments doEvaluate(const Vec& m, const Mat& s,
                                               Derivatives derivs) const = 0;
};

/// The moments as a GaussianMap with E = 1 (M = [L], S = [[S]], C and the derivatives), the
/// shape the gradient checker takes.
GaussianMap asGaussianMap(const CostMoments& c);

}  // namespace pilco
