# expect: cost 'cart_pole_distance' needs the variable 'x' in indices.state
# schema: loader only (what a cost needs is known to the cost, not to the schema)
plant:
  type: cart_pole
  sampling_time: 0.1
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]
indices:
  state: [v, dtheta, theta]
  angles: [theta]
  dynamics_inputs: [v, dtheta, sin(theta), cos(theta)]
  policy_inputs: [v, dtheta, sin(theta), cos(theta)]
  difference_targets: [v, dtheta, theta]
start:
  mean: [0, 0, 0, 0]
  std: [0.1, 0.1, 0.1, 0.1]
policy:
  type: rbf
  max_control: [10]
cost:
  type: cart_pole_distance
dynmodel:
  type: gp
learning:
  horizon: 40
  iterations: 15
