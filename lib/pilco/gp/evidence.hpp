#pragma once
// Training objectives of the GP dynamics model (seed, section 7.3: train.m, hypCurb.m, fitc.m):
// the negative log marginal likelihood (evidence) of one GP output, its penalised form used to
// train the hyper-parameters, and the FITC (SPGP) evidence used to train inducing inputs.
//
// Kernel of one output, with log-hyper-parameters h = [log ell (D); log sf; log sn]:
//   K = K_se + sn^2 I,   K_se(i, j) = sf^2 exp(-sum_d (x_id - x_jd)^2 / (2 ell_d^2)).
//
// 1. Evidence (GPML's gpr with covSum{covSEard, covNoise}), for n targets y:
//      nlml(h) = y' K^{-1} y / 2 + log|K| / 2 + n log(2 pi) / 2
//    With alpha = K^{-1} y and W = K^{-1} - alpha alpha', d nlml = tr(W dK) / 2, so with
//    Q = W o K_se (entrywise) and the scaled inputs z_id = x_id / ell_d:
//      d nlml / d log ell_d = (Q 1)' (z_d o z_d) - z_d' Q z_d,
//      d nlml / d log sf    = 1' Q 1,
//      d nlml / d log sn    = sn^2 tr(W).
//    One Cholesky factorisation and one inverse (O(n^3)); the gradient is O(n^2 D) with no
//    n x n x D temporaries.
//
// 2. Penalised evidence (hypCurb.m), with input standard deviations s_d, a length-scale ratio
//    r_ell, a signal-to-noise ratio r_snr and an even power p (30 in the original):
//      f(h) = nlml(h) + sum_d ((log ell_d - log s_d) / log r_ell)^p
//                     + ((log sf - log sn) / log r_snr)^p
//    The penalty is ~0 while ell_d lies within a factor r_ell of s_d and sf / sn < r_snr, and
//    rises steeply outside. Its gradient: p (log ell_d - log s_d)^(p-1) / (log r_ell)^p for
//    log ell_d, t = p (log sf - log sn)^(p-1) / (log r_snr)^p for log sf and -t for log sn.
//
// 3. FITC evidence (fitc.m, Snelson & Ghahramani's SPGP), for output a with inducing inputs
//    U (m x D), hyper-parameters fixed:
//      Kmm = k(U, U) + 1e-6 I  (the original's ridge),  Kmn = k(U, X),  Q = Kmn' Kmm^{-1} Kmn,
//      Lambda = diag(sf^2 - diag(Q)) + sn^2 I,  C = Q + Lambda,
//      nlml_a = y_a' C^{-1} y_a / 2 + log|C| / 2 + n log(2 pi) / 2,
//    evaluated in O(n m^2) through Woodbury with L = chol(Kmm), V = L^{-1} Kmn Gamma^{-1/2},
//    Gamma = Lambda / sn^2 and A = chol(sn^2 I + V V'):
//      log|C| = 2 sum log diag(A) + (n - m) log sn^2 + sum log Gamma,
//      y' C^{-1} y = (|y~|^2 - |A^{-1} V y~|^2) / sn^2,  y~ = Gamma^{-1/2} y.
//    Gradient: with W = C^{-1} - alpha alpha', alpha = C^{-1} y and G = W - diag(W) (the
//    diagonal of dC cancels because Lambda absorbs it),
//      d nlml_a = tr(P dKmn') + tr(R dKmm),  P = Kmm^{-1} Kmn G,  R = -P Kmn' Kmm^{-1} / 2,
//    where P and R are formed in O(n m^2) from the factors above (diag(C^{-1}) and Kmn C^{-1}
//    by Woodbury, never the n x n W), and then through dk(u, x)/du = -k(u, x) (u - x) / ell^2.
//    The total is the sum over the E outputs. With one set of inducing inputs shared by all
//    outputs the gradient is the sum of the outputs' gradients (m x D); with one set per output
//    each set gets its own output's gradient (m x D each).
//
// 4. Variational bound (VFE, Titsias 2009), an alternative objective for the inducing inputs:
//      F_a = -log N(y_a | 0, Q + sn^2 I) + tr(K_se - Q) / (2 sn^2)  >=  nlml_a,
//    FITC's formula with Lambda = sn^2 I (Gamma = 1) plus the Nystrom gap. FITC's evidence can
//    grow by explaining data as input-dependent noise, diag(K_se - Q), which widens the
//    predictions where the inducing inputs are few; the bound's trace term instead pays for
//    every point the inducing inputs do not cover. With dF = tr((W - I / sn^2) dQ) / 2 the
//    gradient is FITC's with G = W - I / sn^2 in place of W - diag(W).
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

/// A scalar objective with its gradient.
struct Objective {
  double value = 0;
  Vec gradient;
};

/// Negative log marginal likelihood of one GP output (inputs n x D, targets n, logHyp D + 2 =
/// [log ell; log sf; log sn]) and its gradient with respect to logHyp.
/// Throws InvalidArgument for wrong shapes or non-finite arguments, NumericalError when the
/// kernel matrix is not numerically positive definite or the result is not finite.
Objective gpNegLogLikelihood(const Mat& inputs, const Vec& targets, const Vec& logHyp);

/// Penalty ("curb") on extreme hyper-parameters, as train.m sets it up.
struct CurbSettings {
  double snr = 1000;               ///< signal-to-noise ratio beyond which the penalty rises (> 1)
  double lengthScaleRatio = 100;   ///< allowed factor between ell_d and inputStd_d (> 1)
  Vec inputStd;                    ///< D standard deviations of the training inputs (> 0)
  double power = 30;               ///< even integer >= 2
};

/// train.m's curb for a data set: snr 1000, ratio 100, power 30 and the sample standard
/// deviations (normalised by n - 1) of the input columns. Needs at least two inputs.
CurbSettings defaultCurb(const Mat& inputs);

/// gpNegLogLikelihood plus the penalty of hypCurb.m (see the header comment), with gradient.
Objective penalisedNegLogLikelihood(const Mat& inputs, const Vec& targets, const Vec& logHyp,
                                    const CurbSettings& curb);

/// Posterior of one GP output at deterministic test inputs (rows of testInputs).
struct GpPointPrediction {
  Vec mean;                 ///< k*' K^{-1} y
  Vec latentVariance;       ///< sf^2 - k*' K^{-1} k*, variance of f(x*)
  Vec observationVariance;  ///< latentVariance + sn^2, variance of a noisy observation y*
};
GpPointPrediction gpPosterior(const Mat& inputs, const Vec& targets, const Vec& logHyp,
                              const Mat& testInputs);

/// Derivative of the SE-ARD kernel matrix k(X, X) (without noise) with respect to entry
/// `index` of logHyp: K o (x_id - x_jd)^2 / ell_d^2 for a length-scale (index < D), 2 K for
/// log sf (index == D).
Mat seArdKernelDerivative(const Mat& inputs, const Vec& logHyp, Index index);

/// FITC negative log marginal likelihood summed over the E outputs of (inputs n x D,
/// targets n x E, hyp (D + 2) x E), and its gradient with respect to the inducing inputs.
/// `inducing` holds either one m x D set shared by all outputs or E sets, one per output (the
/// layout of GpModel::induce). The gradient is vec(d/dU_1), ..., vec(d/dU_k), each m x D
/// column-major, for the k = inducing.size() sets: the original's dnlml(:) (m x D x uE).
/// Throws InvalidArgument for inconsistent shapes or non-finite arguments, NumericalError
/// when Kmm is not numerically positive definite or the result is not finite.
Objective fitcNegLogLikelihood(const std::vector<Mat>& inducing, const Mat& inputs,
                               const Mat& targets, const Mat& hyp);

/// The variational bound (VFE, item 4 above) on the negative log marginal likelihood, summed
/// over the outputs, and its gradient with respect to the inducing inputs: the same arguments,
/// layout and errors as fitcNegLogLikelihood. It is never below the full GP's
/// gpNegLogLikelihood summed over the outputs (up to Kmm's ridge).
Objective vfeNegLogLikelihood(const std::vector<Mat>& inducing, const Mat& inputs,
                              const Mat& targets, const Mat& hyp);

/// Per output, how much of the prior variance the inducing inputs leave unexplained at the
/// training inputs: the mean of diag(K_se - Q) / sf^2 over them (0: every point covered, 1: none).
/// FITC adds this gap to the noise (its Lambda), so its predictions widen where it is large.
/// The same arguments and errors as fitcNegLogLikelihood.
Vec inducingCoverageGap(const std::vector<Mat>& inducing, const Mat& inputs, const Mat& hyp);

/// The inducing sets as one vector (vec of each set in turn), as the FITC gradient is laid out.
Vec packInducing(const std::vector<Mat>& inducing);
/// Inverse of packInducing for `sets` sets of m x D.
std::vector<Mat> unpackInducing(const Vec& packed, Index m, Index D, Index sets);

}  // namespace pilco
