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
//
// Optionally the distance is measured on a linear image y = P x of the state (the unicycle
// cost): target, angles and Q then refer to y, and with E[y] = P m, cov(y) = P s P',
//   dL/dm = (dL/dE[y]) P,   dL/ds = vec(P' G_y P)'   (G_y = dL/dcov(y), symmetric form).
//
// Scenario geometries (the Q factories below; angles measured as in the seed, chapter 5):
//   pendulum (loss_pendulum), cart-pole (loss_cp): tip against the upright, target theta = pi.
//   pendubot (loss_pendubot) and double pendulum with two actuators (loss_dp): doublePendulumQ.
//   cart-double pendulum (loss_cdp): cartDoublePendulumQ.
//   unicycle (loss_unicycle): unicycle(), with unicycleMap() and unicycleQ().
// In the original settings each of these uses one width (pendubot 0.25, double pendulum 0.5,
// cart-double pendulum 0.5, unicycle 1) and no exploration; any list of widths works here.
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
  [[nodiscard]] Index dim() const override {
    return map_.size() > 0 ? map_.cols() : target_.size();
  }

  /// The cost of the linear image y = P x of the state: `inputMap` P is (size of target) x D
  /// with D >= 1, finite; the other arguments as for the constructor, all referring to y.
  /// Throws InvalidArgument otherwise.
  static DistanceCost onLinearMap(Mat inputMap, Vec target, std::vector<Index> angles, Mat Q,
                                  std::vector<double> widths, double explore = 0.0);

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
  /// The Q of the original pendubot and double-pendulum costs (loss_pendubot, loss_dp) for the
  /// state (dtheta1, dtheta2, theta1, theta2), angle indices {2, 3} (0-based), both measured
  /// anti-clockwise from upright, link lengths l1, l2. The outer tip sits at
  ///   p(theta) = (-(l1 sin theta1 + l2 sin theta2), l1 cos theta1 + l2 cos theta2)
  /// and d^2 = |p(theta) - p(target)|^2; the original target is theta = 0, both links upright,
  /// tip at (0, l1 + l2). With j = (dtheta1, dtheta2, theta1, theta2, sin theta1, cos theta1,
  /// sin theta2, cos theta2), d^2 = (j - j_t)' Q (j - j_t) for Q = C'C on the trig block,
  ///   C = [l1 0 l2 0; 0 l1 0 l2]   (rows: horizontal and vertical tip offset),
  /// i.e. Q(sin_a, sin_b) = Q(cos_a, cos_b) = l_a l_b, everything else zero.
  static Mat doublePendulumQ(double length1, double length2);
  /// The Q of the original cart-double-pendulum cost (loss_cdp) for the state
  /// (x, v, dtheta1, dtheta2, theta1, theta2), angle indices {4, 5} (0-based) from upright,
  /// link lengths l1, l2. The outer tip sits at
  ///   p(x, theta) = (x - l1 sin theta1 - l2 sin theta2, l1 cos theta1 + l2 cos theta2),
  /// the original target is the cart at x = 0 with both links upright, tip at (0, l1 + l2).
  /// In j = (x, v, dtheta1, dtheta2, theta1, theta2, sin theta1, cos theta1, sin theta2,
  /// cos theta2), Q = C'C on the entries (x, sin theta1, cos theta1, sin theta2, cos theta2),
  ///   C = [1 -l1 0 -l2 0; 0 0 l1 0 l2].
  static Mat cartDoublePendulumQ(double length1, double length2);

  /// The original unicycle cost (loss_unicycle) for wheel radius rw and rod length r (the
  /// settings use rw = 0.22, r = 0.81 and width 1). Its 10-D state is plant.dyno =
  /// [5 6 7 8 9 12 13 14 15 17] of the full state of settings_unicycle.m:
  ///   x = (dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif)
  /// with theta the roll, phi the yaw, psif the pitch angle, psiw the wheel and psit the
  /// turntable angle, (xc, yc) the position of the origin in unicycle coordinates. The cost is
  /// measured on y = unicycleMap() x = (x; theta + psif; psif - theta) (12-D) with angles
  /// theta, theta + psif, psif - theta, psif (in this order), target y = 0 (upright, at the
  /// origin, facing along x) and Q = unicycleQ(rw, r):
  ///   d^2 = 8 (h - (rw + r))^2 + (xc - r sin psif)^2 / 2 + (yc - (rw + r) sin theta)^2 / 2
  ///         + (phi / (4 pi))^2,
  /// where h = rw cos theta + (r/2)(cos(theta + psif) + cos(psif - theta))
  ///         = (rw + r cos psif) cos theta is the height of the top of the rod (upright:
  /// rw + r), the next two terms penalise the horizontal offsets of the rod (pitch and roll)
  /// from the origin, the last one the yaw angle. The sums theta +- psif enter because
  /// cos theta cos psif is not linear in the sin/cos of the single angles.
  static DistanceCost unicycle(double wheelRadius, double rodLength,
                               std::vector<double> widths = {1.0}, double explore = 0.0);
  /// P (12 x 10) with y = P x = (x; theta + psif; psif - theta) for the unicycle state above.
  static Mat unicycleMap();
  /// The angles of y, in the order of j: theta, theta + psif, psif - theta, psif, i.e.
  /// {7, 10, 11, 9} (0-based).
  static std::vector<Index> unicycleAngles();
  /// The unicycle Q (20 x 20) in j = (y; sin/cos of theta; of theta + psif; of psif - theta;
  /// of psif), y as above: 8 c1'c1 on (cos theta, cos(theta + psif), cos(psif - theta)) with
  /// c1 = (rw, r/2, r/2); c2'c2/2 on (xc, sin psif) with c2 = (1, -r); c3'c3/2 on
  /// (yc, sin theta) with c3 = (1, -(r + rw)); (1/(4 pi))^2 on phi.
  static Mat unicycleQ(double wheelRadius, double rodLength);

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  /// The cost at N(m, s) of the (mapped) state the distance is defined on.
  [[nodiscard]] CostMoments distanceMoments(const Vec& m, const Mat& s, Derivatives derivs) const;

  Vec target_;
  std::vector<Index> angles_;
  Mat Q_;
  std::vector<double> widths_;
  double explore_;
  Vec augmentedTarget_;  ///< j_target = [target; sin/cos of its angles]
  Mat factor_;           ///< F with Q = F F'
  Mat map_;              ///< P of y = P x; empty: the distance is on x itself
};

}  // namespace pilco
