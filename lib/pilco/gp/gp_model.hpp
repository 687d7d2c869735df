#pragma once
// A GP regression model with one independent GP per output dimension and an SE-ARD kernel:
//   k_a(x, x') = sf_a^2 exp(-(x - x')' Lambda_a^{-1} (x - x') / 2) + sn_a^2 [x == x'],
//   Lambda_a = diag(ell_a^2).
// Hyper-parameters are stored as in the original package: hyp is (D + 2) x E, column a holds
// [log ell_a (D); log sf_a; log sn_a].
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

struct GpModel {
  Mat hyp;      ///< (D + 2) x E log-hyper-parameters
  Mat inputs;   ///< n x D training inputs
  Mat targets;  ///< n x E training targets
  /// Inducing inputs of the FITC approximation: empty (full GP), one np x D matrix shared by
  /// all outputs, or E matrices, one per output.
  std::vector<Mat> induce;

  [[nodiscard]] Index inputDim() const { return inputs.cols(); }
  [[nodiscard]] Index outputDim() const { return targets.cols(); }
  [[nodiscard]] Index size() const { return inputs.rows(); }
  [[nodiscard]] bool sparse() const { return !induce.empty() && induce.front().rows() > 0; }

  /// Throws InvalidArgument if shapes disagree or anything is not finite.
  void validate() const;
};

/// SE-ARD kernel matrix sf^2 exp(-maha/2) between the rows of a and b for one output's
/// log-hyper-parameters (the first D + 1 entries of a hyp column are used).
Mat seArdKernel(const Mat& a, const Mat& b, const Vec& hypColumn);

}  // namespace pilco
