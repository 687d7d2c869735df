// libFuzzer harness of the dynamics-model file reader: the fuzz bytes are the text of a model
// file, parsed (parseModelYaml, what readModelFile does after reading the file) and checked
// against the context scenario as `pilco predict/learn/evaluate` do (gpModelFromFile: names,
// shapes, GpModel::validate). See fuzz_common.hpp for what is caught and what is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/train/model_io.hpp"

namespace {

constexpr const char* kSource = "fuzz-model.yaml";

bool same(const pilco::ModelOutputDiagnostics& a, const pilco::ModelOutputDiagnostics& b) {
  using pilco::fuzz::sameBits;
  return a.output == b.output && sameBits(a.noise_std, b.noise_std) && sameBits(a.signal_std, b.signal_std) &&
         sameBits(a.signal_to_noise, b.signal_to_noise) && sameBits(a.objective_before, b.objective_before) &&
         sameBits(a.objective_after, b.objective_after) && a.iterations == b.iterations && a.status == b.status &&
         sameBits(a.seconds, b.seconds);
}

bool same(const pilco::ModelFileData& a, const pilco::ModelFileData& b) {
  using pilco::fuzz::sameBits;
  if (a.inputs != b.inputs || a.outputs != b.outputs || !sameBits(a.hyper_parameters, b.hyper_parameters) ||
      !sameBits(a.training_inputs, b.training_inputs) || !sameBits(a.training_targets, b.training_targets) ||
      a.inducing_inputs.size() != b.inducing_inputs.size() || a.diagnostics.size() != b.diagnostics.size() ||
      !sameBits(a.training_seconds, b.training_seconds) ||
      a.inducing_training.has_value() != b.inducing_training.has_value()) {
    return false;
  }
  for (std::size_t k = 0; k < a.inducing_inputs.size(); ++k) {
    if (!sameBits(a.inducing_inputs[k], b.inducing_inputs[k])) return false;
  }
  for (std::size_t k = 0; k < a.diagnostics.size(); ++k) {
    if (!same(a.diagnostics[k], b.diagnostics[k])) return false;
  }
  if (a.inducing_training) {
    const auto& x = *a.inducing_training;
    const auto& y = *b.inducing_training;
    if (!sameBits(x.objective_before, y.objective_before) || !sameBits(x.objective_after, y.objective_after) ||
        x.iterations != y.iterations || x.evaluations != y.evaluations || x.status != y.status) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)pilco::fuzz::contextScenario();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pilco::fuzz::InputScope scope(data, size);
  if (pilco::fuzz::skipKnownYamlHang(pilco::fuzz::asText(data, size))) return 0;
  using namespace pilco;
  const std::string_view text = fuzz::asText(data, size);
  fuzz::expectAnyOutcome([&] {
    const ModelFileData model = parseModelYaml(text, kSource);
    if (fuzz::roundTrip()) {
      fuzz::checkRoundTrip(
          model, [](const ModelFileData& d) { return formatModelYaml(d); },
          [](const std::string& t) { return parseModelYaml(t, "round-trip.yaml"); },
          [](const ModelFileData& a, const ModelFileData& b) { return same(a, b); }, "model file");
    }
    const GpModel gp = gpModelFromFile(fuzz::contextScenario(), model, kSource);
    (void)gp;
  });
  return 0;
}
