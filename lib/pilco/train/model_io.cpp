#include "pilco/train/model_io.hpp"

#include <cmath>

#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco {

GpTrainingSettings trainingSettings(const Scenario& sc) {
  GpTrainingSettings s;
  static_cast<GpTrainingOptions&>(s) = sc.dynamicsModel;
  s.seed = sc.seed;
  return s;
}

ModelFileData modelFileData(const Scenario& sc, const GpTrainingResult& r) {
  ModelFileData f;
  f.inputs = modelInputNames(sc);
  f.outputs = sc.predicted;
  f.hyper_parameters = r.model.hyp;
  f.training_inputs = r.model.inputs;
  f.training_targets = r.model.targets;
  f.inducing_inputs = r.model.induce;
  f.training_seconds = r.seconds;
  // Only when the inducing inputs were optimised: a start set that could not be factorised
  // has no objective to record.
  if (r.sparse && r.sparseStatus != OptimiserStatus::StartPointNotFactorisable) {
    f.inducing_training = InducingTraining{r.sparseObjectiveBefore, r.sparseObjectiveAfter,
                                           static_cast<long>(r.sparseIterations),
                                           static_cast<long>(r.sparseEvaluations), statusText(r.sparseStatus),
                                           inducingObjectiveKey(r.sparseObjective)};
  }
  for (std::size_t a = 0; a < r.outputs.size(); ++a) {
    const OutputTraining& o = r.outputs[a];
    ModelOutputDiagnostics d;
    d.output = sc.predicted[a];
    d.noise_std = o.noiseStd;
    d.signal_std = o.signalStd;
    d.signal_to_noise = o.signalToNoise;
    d.objective_before = o.objectiveBefore;
    d.objective_after = o.objectiveAfter;
    d.iterations = static_cast<long>(o.iterations);
    d.status = statusText(o.status);
    d.seconds = o.seconds;
    f.diagnostics.push_back(d);
  }
  return f;
}

GpModel gpModelFromFile(const Scenario& sc, const ModelFileData& f, const std::string& source) {
  if (f.inputs != modelInputNames(sc)) {
    throw InvalidArgument(source + ": the model's inputs [" + spec::joinNames(f.inputs) + "]" +
                          " are not the scenario's dynamics inputs and controls " +
                          "[" + spec::joinNames(modelInputNames(sc)) + "]");
  }
  if (f.outputs != sc.predicted) {
    throw InvalidArgument(source + ": the model's outputs [" + spec::joinNames(f.outputs) + "]" +
                          " are not the scenario's indices.state [" + spec::joinNames(sc.predicted) + "]");
  }
  // Log hyper-parameters whose squares exp(2 h) are no normal doubles make a length-scale or a
  // standard deviation 0 or infinite to the arithmetic: refused here, naming the entry, rather
  // than failing later in a factorisation that cannot say which file was to blame.
  constexpr double kMaxLogHyperParameter = 350;
  const Index D = static_cast<Index>(f.inputs.size());
  for (Index i = 0; i < f.hyper_parameters.rows(); ++i) {
    for (Index j = 0; j < f.hyper_parameters.cols(); ++j) {
      const double h = f.hyper_parameters(i, j);
      if (std::abs(h) <= kMaxLogHyperParameter) continue;
      const std::string what = i < D ? "log length-scale of " + f.inputs[static_cast<std::size_t>(i)]
                                     : (i == D ? "log signal std" : "log noise std");
      throw InvalidArgument(source + ": hyper_parameters row " + std::to_string(i + 1) + " (" + what +
                            "), output " + f.outputs[static_cast<std::size_t>(j)] + ": " + formatShortest(h) +
                            " is outside [-350, 350], where its square " +
                            (h < 0 ? "underflows to 0" : "overflows"));
    }
  }
  GpModel model;
  model.hyp = f.hyper_parameters;
  model.inputs = f.training_inputs;
  model.targets = f.training_targets;
  model.induce = f.inducing_inputs;
  model.validate();
  return model;
}

}  // namespace pilco
