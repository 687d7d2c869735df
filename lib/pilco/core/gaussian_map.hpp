#pragma once
// The one shape every PILCO block has: a Gaussian input x ~ N(m, s) goes in, and the block
// returns the moments of its output y = f(x) together with C = s^{-1} cov(x, y).
//
// Derivative convention (used by every block, documented here once)
// -----------------------------------------------------------------
// * Matrices are vectorised column-major, X(:) in Matlab, Eigen's default storage order:
//   entry (i, j) of an r x c matrix sits at position i + j*r.
// * For an output X and an input mean m (D), dXdm is numel(X) x D.
// * For an input covariance s (D x D), dXds is numel(X) x D^2: column i + j*D holds the
//   derivative with respect to s(i, j).
// * Covariances are symmetric, so only derivatives along symmetric perturbations have a meaning.
//   Every block returns the symmetric form: columns (i, j) and (j, i) are equal, and each holds
//   half of the derivative along the perturbation E_ij + E_ji (for i == j: along E_ii). With that
//   form the chain rule is a plain matrix product, dX/dp = dXdm * dmdp + dXds * dsdp, whenever
//   dsdp comes from a symmetric s. (The original package places some cross terms in one of the
//   two columns only; the symmetric parts agree.)
// * Output covariances S (E x E) are vectorised the same way: row a + b*E is S(a, b), and rows
//   (a, b) and (b, a) are equal.
// * Derivatives with respect to block parameters p are numel(X) x P, in the block's parameter
//   order (see each block).
// * A derivative block that was not requested, or does not exist for the block, is empty
//   (0 x 0).
#include "pilco/core/types.hpp"

namespace pilco {

/// Which derivatives a caller wants. Values only is the cheap path used by line searches.
enum class Derivatives { None, Input, All };

/// Moments of a block's output y for input x ~ N(m, s), and their derivatives.
struct GaussianMap {
  Vec M;  ///< E[y], E
  Mat S;  ///< cov(y), E x E
  Mat C;  ///< s^{-1} cov(x, y), D x E

  Mat dMdm, dSdm, dCdm;  ///< w.r.t. the input mean: E x D, E^2 x D, DE x D
  Mat dMds, dSds, dCds;  ///< w.r.t. the input covariance: E x D^2, E^2 x D^2, DE x D^2
  Mat dMdp, dSdp, dCdp;  ///< w.r.t. the block's parameters: E x P, E^2 x P, DE x P

  [[nodiscard]] bool hasInputDerivatives() const { return dMdm.size() > 0 || dMds.size() > 0; }
};

/// Moments of a scalar cost c(x) for x ~ N(m, s). Same conventions as GaussianMap, with E = 1.
struct CostMoments {
  double L = 0.0;  ///< E[c(x)] (plus kappa*sqrt(V[c]) when the cost explores)
  RowVec dLdm;     ///< 1 x D
  RowVec dLds;     ///< 1 x D^2
  double S = 0.0;  ///< V[c(x)]
  RowVec dSdm;     ///< 1 x D
  RowVec dSds;     ///< 1 x D^2
  Vec C;           ///< s^{-1} cov(x, c(x)), D
  Mat dCdm;        ///< D x D
  Mat dCds;        ///< D x D^2
};

}  // namespace pilco
