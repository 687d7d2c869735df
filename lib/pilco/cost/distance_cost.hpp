#pragma once
// The scenario costs of the original package (loss_cp, loss_pendulum, ...): a saturating cost
// of a squared distance that is quadratic in the state augmented with the sin and cos of its
// angles, averaged over several widths, with optional UCB exploration.
//
//   j = [x; sin x_a1; cos x_a1; ...]            (trigAugment of the angle variables)
//   d^2(x) = (j - j_target)' Q (j - j_target)   (e.g. distance of a pendulum tip to its target)
//   c(x) = 1/W sum_w [ 1 - exp(-d^2 / (2 width_w^2)) ]
//   L = 1/W sum_w ( E[c_w] + kappa sqrt(V[c_w]) ),   S = 1/W sum_w V[c_w]
// kappa < 0 encourages exploration, kappa > 0 discourages it; kappa = 0 is the plain mean.
// (The variance is the average of the per-width variances, as in the original package.)
#include <vector>

#include "pilco/cost/cost.hpp"

namespace pilco {

class DistanceCost final : public Cost {
 public:
  /// `target` has the state's dimension D; `angles` index it; Q is (D + 2*|angles|) square,
  /// ordered as j above.
  DistanceCost(Vec target, std::vector<Index> angles, Mat Q, std::vector<double> widths,
               double explore = 0.0);
  [[nodiscard]] Index dim() const override { return target_.size(); }

  /// The Q of the original cart-pole cost for the state (x, v, dtheta, theta), pole length l:
  /// squared distance of the pole tip to the upright position above x = 0.
  static Mat cartPoleQ(double poleLength);
  /// The Q of the original pendulum cost for the state (dtheta, theta), pendulum length l.
  static Mat pendulumQ(double length);

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Vec target_;
  std::vector<Index> angles_;
  Mat Q_;
  std::vector<double> widths_;
  double explore_;
};

}  // namespace pilco
