#pragma once
// Costs built from other costs: a cost of some of the state's variables, and a cost with the
// UCB exploration term E[c] + kappa sqrt(V[c]) (seed, sec. 4.4). They let the basic costs
// (basic_costs.hpp) serve as scenario costs over a scenario's whole predicted state.
#include <memory>
#include <vector>

#include "pilco/cost/cost.hpp"

namespace pilco {

/// c(x) = inner(x[indices]) for a state of dimension `dim`. With P the selection (x[indices] =
/// P x): L and S are the inner cost's at (P m, P s P'), their derivatives are scattered back
/// (dL/dm = dL_in/dm P, dL/ds = P' dL_in/ds P), and C = s^{-1} cov(x, c) = P' C_in, because
/// cov(x, c) = s P' (P s P')^{-1} cov(P x, c) for a cost of P x alone.
class SelectedCost final : public Cost {
 public:
  SelectedCost(std::shared_ptr<const Cost> inner, std::vector<Index> indices, Index dim);
  [[nodiscard]] Index dim() const override { return dim_; }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  std::shared_ptr<const Cost> inner_;
  std::vector<Index> indices_;
  Index dim_;
};

/// L = E[c] + kappa sqrt(V[c]) (only where V[c] > 1e-12, as the distance costs); S, C and
/// their derivatives are the inner cost's (C is that of the plain cost, see cost.hpp).
class ExploringCost final : public Cost {
 public:
  ExploringCost(std::shared_ptr<const Cost> inner, double kappa);
  [[nodiscard]] Index dim() const override { return inner_->dim(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  std::shared_ptr<const Cost> inner_;
  double kappa_;
};

/// The sum of costs of the same state (the original's lossAdd): L = sum L_i, C = sum C_i, and
/// V[sum c_i] = sum S_i + 2 sum_{i<j} cov(c_i, c_j) with the cross-covariances linearised,
/// cov(c_i, c_j) ~ C_i' s C_j (exact for linear costs). Every part must provide C (the basic
/// costs do; the distance costs do not). Derivatives of the cross terms:
///   d(C_i' s C_j)/dm = (s C_j)' dC_i/dm + (s C_i)' dC_j/dm,
///   d(C_i' s C_j)/ds = (s C_j)' dC_i/ds + (s C_i)' dC_j/ds + vec(C_i C_j' + C_j C_i') / 2.
class SumCost final : public Cost {
 public:
  explicit SumCost(std::vector<std::shared_ptr<const Cost>> parts);
  [[nodiscard]] Index dim() const override { return parts_.front()->dim(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  std::vector<std::shared_ptr<const Cost>> parts_;
};

}  // namespace pilco
