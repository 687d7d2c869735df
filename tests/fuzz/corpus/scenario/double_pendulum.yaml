# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# Double pendulum with two actuators: torques at the shoulder and the elbow swing both links
# up from hanging down and balance them upright (angles from upright). Settings of the
# original package's settings_dp.m.
name: double_pendulum
seed: 1

plant:
  type: double_pendulum
  parameters: {link1_mass: 0.5, link2_mass: 0.5, link1_length: 0.5, link2_length: 0.5,
               friction1: 0, friction2: 0, gravity: 9.82}
  sampling_time: 0.1
  control_hold: zoh
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]

indices:
  state: [dtheta1, dtheta2, theta1, theta2]
  angles: [theta1, theta2]
  dynamics_inputs: [dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]
  policy_inputs: [dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]
  difference_targets: [dtheta1, dtheta2, theta1, theta2]

start:
  mean: [0, 0, 3.141592653589793, 3.141592653589793]
  std: [0.1, 0.1, 0.01, 0.01]

policy:
  type: rbf
  basis_functions: 100
  max_control: [2, 2]                 # shoulder, elbow [N m]

cost:
  type: double_pendulum_distance      # loss_dp
  link_lengths: [0.5, 0.5]
  width: 0.5

dynmodel:
  type: gp
  inducing_points: 300

learning:
  horizon: 30                         # T = 3 s
  random_rollouts: 1
  iterations: 20
  success:                            # solved: both links stay near upright
    cost_below: 0.2
    over_last: 1.0                    # the last second of the 3 s horizon
  optimiser:
    max_iterations: 150
    # At most 1 per iteration and parameter: with longer quasi-Newton steps the first policy
    # search carried the RBF length-scales off to a constant policy (seed 1: log length-scales
    # from 0 to 3661 in one step, no trial solved in 11); with 1, seed 1 is solved at trial 13.
    max_step: 1
