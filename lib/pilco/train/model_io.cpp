#include "pilco/train/model_io.hpp"

#include "pilco/core/error.hpp"
#include "pilco/scenario/spec.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco {

GpTrainingSettings trainingSettings(const Scenario& sc) {
  const DynamicsModelSettings& m = sc.dynamicsModel;
  GpTrainingSettings s;
  s.inducingPoints = m.inducingPoints;
  s.sharedInducing = m.sharedInducing;
  s.fullIterations = m.fullIterations;
  s.sparseIterations = m.sparseIterations;
  s.signalToNoise = m.signalToNoise;
  s.lengthScaleRatio = m.lengthScaleRatio;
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
                                           static_cast<long>(r.sparseEvaluations), statusText(r.sparseStatus)};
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
  GpModel model;
  model.hyp = f.hyper_parameters;
  model.inputs = f.training_inputs;
  model.targets = f.training_targets;
  model.induce = f.inducing_inputs;
  model.validate();
  return model;
}

}  // namespace pilco
