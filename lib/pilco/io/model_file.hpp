#pragma once
// Dynamics-model files (YAML): a trained GP model (hyper-parameters, training set, optional
// FITC inducing inputs) with the diagnostics of its training. The data is kept neutral (plain
// matrices), so that reading and writing do not depend on the gp library; the caller builds
// the GpModel from it (hyper_parameters -> hyp, training_inputs -> inputs, training_targets ->
// targets, inducing_inputs -> induce).
//
// Layout, as written (D inputs, E outputs, n training points, m inducing inputs per set):
//
//   # pilco dynamics model
//   inputs: [x, v, dtheta, sin(theta), cos(theta), u]  # the D inputs: dynamics inputs, then controls
//   outputs: [x, v, dtheta, theta]                     # the E predicted variables
//   hyper_parameters:        # D + 2 rows of E numbers: the log length-scales, log signal std and
//     - [0.2, 1.1, -0.3, 2]  #   log noise std, one column per output
//     - ...
//   training_inputs:         # n rows of D numbers
//     - [0, 0, 0, 0, 1, 3.5]
//     - ...
//   training_targets:        # n rows of E numbers
//     - [0.01, 0.2, -0.5, 0.03]
//     - ...
//   inducing_inputs: []      # full GP; or a list of 1 set (shared by all outputs) or E sets
//                            #   (one per output), each a list of m rows of D numbers, e.g.
//                            #   inducing_inputs:
//                            #     - # output x
//                            #       - [0.1, -0.2, 0.3, 0.9, 0.4, 1]
//                            #       - ...
//                            #     - # output v
//                            #       - ...
//   training_seconds: 1.25   # optional (0 when absent)
//   inducing_training:       # optional, FITC only: the optimisation of the inducing inputs
//     {objective_before: -3180.3, objective_after: -3239.8, iterations: 307, evaluations: 325, status: Stalled}
//     # and `objective: vfe` when the inducing inputs were trained to the variational bound
//     # (dynmodel.sparse_objective); absent: FITC's evidence
//   diagnostics:             # optional: [] or one entry (one line) per output, in the order of 'outputs'
//     - {output: x, noise_std: 0.01, signal_std: 1.5, signal_to_noise: 150, objective_before: 12.5,
//        objective_after: -310.25, iterations: 42, status: Solve_Succeeded, seconds: 0.3}
//     - ...
//
// In the diagnostics, noise_std = exp(log noise std), signal_std = exp(log signal std),
// signal_to_noise = signal_std / noise_std, the objectives are the penalised negative log
// marginal likelihood before and after the optimisation, and iterations, status and seconds
// describe the optimiser's run for that output. They are a record only: the reader does not
// compare them with hyper_parameters.
//
// Any YAML spelling of the same structure is read (flow or block lists, keys in any order).
// Numbers are written in the shortest form that reads back as exactly the same double
// (number_text.hpp; -0.0 is written "-0.0"), so a file round-trips bit for bit. Writing and
// reading take time linear in the size of the file.
//
// modelFileSpec() describes this layout once: the reader validates a file against it (keys,
// kinds of values, numbers), then checks the shapes that tie fields together; it is also the
// JSON Schema (`pilco schema --file model`, schemas/model.schema.json).
//
// Reading is strict; every problem is an InvalidArgument whose message starts with
// "<source>:<line>:<column>:" (1-based) where the position is known, and names the field:
//   "model.yaml:25:5: field 'training_inputs': row 12 has 5 numbers, expected 6 (one per input)"
// Rejected: invalid YAML, more than one document, unknown, duplicate or missing keys (also
// inside a diagnostics entry), values of the wrong kind (a scalar where a list is expected, a
// quoted string where a number is expected, a fraction as the iteration count), numbers that
// are not finite (.nan, .inf) or out of the range of double, invalid or duplicate names in
// 'inputs' or 'outputs' (the column-name rules of trajectory files: letters, digits and
// _ . ( ) [ ] -), no inputs, outputs or training points, and inconsistent shapes: rows of the
// wrong length, hyper_parameters rows != D + 2, training_targets rows != training_inputs rows,
// a number of inducing sets other than 0, 1 or E, an empty inducing set or sets of different
// sizes, a number of diagnostics entries other than 0 or E, a diagnostics entry whose output
// is not the name at the same place in 'outputs'. Also rejected: negative stds, ratios,
// iteration counts or times, and a status that is empty or not printable ASCII; an
// inducing_training record without inducing inputs, or with unknown, duplicate or missing keys.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/types.hpp"
#include "pilco/io/spec.hpp"

namespace pilco {

/// How the training of one output's GP went.
struct ModelOutputDiagnostics {
  std::string output;             // the output's name (as in ModelFileData::outputs)
  double noise_std = 0.0;         // exp(log noise std)
  double signal_std = 0.0;        // exp(log signal std)
  double signal_to_noise = 0.0;   // signal_std / noise_std
  double objective_before = 0.0;  // penalised negative log marginal likelihood, initial
  double objective_after = 0.0;   //   and optimised
  long iterations = 0;            // optimiser iterations
  std::string status;             // the optimiser's final status, e.g. "Solve_Succeeded"
  double seconds = 0.0;           // wall-clock time of this output's optimisation
};

/// How the optimisation of the FITC inducing inputs went (the FITC negative log evidence, or
/// the VFE bound).
struct InducingTraining {
  double objective_before = 0.0;
  double objective_after = 0.0;
  long iterations = 0;
  long evaluations = 0;
  std::string status;  // e.g. "Stalled", "Maximum_Iterations_Exceeded"
  std::string objective = "fitc";  // "fitc" or "vfe"; written only when "vfe"
};

struct ModelFileData {
  std::vector<std::string> inputs;   // D names (the dynamics inputs, then the controls)
  std::vector<std::string> outputs;  // E names
  Mat hyper_parameters;              // (D + 2) x E: log length-scales, log signal std, log noise std
  Mat training_inputs;               // n x D
  Mat training_targets;              // n x E
  std::vector<Mat> inducing_inputs;  // empty: full GP; 1 set (m x D) shared by all outputs; or E sets
  std::vector<ModelOutputDiagnostics> diagnostics;  // empty or one per output
  double training_seconds = 0.0;                    // total training time (0: unknown)
  std::optional<InducingTraining> inducing_training;  // FITC models trained here
};

/// The YAML text of `data`. Throws InvalidArgument if the data breaks any of the rules above.
[[nodiscard]] std::string formatModelYaml(const ModelFileData& data);

/// formatModelYaml written with writeFileAtomically. Throws InvalidArgument (bad data,
/// message naming the file) or IoError (filesystem).
void writeModelFile(const std::filesystem::path& path, const ModelFileData& data);

/// Parses a model file's text; `sourceName` starts the error messages.
[[nodiscard]] ModelFileData parseModelYaml(std::string_view text, std::string_view sourceName);

/// parseModelYaml of the file's contents, with the path as source name. Throws IoError when
/// the file cannot be read.
[[nodiscard]] ModelFileData readModelFile(const std::filesystem::path& path);

/// What a model file may contain: the one description that reads it (spec::validate checks the
/// structure, kinds and keys; the reader then checks the shapes above that tie fields together)
/// and gives its JSON Schema.
[[nodiscard]] spec::NodePtr modelFileSpec();

/// The JSON Schema of model files (`pilco schema --file model`, schemas/model.schema.json).
[[nodiscard]] std::string modelFileJsonSchema();

/// The keys of a model file, of a diagnostics entry and of the inducing-inputs record, as the
/// spec lists them (for documentation and its checks).
[[nodiscard]] std::vector<std::string> modelFileKeys();
[[nodiscard]] std::vector<std::string> modelDiagnosticsKeys();
[[nodiscard]] std::vector<std::string> modelInducingTrainingKeys();

}  // namespace pilco
