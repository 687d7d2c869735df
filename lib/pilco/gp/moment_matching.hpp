#pragma once
// GP prediction at a Gaussian input x ~ N(m, s), by exact moment matching (seed, chapter 3.1):
// the mean M, covariance S of f(x) and V = s^{-1} cov(x, f(x)), with derivatives with respect
// to m and s.
//
// For output a with centres X_a (n_a x D), weights beta_a and zeta_p = x_p - m:
//   M_a = sum_p beta_ap q_ap,  q_ap = sf_a^2 |s Lambda_a^{-1} + I|^{-1/2}
//                                       exp(-zeta_p' (s + Lambda_a)^{-1} zeta_p / 2),
//   V_a = sum_p beta_ap q_ap (s + Lambda_a)^{-1} zeta_p,
//   E[f_a f_b] = beta_a' Q_ab beta_b (- tr(K_a^{-1} Q_aa) + sf_a^2 when a == b),
//   Q_ab(p, r) = sf_a^2 sf_b^2 |R|^{-1/2} exp(-zeta_p' Lambda_a^{-1} zeta_p / 2
//                 - zeta_r' Lambda_b^{-1} zeta_r / 2 + z' R^{-1} s z / 2),
//   z = Lambda_a^{-1} zeta_p + Lambda_b^{-1} zeta_r,  R = s (Lambda_a^{-1} + Lambda_b^{-1}) + I.
// The derivatives of the n x n terms with respect to s reduce to weighted sums of outer
// products y y' with y = R^{-T} z, which are formed in O(n^2 D) per pair of outputs.
//
// Three kinds share this code (table 3.1 of the seed):
//  * full GP (gp0): centres are the training inputs, beta = K^{-1} y, with model uncertainty;
//  * FITC sparse GP (gp1): centres are the inducing inputs, beta and the uncertainty term come
//    from the FITC posterior; without inducing inputs it is the full GP;
//  * mean-only GP (gp2, the RBF policy): no model uncertainty, 1e-6 added to the variances.
#include <memory>
#include <vector>

#include "pilco/core/gaussian_map.hpp"
#include "pilco/gp/gp_model.hpp"

namespace pilco {

enum class GpKind { Full, Sparse, MeanOnly };

/// GP prediction's output-pair kernels (the bulk of the work from about 100 centres on) take
/// eight rows at a time with AVX-512 where the CPU has it (chosen at run time: the build
/// itself leaves AVX-512 off), else four with AVX2. Both give the same results bit
/// for bit; on CPUs with full-width AVX-512 units the wide ones make J about 1.6 times as fast
/// at the cart-double-pendulum's sizes (README, "Performance").
bool widePairKernelsAvailable();
bool widePairKernels();
/// The kernels in use, for logs and benchmarks: "AVX-512, eight rows at a time", "AVX2, four rows
/// at a time", or "blocked" where this build has no fused kernels.
const char* pairKernelsName();
/// Chooses the width for the whole process (benchmarks, tests); true has no effect where the
/// CPU lacks AVX-512.
void setWidePairKernels(bool wide);

/// The variance the mean-only GP adds to every output (the original's 1e-6 in gp2).
inline constexpr double kMeanOnlyVariance = 1e-6;

/// Posterior quantities of a trained GP, computed once and reused for many predictions.
class GpPredictor {
 public:
  /// Factorises the kernel matrices (throws NumericalError if that fails even with jitter).
  /// GpKind::Sparse without inducing inputs falls back to GpKind::Full.
  GpPredictor(const GpModel& model, GpKind kind);

  [[nodiscard]] GpKind kind() const { return kind_; }
  [[nodiscard]] Index inputDim() const { return D_; }
  [[nodiscard]] Index outputDim() const { return E_; }

  /// Moments at x ~ N(m, s); Derivatives::Input or All adds the derivatives w.r.t. m and s.
  [[nodiscard]] GaussianMap predict(const Vec& m, const Mat& s,
                                    Derivatives derivs = Derivatives::None) const;

  /// Posterior mean at deterministic inputs (rows of x).
  [[nodiscard]] Mat mean(const Mat& x) const;

  /// Per-output data of the predictor (exposed for the policy's parameter derivatives).
  struct Output {
    Mat centres;     ///< n_a x D: training or inducing inputs
    Vec beta;        ///< n_a
    Mat invK;        ///< n_a x n_a uncertainty term (empty for the mean-only GP)
    Vec logEll;      ///< D log length-scales
    double logSf = 0;
  };
  [[nodiscard]] const std::vector<Output>& outputs() const { return out_; }

 private:
  GpKind kind_;
  Index D_ = 0, E_ = 0;
  std::vector<Output> out_;
  std::vector<Mat> diagWeights_;  ///< beta beta' - K^{-1} per output (not for the mean-only GP)
};

/// gp0 / gp1 / gp2 in one call, for convenience.
GaussianMap gpPredict(const GpModel& model, GpKind kind, const Vec& m, const Mat& s,
                      Derivatives derivs = Derivatives::None);

/// gp2d: the mean-only GP with, in addition, the derivatives with respect to its own
/// parameters, stored in dMdp, dSdp, dCdp with columns ordered [vec(hyp), vec(inputs),
/// vec(targets)] ((D+2)E + nD + nE columns). This is the RBF policy's map.
GaussianMap meanGpPredictWithParameterDerivatives(const GpModel& model, const Vec& m,
                                                  const Mat& s);

/// The same derivatives contracted with weights (reverse mode): returns
///   sum_a wM_a dM_a/dp + sum_ab wS_ab dS_ab/dp + sum_ia wC_ia dC_ia/dp
/// (wM: E, wS: E x E, wC: D x E), without forming the E^2 + DE + E rows of dXdp. Its cost is
/// about that of one prediction with parameter derivatives of a single output quantity.
Vec meanGpParameterGradient(const GpModel& model, const Vec& m, const Mat& s, const Vec& wM,
                            const Mat& wS, const Mat& wC);

}  // namespace pilco
