#include "pilco/gp/evidence.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "pilco/core/check.hpp"
#include "pilco/core/cholesky.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/gp/gp_model.hpp"

namespace pilco {
namespace {

constexpr double kInducingRidge = 1e-6;  // fitc.m's ridge on Kmm
const double kLog2Pi = std::log(2.0 * std::numbers::pi);

void validateOutput(const Mat& inputs, const Vec& targets, const Vec& logHyp,
                    std::string_view what) {
  const std::string name(what);
  if (inputs.rows() == 0 || inputs.cols() == 0) {
    throw InvalidArgument(name + ": no training inputs");
  }
  requireVectorSize(targets, inputs.rows(), name + " targets (one per training input)");
  requireVectorSize(logHyp, inputs.cols() + 2, name + " log-hyper-parameters (D + 2)");
  requireFinite(inputs, name + " training inputs");
  requireFinite(targets, name + " training targets");
  requireFinite(logHyp, name + " log-hyper-parameters");
}

/// Cholesky factorisation that refuses numerically singular matrices. A pivot L_jj^2 is the
/// Schur complement 1 / (K^{-1})_jj; once it is below the rounding error of its own
/// computation (about n eps max K_ii) the factor, and everything derived from it, is noise.
/// No jitter is added: an objective whose jitter jumps with the hyper-parameters would be
/// discontinuous, so the optimiser is told instead.
Eigen::LLT<Mat> factorise(const Mat& k, std::string_view what) {
  if (!k.allFinite()) throw NumericalError(std::string(what) + " contains NaN or Inf");
  Eigen::LLT<Mat> llt(k);
  const Index n = k.rows();
  const double floor = static_cast<double>(n) * std::numeric_limits<double>::epsilon() *
                       k.diagonal().cwiseAbs().maxCoeff();
  const double lowest =
      llt.info() == Eigen::Success ? llt.matrixLLT().diagonal().array().square().minCoeff() : 0.0;
  if (llt.info() != Eigen::Success || !(lowest > floor)) {
    std::ostringstream o;
    o << what << " (" << n << " x " << n << ") is not numerically positive definite";
    if (llt.info() == Eigen::Success) o << " (smallest Cholesky pivot^2 " << lowest << ")";
    throw NumericalError(o.str());
  }
  return llt;
}

void requireFiniteResult(const Objective& o, std::string_view what) {
  if (!std::isfinite(o.value) || !o.gradient.allFinite()) {
    throw NumericalError(std::string(what) + ": the objective or its gradient is not finite");
  }
}

/// The kernel is translation invariant; centring keeps the squared distances, and the
/// gradient's sums of squares below, free of cancellation for inputs far from the origin.
RowVec centreOf(const Mat& inputs) { return inputs.colwise().mean(); }

}  // namespace

Objective gpNegLogLikelihood(const Mat& inputs, const Vec& targets, const Vec& logHyp) {
  validateOutput(inputs, targets, logHyp, "GP evidence");
  const Index n = inputs.rows();
  const Index D = inputs.cols();
  const Mat x = inputs.rowwise() - centreOf(inputs);
  const Mat kse = seArdKernel(x, x, logHyp);
  const double sn2 = std::exp(2.0 * logHyp(D + 1));
  Mat k = kse;
  k.diagonal().array() += sn2;
  const Eigen::LLT<Mat> llt = factorise(k, "GP evidence: kernel matrix");

  const Vec alpha = llt.solve(targets);
  const double logDet = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  Objective out;
  out.value = 0.5 * targets.dot(alpha) + 0.5 * logDet + 0.5 * static_cast<double>(n) * kLog2Pi;

  // W = K^{-1} - alpha alpha'; d nlml = tr(W dK) / 2 (see the header).
  Mat w = inverseFromCholesky(llt);
  w.noalias() -= alpha * alpha.transpose();
  const Mat q = w.cwiseProduct(kse);
  const Mat z = x.array().rowwise() * (-logHyp.head(D).array()).exp().transpose();
  const Vec q1 = q.rowwise().sum();
  const Mat qz = q * z;
  out.gradient.resize(D + 2);
  for (Index d = 0; d < D; ++d) {
    out.gradient(d) = q1.dot(z.col(d).cwiseAbs2()) - z.col(d).dot(qz.col(d));
  }
  out.gradient(D) = q1.sum();
  out.gradient(D + 1) = sn2 * w.trace();
  requireFiniteResult(out, "GP evidence");
  return out;
}

CurbSettings defaultCurb(const Mat& inputs) {
  if (inputs.rows() < 2 || inputs.cols() == 0) {
    throw InvalidArgument("hyper-parameter curb: needs at least two training inputs");
  }
  requireFinite(inputs, "hyper-parameter curb training inputs");
  CurbSettings curb;
  const Mat centred = inputs.rowwise() - centreOf(inputs);
  curb.inputStd = (centred.colwise().squaredNorm() / static_cast<double>(inputs.rows() - 1))
                      .array()
                      .sqrt()
                      .transpose();
  return curb;
}

Objective penalisedNegLogLikelihood(const Mat& inputs, const Vec& targets, const Vec& logHyp,
                                    const CurbSettings& curb) {
  const Index D = inputs.cols();
  requireVectorSize(curb.inputStd, D, "hyper-parameter curb inputStd (one per input dimension)");
  if (!curb.inputStd.allFinite() || !(curb.inputStd.array() > 0.0).all()) {
    throw InvalidArgument(
        "hyper-parameter curb inputStd must be positive and finite (a constant input column?)");
  }
  if (!(curb.snr > 1.0) || !std::isfinite(curb.snr)) {
    throw InvalidArgument("hyper-parameter curb snr must be a finite number > 1");
  }
  if (!(curb.lengthScaleRatio > 1.0) || !std::isfinite(curb.lengthScaleRatio)) {
    throw InvalidArgument("hyper-parameter curb lengthScaleRatio must be a finite number > 1");
  }
  // An odd or fractional power would reward deviations on one side (or give NaN).
  if (!(curb.power >= 2.0) || !std::isfinite(curb.power) || std::fmod(curb.power, 2.0) != 0.0) {
    throw InvalidArgument("hyper-parameter curb power must be an even integer >= 2");
  }

  Objective out = gpNegLogLikelihood(inputs, targets, logHyp);
  const double p = curb.power;
  const double logRatio = std::log(curb.lengthScaleRatio);
  for (Index d = 0; d < D; ++d) {
    const double u = (logHyp(d) - std::log(curb.inputStd(d))) / logRatio;
    out.value += std::pow(u, p);
    out.gradient(d) += p * std::pow(u, p - 1.0) / logRatio;
  }
  const double logSnr = std::log(curb.snr);
  const double v = (logHyp(D) - logHyp(D + 1)) / logSnr;
  const double dv = p * std::pow(v, p - 1.0) / logSnr;
  out.value += std::pow(v, p);
  out.gradient(D) += dv;
  out.gradient(D + 1) -= dv;
  requireFiniteResult(out, "penalised GP evidence");
  return out;
}

GpPointPrediction gpPosterior(const Mat& inputs, const Vec& targets, const Vec& logHyp,
                              const Mat& testInputs) {
  validateOutput(inputs, targets, logHyp, "GP posterior");
  const Index D = inputs.cols();
  requireSize(testInputs, testInputs.rows(), D, "GP posterior test inputs (ns x D)");
  requireFinite(testInputs, "GP posterior test inputs");
  const RowVec c = centreOf(inputs);
  const Mat x = inputs.rowwise() - c;
  const Mat xs = testInputs.rowwise() - c;
  Mat k = seArdKernel(x, x, logHyp);
  const double sn2 = std::exp(2.0 * logHyp(D + 1));
  const double sf2 = std::exp(2.0 * logHyp(D));
  k.diagonal().array() += sn2;
  const Eigen::LLT<Mat> llt = factorise(k, "GP posterior: kernel matrix");
  const Mat kCross = seArdKernel(x, xs, logHyp);  // n x ns
  GpPointPrediction out;
  out.mean = kCross.transpose() * llt.solve(targets);
  const Mat v = llt.matrixL().solve(kCross);
  out.latentVariance = (sf2 - v.colwise().squaredNorm().array()).transpose();
  out.observationVariance = out.latentVariance.array() + sn2;
  return out;
}

Mat seArdKernelDerivative(const Mat& inputs, const Vec& logHyp, Index index) {
  const Index D = inputs.cols();
  requireVectorSize(logHyp, D + 2, "SE-ARD kernel log-hyper-parameters (D + 2)");
  requireFinite(inputs, "SE-ARD kernel inputs");
  requireFinite(logHyp, "SE-ARD kernel log-hyper-parameters");
  if (index < 0 || index > D) {
    throw InvalidArgument("SE-ARD kernel derivative: index must be in [0, D]");
  }
  const Mat x = inputs.rowwise() - centreOf(inputs);
  const Mat k = seArdKernel(x, x, logHyp);
  if (index == D) return 2.0 * k;
  const Vec z = x.col(index) * std::exp(-logHyp(index));
  const Mat sq = (z.replicate(1, z.size()).rowwise() - z.transpose()).array().square();
  return k.cwiseProduct(sq);
}

namespace {

/// The checks both sparse objectives and the coverage share make of their arguments (targets:
/// nullptr where there are none); returns the number of inducing inputs per set.
Index requireSparseArguments(const std::vector<Mat>& inducing, const Mat& inputs, const Mat* targets,
                             const Mat& hyp, const std::string& name) {
  const Index n = inputs.rows();
  const Index D = inputs.cols();
  const Index E = targets != nullptr ? targets->cols() : hyp.cols();
  if (n == 0 || D == 0 || E == 0) throw InvalidArgument(name + ": no training data");
  if (targets != nullptr) requireSize(*targets, n, E, name + " training targets (n x E)");
  requireSize(hyp, D + 2, E, name + " hyp ((D+2) x E)");
  requireFinite(inputs, name + " training inputs");
  if (targets != nullptr) requireFinite(*targets, name + " training targets");
  requireFinite(hyp, name + " hyp");
  const auto sets = static_cast<Index>(inducing.size());
  if (sets != 1 && sets != E) {
    throw InvalidArgument(name + ": inducing inputs must be one shared set or one set per output");
  }
  const Index m = inducing.front().rows();
  if (m == 0) throw InvalidArgument(name + ": no inducing inputs");
  for (const Mat& u : inducing) {
    requireSize(u, m, D, name + " inducing inputs (m x D, the same m for every set)");
    requireFinite(u, name + " inducing inputs");
  }
  return m;
}

/// One output's Nystrom factor: Kmm (with the ridge) factorised, Kmn, V0 = L^{-1} Kmn and
/// the gap diag(K - Q) = sf^2 - colsum(V0 o V0), for centred inducing and training inputs.
struct NystromFactor {
  Mat kmm0;  ///< k(U, U) without the ridge
  Eigen::LLT<Mat> lk;
  Mat kmn;
  Mat v0;
  Eigen::ArrayXd gap;

  NystromFactor(const Mat& u, const Mat& x, const Vec& h, double sf2, const std::string& name)
      : kmm0(seArdKernel(u, u, h)) {
    Mat kmm = kmm0;
    kmm.diagonal().array() += kInducingRidge;
    lk = factorise(kmm, name + ": inducing kernel matrix Kmm");
    kmn = seArdKernel(u, x, h);
    v0 = lk.matrixL().solve(kmn);
    gap = (sf2 - v0.colwise().squaredNorm().array()).transpose();
  }
};

/// FITC's evidence (variational == false) or the VFE bound (true), item 3 or 4 of the header:
/// one code path, since the bound is FITC's formula with Gamma = 1, a trace term, and
/// W - I / sn^2 in the gradient where FITC has W - diag(W).
Objective sparseNegLogLikelihood(const std::vector<Mat>& inducing, const Mat& inputs,
                                 const Mat& targets, const Mat& hyp, bool variational) {
  const std::string name = variational ? "VFE bound" : "FITC evidence";
  const Index n = inputs.rows();
  const Index D = inputs.cols();
  const Index E = targets.cols();
  const Index m = requireSparseArguments(inducing, inputs, &targets, hyp, name);
  const auto sets = static_cast<Index>(inducing.size());

  const RowVec c = centreOf(inputs);
  const Mat x = inputs.rowwise() - c;
  // The outputs are independent: computed in parallel, then summed in output order, so that
  // the result does not depend on the number of threads.
  std::vector<double> values(static_cast<std::size_t>(E), 0.0);
  std::vector<Mat> outputGrads(static_cast<std::size_t>(E));
  parallelFor(E, [&](Index a) {
    const std::size_t set = sets == 1 ? 0 : static_cast<std::size_t>(a);
    const Mat u = inducing[set].rowwise() - c;
    const Vec h = hyp.col(a);
    const Vec y = targets.col(a);
    const double sf2 = std::exp(2.0 * h(D));
    const double sig = std::exp(2.0 * h(D + 1));

    const NystromFactor f(u, x, h, sf2, name);
    const Mat& kmm0 = f.kmm0;
    const Eigen::LLT<Mat>& lk = f.lk;
    const Mat& kmn = f.kmn;
    const Mat& v0 = f.v0;  // L^{-1} Kmn
    const Eigen::ArrayXd& gap = f.gap;  // diag(K - Q)
    const Eigen::ArrayXd gamma =
        variational ? Eigen::ArrayXd::Ones(n).eval() : (1.0 + gap / sig).eval();
    if (!(gamma > 0.0).all()) {
      throw NumericalError(name + ": non-positive diagonal correction");
    }
    const Eigen::ArrayXd rootGamma = gamma.sqrt();
    const Mat v = v0 * rootGamma.inverse().matrix().asDiagonal();
    const Vec yt = y.array() / rootGamma;
    // sn^2 I + V V', only its lower triangle (the factorisation reads no more).
    Mat b = Mat::Zero(m, m);
    b.selfadjointView<Eigen::Lower>().rankUpdate(v);
    b.diagonal().array() += sig;
    const Eigen::LLT<Mat> la(b);
    if (la.info() != Eigen::Success) {
      throw NumericalError(name + ": sn^2 I + V V' is not positive definite");
    }
    const Mat hm = la.matrixL().solve(v);  // A^{-1} V
    const Vec beta = hm * yt;
    values[static_cast<std::size_t>(a)] = la.matrixLLT().diagonal().array().log().sum() +
                 0.5 * static_cast<double>(n - m) * std::log(sig) + 0.5 * gamma.log().sum() +
                 0.5 * (yt.squaredNorm() - beta.squaredNorm()) / sig +
                 0.5 * static_cast<double>(n) * kLog2Pi +
                 (variational ? 0.5 * gap.sum() / sig : 0.0);

    // alpha = C^{-1} y and diag(C^{-1}) by Woodbury; gam = Kmm^{-1} Kmn alpha.
    const Eigen::ArrayXd lambda = sig * gamma;
    const Vec gam = lk.matrixU().solve(la.matrixU().solve(beta));
    const Eigen::ArrayXd alpha = (y - kmn.transpose() * gam).array() / lambda;
    const Eigen::ArrayXd diagInvC = (1.0 - hm.colwise().squaredNorm().array()).transpose() / lambda;
    // The diagonal taken off W: its own for FITC (Lambda absorbs it), 1 / sn^2 for the bound.
    const Vec wDiag = variational ? Vec::Constant(n, 1.0 / sig) : Vec(diagInvC - alpha.square());
    // P = Kmm^{-1} Kmn (W - diag(W)) = L^{-T} [A^{-T} (A^{-1} V Gamma^{-1/2} - beta alpha')
    //     - L^{-1} Kmn diag(W)].
    Mat inner = hm * rootGamma.inverse().matrix().asDiagonal();
    inner.noalias() -= beta * alpha.matrix().transpose();
    Mat core = la.matrixU().solve(inner);
    core.noalias() -= v0 * wDiag.asDiagonal();
    const Mat p = lk.matrixU().solve(core);
    // R = -P Kmn' Kmm^{-1} / 2, symmetric; R' = -L^{-T} (L^{-1} Kmn) P' / 2.
    const Mat rt = -0.5 * lk.matrixU().solve(v0 * p.transpose());
    const Mat r = 0.5 * (rt + rt.transpose());

    // Chain rule through dk(u_p, x)/du_pd = -k(u_p, x) (u_pd - x_d) / ell_d^2.
    const Mat t = p.cwiseProduct(kmn);
    const Mat s = r.cwiseProduct(kmm0);
    const Vec t1 = t.rowwise().sum();
    const Vec s1 = s.rowwise().sum();
    Mat g = t1.asDiagonal() * u - t * x + 2.0 * (s1.asDiagonal() * u - s * u);
    const Eigen::ArrayXd invEll2 = (-2.0 * h.head(D).array()).exp();
    outputGrads[static_cast<std::size_t>(a)] = -(g.array().rowwise() * invEll2.transpose()).matrix();
  });
  Objective out;
  std::vector<Mat> grads(static_cast<std::size_t>(sets), Mat::Zero(m, D));
  for (Index a = 0; a < E; ++a) {
    out.value += values[static_cast<std::size_t>(a)];
    grads[sets == 1 ? 0 : static_cast<std::size_t>(a)] += outputGrads[static_cast<std::size_t>(a)];
  }
  out.gradient = packInducing(grads);
  requireFiniteResult(out, variational ? "VFE bound" : name + "");
  return out;
}

}  // namespace

Objective fitcNegLogLikelihood(const std::vector<Mat>& inducing, const Mat& inputs,
                               const Mat& targets, const Mat& hyp) {
  return sparseNegLogLikelihood(inducing, inputs, targets, hyp, false);
}

Objective vfeNegLogLikelihood(const std::vector<Mat>& inducing, const Mat& inputs,
                              const Mat& targets, const Mat& hyp) {
  return sparseNegLogLikelihood(inducing, inputs, targets, hyp, true);
}

Vec inducingCoverageGap(const std::vector<Mat>& inducing, const Mat& inputs, const Mat& hyp) {
  const std::string name = "inducing coverage";
  const Index D = inputs.cols(), E = hyp.cols();
  requireSparseArguments(inducing, inputs, nullptr, hyp, name);
  const auto sets = static_cast<Index>(inducing.size());
  const RowVec c = centreOf(inputs);
  const Mat x = inputs.rowwise() - c;
  Vec out(E);
  parallelFor(E, [&](Index a) {
    const Mat u = inducing[sets == 1 ? 0 : static_cast<std::size_t>(a)].rowwise() - c;
    const double sf2 = std::exp(2.0 * hyp(D, a));
    out(a) = NystromFactor(u, x, hyp.col(a), sf2, name).gap.mean() / sf2;
  });
  return out;
}

Vec packInducing(const std::vector<Mat>& inducing) {
  Index total = 0;
  for (const Mat& u : inducing) total += u.size();
  Vec out(total);
  Index at = 0;
  for (const Mat& u : inducing) {
    out.segment(at, u.size()) = u.reshaped();
    at += u.size();
  }
  return out;
}

std::vector<Mat> unpackInducing(const Vec& packed, Index m, Index D, Index sets) {
  if (m < 0 || D < 0 || sets < 0 || packed.size() != m * D * sets) {
    std::ostringstream o;
    o << "unpackInducing: " << packed.size() << " entries do not make " << sets << " sets of "
      << m << " x " << D;
    throw InvalidArgument(o.str());
  }
  std::vector<Mat> out;
  out.reserve(static_cast<std::size_t>(sets));
  for (Index k = 0; k < sets; ++k) {
    out.emplace_back(packed.segment(k * m * D, m * D).reshaped(m, D));
  }
  return out;
}

}  // namespace pilco
