# expect: field 'start.extra_means': has a row of 3 entries, but the cart_pole plant has 4 ODE states
# schema: loader only (the length of each row of a matrix)
plant:
  type: cart_pole
  sampling_time: 0.1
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
  extra_means:
    - [0, 0, 0, 0]
    - [0.5, 0, 0]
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
