#pragma once
// Shared helpers of the policy tests: policies from reference cases, random policies, the
// comparison of all twelve outputs with a reference, and the finite-difference check.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "pilco/policy/policy.hpp"
#include "support/reference.hpp"

namespace pilco::test {

inline constexpr double kPolicyRel = 1e-8;
inline constexpr double kPolicyAbs = 1e-10;

/// conlin from a reference case's policy.p {w, b}.
inline std::unique_ptr<Policy> linearFromReference(const YAML::Node& policy) {
  return std::make_unique<LinearPolicy>(matrix(policy["p"]["w"]), vector(policy["p"]["b"]));
}

/// congp from a reference case's policy.p {inputs, targets, hyp}.
inline std::unique_ptr<Policy> rbfFromReference(const YAML::Node& policy) {
  const YAML::Node p = policy["p"];
  return std::make_unique<RbfPolicy>(matrix(p["inputs"]), matrix(p["targets"]), matrix(p["hyp"]));
}

inline std::unique_ptr<Policy> randomLinear(Rng& rng, Index D, Index E) {
  return std::make_unique<LinearPolicy>(rng.normalMatrix(E, D), rng.normalVector(E));
}

/// An RBF policy with n centres. The centres are redrawn until the kernel matrix is well
/// conditioned (smallest eigenvalue > 0.05; the noise std is fixed to 0.01), so that the
/// weights stay moderate and finite differences accurate. The signal and noise rows of hyp
/// hold arbitrary values (the policy must ignore them).
inline std::unique_ptr<RbfPolicy> randomRbf(Rng& rng, Index D, Index E, Index n) {
  Mat hyp(D + 2, E);
  for (Index a = 0; a < E; ++a) {
    for (Index d = 0; d < D; ++d) hyp(d, a) = std::log(rng.uniform(0.6, 1.5));
    hyp(D, a) = rng.uniform(-1.0, 1.0);
    hyp(D + 1, a) = rng.uniform(-3.0, -1.0);
  }
  const Mat targets = 0.5 * rng.normalMatrix(n, E);
  for (;;) {
    auto policy = std::make_unique<RbfPolicy>(1.5 * rng.normalMatrix(n, D), targets, hyp);
    const GpModel gp = policy->model();
    double lowest = INFINITY;
    for (Index a = 0; a < E; ++a) {
      const Mat k = seArdKernel(gp.inputs, gp.inputs, gp.hyp.col(a));
      lowest = std::min(lowest, Eigen::SelfAdjointEigenSolver<Mat>(k).eigenvalues().minCoeff());
    }
    if (lowest > 0.05) return policy;
  }
}

/// Compare all twelve outputs of a policy (and the no-derivative path) with a reference case.
/// Derivatives w.r.t. the state covariance are compared in the symmetric form (the original
/// package may place cross terms in one of the columns (i, j), (j, i) only).
inline void requirePolicyMatchesReference(const Policy& policy, const YAML::Node& c) {
  const std::string name = c["name"].as<std::string>();
  const Vec m = vector(c["inputs"]["m"]);
  const Mat s = matrix(c["inputs"]["s"]);
  const YAML::Node out = c["outputs"];
  const Index D = m.size();
  const auto close = [&](const Mat& a, const char* field) {
    requireClose(a, matrix(out[field]), kPolicyRel, kPolicyAbs, name + " " + field);
  };
  const auto closeSym = [&](const Mat& a, const char* field) {
    requireClose(a, symmetricColumns(matrix(out[field]), D), kPolicyRel, kPolicyAbs,
                 name + " " + field);
  };

  const GaussianMap g = policy.predict(m, s, Derivatives::All);
  close(g.M, "M");
  close(g.S, "S");
  close(g.C, "C");
  close(g.dMdm, "dMdm");
  close(g.dSdm, "dSdm");
  close(g.dCdm, "dCdm");
  closeSym(g.dMds, "dMds");
  closeSym(g.dSds, "dSds");
  closeSym(g.dCds, "dCds");
  close(g.dMdp, "dMdp");
  close(g.dSdp, "dSdp");
  close(g.dCdp, "dCdp");

  const GaussianMap plain = policy.predict(m, s);
  close(plain.M, "M_noderiv");
  close(plain.S, "S_noderiv");
  close(plain.C, "C_noderiv");
  CHECK(plain.dMdm.size() == 0);
  CHECK(plain.dMdp.size() == 0);
  // The derivative path and the value path must give the same moments.
  requireClose(plain.M, g.M, 1e-12, 1e-14, name + " M paths");
  requireClose(plain.S, g.S, 1e-12, 1e-14, name + " S paths");
  requireClose(plain.C, g.C, 1e-12, 1e-14, name + " C paths");

  // Input derivatives only: same blocks, no parameter derivatives.
  const GaussianMap input = policy.predict(m, s, Derivatives::Input);
  requireClose(input.dSds, g.dSds, 1e-12, 1e-14, name + " dSds (Input)");
  requireClose(input.dCdm, g.dCdm, 1e-12, 1e-14, name + " dCdm (Input)");
  CHECK(input.dMdp.size() == 0);
  CHECK(input.dSdp.size() == 0);
  CHECK(input.dCdp.size() == 0);
}

/// The policy as a block of (m, s, p): p is set on a copy, then predict.
inline BlockFunction policyBlock(const Policy& policy) {
  std::shared_ptr<const Policy> proto = policy.clone();
  return [proto](const Vec& m, const Mat& s, const Vec& p, bool derivs) {
    const auto copy = proto->clone();
    copy->setParams(p);
    return copy->predict(m, s, derivs ? Derivatives::All : Derivatives::None);
  };
}

/// Central differences w.r.t. m, s and every parameter. Step 1e-5 balances truncation and
/// rounding (the GP moments carry rounding noise from E[f f'] - M M'); errors are relative to
/// max(|analytic|, |numeric|, 1e-3 max(1, max |analytic|)) (see maxScaledError).
inline void requirePolicyGradients(const Policy& policy, const Vec& m, const Mat& s,
                                   double tolerance = 1e-6) {
  const auto entries = checkBlockGradients(policyBlock(policy), m, s, policy.params(), 1e-5, 1e-3);
  REQUIRE(entries.size() == 9);
  for (const auto& e : entries) {
    INFO(e.name << ": max scaled error " << e.error);
    CHECK(e.error <= tolerance);
  }
}

}  // namespace pilco::test
