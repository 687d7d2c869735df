# A model file whose training inputs are a scalar, not rows.
inputs: [theta, u]
outputs: [theta]
hyper_parameters:
  - [0.5]
  - [1.0]
  - [0.5]
  - [-4.0]
training_inputs: 3
training_targets:
  - [0.1]
  - [-0.2]
inducing_inputs: []
