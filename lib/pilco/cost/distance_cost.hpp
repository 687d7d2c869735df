#pragma once
// The scenario costs of the original package (loss_cp, loss_pendulum, ...): a saturating cost
// of a squared distance that is quadratic in the state augmented with the sin and cos of its
// angles, averaged over several widths, with optional UCB exploration (seed, sec. 4.4).
//
//   j = [x; sin x_a1; cos x_a1; ...]            (trigAugment of the angle variables)
//   d^2(x) = (j - j_target)' Q (j - j_target)   (e.g. distance of a pendulum tip to its target)
//   c(x) = 1/W sum_w [ 1 - exp(-d^2 / (2 width_w^2)) ]
//   L = 1/W sum_w ( E[c_w] + kappa sqrt(V[c_w]) ),   S = 1/W sum_w V[c_w]
// kappa < 0 encourages exploration, kappa > 0 discourages it; kappa = 0 is the plain mean.
// (The variance is the average of the per-width variances, as in the original package, and
// the exploration term of a width is only added when its variance exceeds 1e-12.)
//
// The moments of j are those of the Gaussian approximation of the augmented state: with the
// trig moments (Mt, St, Ct) of trigAugment,
//   E[j] = [m; Mt],   cov(j) = [s, s Ct; Ct' s, St],
// and the saturating cost (lossSat, weight Q / width^2, target j_target) is evaluated at that
// Gaussian. The chain rule from (E[j], cov(j)) back to (m, s) is applied to the gradients
// (g, G) of a scalar with respect to E[j] and cov(j) (G symmetric, i = state, k = trig block):
//   d/dm = g_i + g_k dMt/dm + vec(G_kk)' dSt/dm + 2 vec(s G_ik)' dCt/dm
//   d/ds = vec(G_ii)' + g_k dMt/ds + vec(G_kk)' dSt/ds + 2 vec(s G_ik)' dCt/ds
//          + 2 vec(sym(G_ik Ct'))'
// The cost provides L, S and their derivatives; C (and its derivatives) are left empty.
#include <vector>

#include "pilco/cost/cost.hpp"

namespace pilco {

class DistanceCost final : public Cost {
 public:
  /// `target` has the state's dimension D; `angles` index it; Q is (D + 2*|angles|) square,
  /// ordered as j above, symmetric positive semi-definite; `widths` are positive (at least
  /// one). Throws InvalidArgument otherwise.
  DistanceCost(Vec target, std::vector<Index> angles, Mat Q, std::vector<double> widths,
               double explore = 0.0);
  [[nodiscard]] Index dim() const override { return target_.size(); }

  /// The Q of the original cart-pole cost for the state (x, v, dtheta, theta), pole length l:
  /// squared distance of the pole tip (x + l sin theta, -l cos theta) to the upright position
  /// (0, l) above x = 0, for the target theta = pi:
  ///   d^2 = x^2 + 2 x l sin theta + l^2 sin^2 theta + l^2 (cos theta + 1)^2,
  /// so in j = (x, v, dtheta, theta, sin theta, cos theta) Q has Q(x, x) = 1,
  /// Q(x, sin) = Q(sin, x) = l, Q(sin, sin) = Q(cos, cos) = l^2.
  static Mat cartPoleQ(double poleLength);
  /// The Q of the original pendulum cost for the state (dtheta, theta), pendulum length l:
  /// the tip (l sin theta, -l cos theta) against the upright (0, l) for theta = pi gives
  ///   d^2 = l^2 sin^2 theta + l^2 (cos theta + 1)^2,
  /// so in j = (dtheta, theta, sin theta, cos theta) Q = diag(0, 0, l^2, l^2).
  static Mat pendulumQ(double length);

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Vec target_;
  std::vector<Index> angles_;
  Mat Q_;
  std::vector<double> widths_;
  double explore_;
  Vec augmentedTarget_;  ///< j_target = [target; sin/cos of its angles]
  Mat factor_;           ///< F with Q = F F'
};

}  // namespace pilco
