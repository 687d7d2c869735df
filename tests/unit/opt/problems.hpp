#pragma once
// Test problems for the optimiser.
#include "pilco/core/types.hpp"

namespace pilco::test {

/// The chained Rosenbrock function sum_i 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, minimum 0 at
/// x = (1, ..., 1), with its gradient.
inline double rosenbrock(const Vec& x, Vec* gradient) {
  double value = 0;
  if (gradient) gradient->setZero();
  for (Index i = 0; i + 1 < x.size(); ++i) {
    const double t = x(i + 1) - x(i) * x(i);
    const double u = 1 - x(i);
    value += 100 * t * t + u * u;
    if (gradient) {
      (*gradient)(i) += -400 * t * x(i) - 2 * u;
      (*gradient)(i + 1) += 200 * t;
    }
  }
  return value;
}

/// The standard start (-1.2, 1, -1.2, 1, ...).
inline Vec rosenbrockStart(Index n) {
  Vec x(n);
  for (Index i = 0; i < n; ++i) x(i) = i % 2 == 0 ? -1.2 : 1.0;
  return x;
}

}  // namespace pilco::test
