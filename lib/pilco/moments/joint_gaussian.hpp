#pragma once
// A joint Gaussian over a growing list of variables, built by pushing some of its variables
// through blocks (trig augmentation, policy, GP, ...) and appending each block's output.
//
// Appending the output y = f(x_I) of a block applied to the variables I gives
//   E[y] = M,  cov(y) = S,  cov(x, y) = cov(x, x_I) C      (C = cov(x_I)^{-1} cov(x_I, y)),
// the moment-matching approximation of the joint distribution of [x; y].
//
// The joint also carries forward derivatives of its mean and covariance with respect to a set
// of "root" quantities theta (for one propagation step: the step's input mean, covariance and
// the policy parameters; over a horizon: the policy parameters only). Each append applies the
// chain rule
//   dE[y]/dtheta = dM/dm dE[x_I]/dtheta + dM/ds dcov(x_I)/dtheta (+ dM/dp for block parameters),
//   dcov(x, y)/dtheta = dcov(x, x_I)/dtheta C + cov(x, x_I) dC/dtheta,
// once, here, so that callers only say which variables go in.
// Derivatives with respect to covariances follow the symmetric convention of gaussian_map.hpp.
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

class JointGaussian {
 public:
  /// Start from x ~ N(m, s) with room for `capacity` variables in all. dMdTheta (D x T) and
  /// dSdTheta (D^2 x T) give the derivatives of m and s with respect to the T roots; pass
  /// empty matrices to carry no derivatives.
  JointGaussian(Index capacity, const Vec& m, const Mat& s, const Mat& dMdTheta, const Mat& dSdTheta);

  /// Roots theta = [m (D); vec(s) (D^2); extra (P)] for one step from N(m, s): the identity
  /// Jacobians, in the symmetric convention.
  static void identityRoots(Index D, Index extra, Mat& dMdTheta, Mat& dSdTheta);

  [[nodiscard]] Index size() const { return n_; }
  [[nodiscard]] Index numRoots() const { return T_; }
  [[nodiscard]] bool tracksDerivatives() const { return T_ > 0; }

  [[nodiscard]] Vec mean(const std::vector<Index>& idx) const;
  [[nodiscard]] Mat covariance(const std::vector<Index>& idx) const;

  /// Append the output of a block applied to the variables `idx`; `g` must carry input
  /// derivatives when derivatives are tracked, and parameter derivatives when
  /// `paramOffset` >= 0 (they go to roots paramOffset .. paramOffset + P - 1).
  /// Returns the indices of the new variables.
  std::vector<Index> append(const std::vector<Index>& idx, const GaussianMap& g, Index paramOffset = -1);

  /// Distribution of y = A x_idx, with derivatives with respect to the roots
  /// (dM: rows(A) x T, dS: rows(A)^2 x T; empty when no derivatives are tracked).
  void linearMarginal(const Mat& A, const std::vector<Index>& idx, Vec& M, Mat& S, Mat& dM,
                      Mat& dS) const;

 private:
  Index cap_, n_, T_;
  Vec M_;
  Mat S_;
  Mat dM_;  // cap x T
  Mat dS_;  // cap^2 x T, row r + c*cap is S(r, c)
};

}  // namespace pilco
