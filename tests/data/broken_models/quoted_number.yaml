# A model file with a quoted number in its training targets.
inputs: [theta, u]
outputs: [theta]
hyper_parameters:
  - [0.5]
  - [1.0]
  - [0.5]
  - [-4.0]
training_inputs:
  - [0.0, 1.0]
  - [0.5, -1.0]
training_targets:
  - [0.1]
  - ["-0.2"]
inducing_inputs: []
