#pragma once
// Shared helpers of the GP tests: models from reference cases and random models.
#include "pilco/core/random.hpp"
#include "pilco/gp/gp_model.hpp"
#include "support/reference.hpp"

namespace pilco::test {

inline GpModel gpModelFromReference(const YAML::Node& node) {
  GpModel model;
  model.hyp = matrix(node["hyp"]);
  model.inputs = matrix(node["inputs"]);
  model.targets = matrix(node["targets"]);
  if (model.targets.cols() == 1 && model.targets.rows() != model.inputs.rows()) {
    model.targets.transposeInPlace();
  }
  if (node["induce"]) {
    for (const Mat& page : pages(node["induce"])) model.induce.push_back(page);
  }
  return model;
}

/// A random GP model of the given size with moderately smooth length-scales.
inline GpModel randomGpModel(Rng& rng, Index n, Index D, Index E, Index inducing = 0,
                             bool inducingPerOutput = false) {
  GpModel model;
  model.inputs = rng.normalMatrix(n, D);
  model.targets = rng.normalMatrix(n, E);
  model.hyp.resize(D + 2, E);
  for (Index a = 0; a < E; ++a) {
    for (Index i = 0; i < D; ++i) model.hyp(i, a) = std::log(0.8 + rng.uniform(0.0, 1.2));
    model.hyp(D, a) = std::log(0.5 + rng.uniform());
    model.hyp(D + 1, a) = std::log(0.05 + 0.1 * rng.uniform());
  }
  if (inducing > 0) {
    const Index sets = inducingPerOutput ? E : 1;
    for (Index k = 0; k < sets; ++k) model.induce.push_back(rng.normalMatrix(inducing, D));
  }
  return model;
}

}  // namespace pilco::test
