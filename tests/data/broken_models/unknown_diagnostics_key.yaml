# A diagnostics entry with a key a diagnostics entry does not have.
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
  - [-0.2]
inducing_inputs: []
diagnostics:
  - {output: theta, noise_std: 0.02, signal_std: 1.6, signal_to_noise: 80, objective_before: 3, objective_after: -2,
     iterations: 4, state: Solve_Succeeded, seconds: 0.1}
