# expect: field 'plant.sampling_time': expected a number > 0 and <= 3600, got '-0.1'
# schema: rejects
plant:
  type: cart_pole
  sampling_time: -0.1
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]
indices:
  state: [x, v, dtheta, theta]
  angles: [theta]
  dynamics_inputs: [x, v, dtheta, sin(theta), cos(theta)]
  policy_inputs: [x, v, dtheta, sin(theta), cos(theta)]
  difference_targets: [x, v, dtheta, theta]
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
