#pragma once
// Policies (controllers) u = pi(x). At a Gaussian state they return the moments of the control
// and C = s^{-1} cov(x, u), with derivatives with respect to the state distribution and to
// the policy's own parameters (seed, chapter 3.2). All derivative blocks follow
// gaussian_map.hpp; dXdp columns follow each policy's parameter order.
#include <functional>
#include <memory>
#include <vector>

#include "pilco/core/gaussian_map.hpp"
#include "pilco/gp/gp_model.hpp"

namespace pilco {

class Policy {
 public:
  virtual ~Policy() = default;

  [[nodiscard]] virtual Index inputDim() const = 0;
  [[nodiscard]] virtual Index outputDim() const = 0;
  [[nodiscard]] virtual Index numParams() const = 0;
  /// The free parameters, flattened in the policy's documented order.
  [[nodiscard]] virtual Vec params() const = 0;
  virtual void setParams(const Vec& p) = 0;
  [[nodiscard]] virtual std::unique_ptr<Policy> clone() const = 0;
  /// The positions in params() of the policy's log length-scales, if it has any (the RBF
  /// network's), so that a search can bound them.
  [[nodiscard]] virtual std::vector<Index> logLengthScaleIndices() const { return {}; }

  /// Moments of the control for x ~ N(m, s). Derivatives::Input adds dXdm, dXds;
  /// Derivatives::All also dXdp. Throws InvalidArgument unless m has inputDim() finite entries
  /// and s is a finite, symmetric, positive semi-definite inputDim() x inputDim() matrix.
  [[nodiscard]] GaussianMap predict(const Vec& m, const Mat& s,
                                    Derivatives derivs = Derivatives::None) const;

  /// The contraction of one prediction's parameter derivatives with weights (reverse mode):
  ///   w -> w' d[M; vec(S); vec(C)] / dp   (w: E + E^2 + DE entries; P numbers out).
  using ParameterPullback = std::function<Vec(const Vec& w)>;

  /// predict(m, s, Derivatives::Input), and in `pullback` the contraction of its parameter
  /// derivatives, what the adjoint of a policy evaluation needs of each step; valid while the
  /// policy lives with unchanged parameters. It equals contracting the dXdp of
  /// predict(m, s, Derivatives::All), which the default implementation keeps; policies with
  /// many parameters keep what the contraction needs instead, at the cost of about one output
  /// quantity's derivatives when it is called.
  [[nodiscard]] GaussianMap predictWithPullback(const Vec& m, const Mat& s, ParameterPullback& pullback) const;
  /// pullback(w) of predictWithPullback(m, s, pullback).
  [[nodiscard]] Vec parameterGradient(const Vec& m, const Mat& s, const Vec& w) const;
  /// Whether predictWithPullback contracts the parameter derivatives in its pullback (the
  /// policy's doPredictWithPullback) rather than keeping the forward Jacobian (the default's
  /// way, bit for bit what the forward Jacobian gives).
  [[nodiscard]] virtual bool contractsInPullback() const { return false; }

  /// The control at a known state: the mean of predict(x, 0), as the original package applies
  /// its policies in rollouts. (For the RBF policy this keeps its 1e-6 output variance, so a
  /// squashed RBF policy returns E[sat(v)] for v ~ N(pi(x), 1e-6).) Computed on the mean path:
  /// no covariance is formed, so there is nothing to lose definiteness.
  [[nodiscard]] Vec control(const Vec& x) const { return pointControl(x).mean; }

  /// The mean and the variance of each control dimension at a known state x.
  struct PointControl {
    Vec mean;
    Vec variance;
  };
  [[nodiscard]] PointControl pointControl(const Vec& x) const;

 protected:
  [[nodiscard]] virtual GaussianMap doPredict(const Vec& m, const Mat& s, Derivatives derivs) const = 0;
  [[nodiscard]] virtual PointControl doPointControl(const Vec& x) const = 0;
  /// m and s as predict() admits them; called when contractsInPullback(). The default keeps
  /// the stacked forward Jacobian.
  [[nodiscard]] virtual GaussianMap doPredictWithPullback(const Vec& m, const Mat& s,
                                                          ParameterPullback& pullback) const;
};

/// conlin: u = w x + b. Parameters ordered [b (E); vec(w) (E x D, column-major)].
///   M = w m + b,  S = w s w',  C = w',
///   dS_ab/ds_ij = (w_ai w_bj + w_aj w_bi) / 2 (symmetric form),
///   dM_a/dw_cd = [a == c] m_d,  dS_ab/dw_cd = [a == c] (w s)_bd + [b == c] (w s)_ad,
///   dC_ia/dw_cd = [a == c][i == d]; C and S do not depend on m, nor M and C on s.
class LinearPolicy final : public Policy {
 public:
  LinearPolicy(Mat w, Vec b);
  [[nodiscard]] Index inputDim() const override { return w_.cols(); }
  [[nodiscard]] Index outputDim() const override { return w_.rows(); }
  [[nodiscard]] Index numParams() const override { return w_.size() + b_.size(); }
  [[nodiscard]] Vec params() const override;
  void setParams(const Vec& p) override;
  [[nodiscard]] std::unique_ptr<Policy> clone() const override { return std::make_unique<LinearPolicy>(*this); }
  [[nodiscard]] const Mat& weights() const { return w_; }
  [[nodiscard]] const Vec& bias() const { return b_; }

 protected:
  [[nodiscard]] GaussianMap doPredict(const Vec& m, const Mat& s, Derivatives derivs) const override;
  [[nodiscard]] PointControl doPointControl(const Vec& x) const override;

 private:
  Mat w_;
  Vec b_;
};

/// congp: the mean of a GP with pseudo training set (centres, targets), i.e. an RBF network
///   pi_a(x) = sum_p beta_ap k_a(x, c_p),  beta_a = (K_a + 0.01^2 I)^{-1} targets(:, a),
/// evaluated by the mean-only GP (gp2, see moment_matching.hpp): exact moments of pi(x) for
/// x ~ N(m, s), plus 1e-6 on the variances.
/// The signal std is fixed to 1 and the noise std to 0.01 (log values 0 and log 0.01),
/// whatever hyp holds, so only the log length-scales, centres and targets are learned.
/// Parameters ordered [vec(hyp) ((D+2) x E); vec(centres) (n x D); vec(targets) (n x E)];
/// the derivatives for the fixed hyp rows are zero.
class RbfPolicy final : public Policy {
 public:
  RbfPolicy(Mat centres, Mat targets, Mat hyp);
  [[nodiscard]] Index inputDim() const override { return centres_.cols(); }
  [[nodiscard]] Index outputDim() const override { return targets_.cols(); }
  [[nodiscard]] Index numParams() const override { return hyp_.size() + centres_.size() + targets_.size(); }
  [[nodiscard]] Vec params() const override;
  void setParams(const Vec& p) override;
  [[nodiscard]] std::unique_ptr<Policy> clone() const override { return std::make_unique<RbfPolicy>(*this); }
  /// The first D rows of hyp, one column per output.
  [[nodiscard]] std::vector<Index> logLengthScaleIndices() const override;
  [[nodiscard]] const Mat& centres() const { return centres_; }
  [[nodiscard]] const Mat& targets() const { return targets_; }
  [[nodiscard]] const Mat& hyp() const { return hyp_; }
  /// The GP model the policy evaluates (hyp with the fixed rows overwritten).
  [[nodiscard]] GpModel model() const;
  /// From this many centres on, the parameter derivatives are contracted in the pullback; below
  /// it the contraction saves little (3% of J with dJ/dp at 10 centres against 21% at 100, at
  /// cart-pole sizes) and the forward Jacobian keeps the results of earlier releases bit for bit.
  static constexpr Index kPullbackCentres = 50;
  [[nodiscard]] bool contractsInPullback() const override { return centres_.rows() >= kPullbackCentres; }

 protected:
  [[nodiscard]] GaussianMap doPredict(const Vec& m, const Mat& s, Derivatives derivs) const override;
  /// The network's value pi(x), with the 1e-6 variance of every prediction of the policy.
  [[nodiscard]] PointControl doPointControl(const Vec& x) const override;
  [[nodiscard]] GaussianMap doPredictWithPullback(const Vec& m, const Mat& s,
                                                  ParameterPullback& pullback) const override;

 private:
  Mat centres_, targets_, hyp_;
};

/// conCat: any policy followed by the saturation maxU (9 sin v + sin 3v) / 8 of its output
/// (seed, section 7.2.1). With the inner policy's moments (Mv, Sv, Cv), the state and the
/// unsquashed control are treated as jointly Gaussian,
///   [x; v] ~ N([m; Mv], [[s, s Cv], [Cv' s, Sv]]),
/// and saturate() gives the moments M, S of u and R = cov([x; v])^{-1} cov([x; v], u); then
///   C = s^{-1} cov(x, u) = [I  Cv] R.
/// Every derivative follows by the chain rule through the joint mean and covariance (whose
/// cross block s Cv depends on m, s and p through Cv, and on s directly), plus the direct
/// dependence of C on Cv. Parameters are the inner policy's.
class SquashedPolicy final : public Policy {
 public:
  SquashedPolicy(std::unique_ptr<Policy> inner, Vec maxU);
  SquashedPolicy(const SquashedPolicy& other);
  [[nodiscard]] Index inputDim() const override { return inner_->inputDim(); }
  [[nodiscard]] Index outputDim() const override { return maxU_.size(); }
  [[nodiscard]] Index numParams() const override { return inner_->numParams(); }
  [[nodiscard]] Vec params() const override { return inner_->params(); }
  void setParams(const Vec& p) override { inner_->setParams(p); }
  [[nodiscard]] std::unique_ptr<Policy> clone() const override { return std::make_unique<SquashedPolicy>(*this); }
  [[nodiscard]] std::vector<Index> logLengthScaleIndices() const override { return inner_->logLengthScaleIndices(); }
  [[nodiscard]] const Policy& inner() const { return *inner_; }
  [[nodiscard]] const Vec& maxU() const { return maxU_; }
  [[nodiscard]] bool contractsInPullback() const override { return inner_->contractsInPullback(); }

 protected:
  [[nodiscard]] GaussianMap doPredict(const Vec& m, const Mat& s, Derivatives derivs) const override;
  /// The saturation acts on each control dimension alone, so the mean and variance of u_e
  /// need only the inner policy's mean and variance of v_e (closed form, see the .cpp).
  [[nodiscard]] PointControl doPointControl(const Vec& x) const override;
  /// The weights pulled back through the saturation and the joint moments onto the inner
  /// policy's moments, then the inner policy's own contraction.
  [[nodiscard]] GaussianMap doPredictWithPullback(const Vec& m, const Mat& s,
                                                  ParameterPullback& pullback) const override;

 private:
  std::unique_ptr<Policy> inner_;
  Vec maxU_;
};

}  // namespace pilco
