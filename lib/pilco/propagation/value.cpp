#include "pilco/propagation/value.hpp"

#include <cmath>
#include <sstream>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/moments/joint_gaussian.hpp"
#include "pilco/propagation/internal/propagate_detail.hpp"

namespace pilco {
namespace {

void validateValueArguments(const Mat& m0, const Mat& S0, const StateLayout& layout,
                            const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                            int horizon) {
  layout.validate(policy.outputDim(), dynamics.inputDim(), dynamics.outputDim(), policy.inputDim());
  if (m0.rows() != layout.stateDim || m0.cols() < 1) {
    std::ostringstream o;
    o << "start means must be " << layout.stateDim << " x K (K >= 1), got " << m0.rows() << " x "
      << m0.cols();
    throw InvalidArgument(o.str());
  }
  for (Index k = 0; k < m0.cols(); ++k) requireGaussian(m0.col(k), S0, "start state");
  if (cost.dim() != layout.stateDim) {
    throw InvalidArgument("the cost's dimension does not match the state");
  }
  if (horizon < 1) throw InvalidArgument("the horizon must be at least one step");
}

/// What the backward pass needs of step t.
struct StepRecord {
  Mat dM, dS;     ///< d(m_t, s_t) / d[m_{t-1}; vec(s_{t-1}); policy outputs]
  Policy::ParameterPullback policyPullback;  ///< w -> w' d(policy outputs) / dp
  RowVec dLdm, dLds;  ///< the cost's derivatives at (m_t, s_t), discounted
};

/// J of one start mean and, in reverse mode, its gradient added to dJdp.
double reverseValue(const Vec& m0, const Mat& S0, const StateLayout& layout, const GpPredictor& dynamics,
                    const Policy& policy, const Cost& cost, int horizon, double gamma, Vec& dJdp) {
  const Index D = layout.stateDim;
  Mat roots, rootsS;
  JointGaussian::identityRoots(D, detail::policyOutputMoments(layout, policy), roots, rootsS);
  // Per thread, so that the records' storage is reused from one evaluation to the next.
  thread_local std::vector<StepRecord> steps;
  if (static_cast<int>(steps.size()) < horizon) steps.resize(static_cast<std::size_t>(horizon));

  Vec m = m0;
  Mat s = S0;
  double J = 0.0, discount = 1.0;
  for (int t = 1; t <= horizon; ++t) {
    StepRecord& rec = steps[static_cast<std::size_t>(t - 1)];
    detail::StepResult step =
        detail::propagateFromRoots(m, s, roots, rootsS, D + D * D, layout, dynamics, policy, &rec.policyPullback);
    m = std::move(step.M);
    s = std::move(step.S);
    rec.dM = std::move(step.dM);
    rec.dS = std::move(step.dS);
    discount *= gamma;
    const CostMoments c = cost.evaluate(m, s, Derivatives::Input);
    J += discount * c.L;
    rec.dLdm = discount * c.dLdm;
    rec.dLds = discount * c.dLds;
  }
  // Backward pass: lambda = dJ/d(m_t, s_t), the roots' order [m; vec(s)].
  const Index DS = D + D * D;
  RowVec lambda = RowVec::Zero(DS);
  RowVec row;
  for (int t = horizon; t >= 1; --t) {
    StepRecord& rec = steps[static_cast<std::size_t>(t - 1)];
    lambda.head(D) += rec.dLdm;
    lambda.tail(D * D) += rec.dLds;
    row.noalias() = lambda.head(D) * rec.dM;
    row.noalias() += lambda.tail(D * D) * rec.dS;
    dJdp += rec.policyPullback(row.tail(row.size() - DS).transpose());
    rec.policyPullback = nullptr;  // it refers to the policy: not kept past this evaluation
    lambda = row.head(DS);
  }
  return J;
}

}  // namespace

ValueResult value(const Mat& m0, const Mat& S0, const StateLayout& layout,
                  const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                  int horizon, double gamma, bool gradient, GradientMode mode) {
  validateValueArguments(m0, S0, layout, dynamics, policy, cost, horizon);
  const Index D = layout.stateDim;
  const Index P = policy.numParams();
  const Index K = m0.cols();

  ValueResult out;
  if (gradient) out.dJdp.setZero(P);
  if (gradient && mode == GradientMode::Reverse) {
    for (Index k = 0; k < K; ++k) {
      out.J += reverseValue(m0.col(k), S0, layout, dynamics, policy, cost, horizon, gamma, out.dJdp);
    }
    out.J /= static_cast<double>(K);
    out.dJdp /= static_cast<double>(K);
    if (!std::isfinite(out.J) || !out.dJdp.allFinite()) {
      throw NumericalError("policy evaluation produced a non-finite value or gradient");
    }
    return out;
  }
  for (Index k = 0; k < K; ++k) {
    Vec m = m0.col(k);
    Mat s = S0;
    Mat dmdp, dsdp;  // derivatives of the current state distribution w.r.t. the parameters
    if (gradient) {
      dmdp.setZero(D, P);
      dsdp.setZero(D * D, P);
    }
    double discount = 1.0;
    for (int t = 1; t <= horizon; ++t) {
      detail::StepResult step =
          detail::propagateFromRoots(m, s, dmdp, dsdp, gradient ? 0 : -1, layout, dynamics, policy);
      m = std::move(step.M);
      s = std::move(step.S);
      discount *= gamma;
      const CostMoments c = cost.evaluate(m, s, gradient ? Derivatives::Input : Derivatives::None);
      out.J += discount * c.L;
      if (gradient) {
        dmdp = std::move(step.dM);
        dsdp = std::move(step.dS);
        out.dJdp += discount * (c.dLdm * dmdp + c.dLds * dsdp).transpose();
      }
    }
  }
  out.J /= static_cast<double>(K);
  if (gradient) out.dJdp /= static_cast<double>(K);
  if (!std::isfinite(out.J) || (gradient && !out.dJdp.allFinite())) {
    throw NumericalError("policy evaluation produced a non-finite value or gradient");
  }
  return out;
}

Trajectory predictTrajectory(const Vec& m0, const Mat& S0, const StateLayout& layout,
                             const GpPredictor& dynamics, const Policy& policy, const Cost& cost,
                             int horizon) {
  validateValueArguments(m0, S0, layout, dynamics, policy, cost, horizon);
  Trajectory out;
  Vec m = m0;
  Mat s = S0;
  const Mat none;
  for (int t = 0; t <= horizon; ++t) {
    if (t > 0) {
      detail::StepResult step = detail::propagateFromRoots(m, s, none, none, -1, layout, dynamics, policy);
      m = std::move(step.M);
      s = std::move(step.S);
    }
    const CostMoments c = cost.evaluate(m, s);
    out.means.push_back(m);
    out.covariances.push_back(s);
    out.costMean.push_back(c.L);
    out.costStd.push_back(std::sqrt(std::max(c.S, 0.0)));
  }
  return out;
}

}  // namespace pilco
