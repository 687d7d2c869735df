# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# Cart-double-pendulum swing-up: a cart pushed along a track carries a double pendulum, which
# must be swung up from hanging down and balanced upright above the track's centre (angles
# from upright). Settings of the original package's settings_cdp.m. As there, the cost measures
# the tip with links of 1 m although the links of the plant are 0.6 m long.
name: cart_double_pendulum
seed: 1

plant:
  type: cart_double_pendulum
  parameters: {cart_mass: 0.5, link1_mass: 0.5, link2_mass: 0.5, link1_length: 0.6,
               link2_length: 0.6, friction: 0.1, gravity: 9.82}
  sampling_time: 0.05
  control_hold: zoh
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01]

indices:
  state: [x, v, dtheta1, dtheta2, theta1, theta2]
  angles: [theta1, theta2]
  dynamics_inputs: [x, v, dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]
  policy_inputs: [x, v, dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]
  difference_targets: [x, v, dtheta1, dtheta2, theta1, theta2]

start:
  mean: [0, 0, 0, 0, 3.141592653589793, 3.141592653589793]
  std: [0.1, 0.1, 0.1, 0.1, 0.01, 0.01]

policy:
  type: rbf
  basis_functions: 200
  max_control: [20]                   # [N]

cost:
  type: cart_double_pendulum_distance  # loss_cdp
  link_lengths: [1, 1]
  width: 0.5

dynmodel:
  type: gp
  inducing_points: 400

learning:
  horizon: 100                        # T = 5 s
  random_rollouts: 1
  iterations: 40
  success:                            # solved: both links upright above x = 0
    cost_below: 0.2
    over_last: 1.0                    # the last second of the 5 s horizon
  optimiser:
    max_iterations: 150
