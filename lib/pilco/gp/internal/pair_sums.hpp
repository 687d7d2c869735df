#pragma once
// The kernel-term sums of one pair of different GP outputs in a single pass. The blocked path
// of moment_matching.cpp forms each block of kernel terms Q(i, j) with a matrix product, takes
// its exponentials, and reads it twice more for the sums: four trips through memory per term,
// and matrix products whose inner size is only the input dimension. Here each term is formed,
// exponentiated and added into its sums while it is in a register.
#include "pilco/core/types.hpp"

namespace pilco::internal {

/// With Q(i, j) = exp(u_i + w_j + A_i . B_j) (the separable pair exponent) and
/// Omega = diag(betaA) Q diag(betaB):
///   value = sum_ij Omega(i, j), and with `derivs`
///   r = Omega 1, c = Omega' 1, OmegaB = Omega B.
/// Returns false, computing nothing, where this build has no fused kernel for B's column
/// count (no AVX2 and FMA, or more than 16 inputs); the caller then takes the blocked path.
bool fusedSeparableSums(const Mat& A, const Vec& u, const Mat& B, const Vec& w, const Vec& betaA,
                        const Vec& betaB, bool derivs, double& value, Vec& r, Vec& c, Mat& OmegaB);

/// The diagonal pair: Q(i, j) = exp(u_i + w_j + A_i . B_j) and W symmetric (n x n), so that
/// Omega = W .* Q is; only the terms on and above the diagonal are formed.
///   value = sum_ij Omega(i, j), r = Omega 1 (= Omega' 1), and with `derivs` OmegaB = Omega B.
/// Returns false, as fusedSeparableSums, where there is no fused kernel.
bool fusedSymmetricSums(const Mat& A, const Vec& u, const Mat& B, const Vec& w, const Mat& W,
                        bool derivs, double& value, Vec& r, Mat& OmegaB);

}  // namespace pilco::internal
