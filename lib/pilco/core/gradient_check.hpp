#pragma once
// Finite-difference twins of the analytic derivative blocks. Used by the tests (one contract
// test over every block) and available to users who want to check a scenario's gradients.
#include <functional>
#include <string>
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

/// Central differences of f at x: column k is (f(x + h e_k) - f(x - h e_k)) / (2h).
Mat finiteDifferenceJacobian(const std::function<Vec(const Vec&)>& f, const Vec& x, double h);

/// Central differences of f with respect to a symmetric matrix s, in the symmetric convention
/// of gaussian_map.hpp: column (i, j) is half the derivative along E_ij + E_ji (i != j).
Mat finiteDifferenceCovarianceJacobian(const std::function<Vec(const Mat&)>& f, const Mat& s,
                                       double h);

/// The package's checkgrad measure ||a - b|| / ||a + b|| (0 when both are zero).
double relativeDifference(const Mat& analytic, const Mat& numeric);

/// Relative difference between analytic and finite-difference blocks:
/// max over entries of |a - n| / max(|a|, |n|, floor * max(1, max |a|)).
double maxScaledError(const Mat& analytic, const Mat& numeric, double floor);

/// A block seen as a function of (m, s, p); with `derivs` it must fill every derivative
/// block it has (dM/dS/dC w.r.t. m and s, and w.r.t. p when p is not empty).
using BlockFunction = std::function<GaussianMap(const Vec& m, const Mat& s, const Vec& p, bool derivs)>;

struct GradientCheckEntry {
  std::string name;  ///< e.g. "dSds"
  double error = 0;  ///< maxScaledError between analytic and numeric
};

/// Compare every derivative block of `f` at (m, s, p) with central differences of step h.
std::vector<GradientCheckEntry> checkBlockGradients(const BlockFunction& f, const Vec& m,
                                                    const Mat& s, const Vec& p, double h = 1e-6,
                                                    double floor = 1e-3);

}  // namespace pilco
