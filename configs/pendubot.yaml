# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# Pendubot swing-up: a double pendulum with a torque at the shoulder only (the elbow swings
# freely) must swing both links up from hanging down and balance them upright. Angles are
# measured from upright, so the start is (pi, pi). Settings of the original package's
# settings_pendubot.m, but for the cost's widths (below).
name: pendubot
seed: 1

plant:
  type: pendubot
  parameters: {link1_mass: 0.5, link2_mass: 0.5, link1_length: 0.5, link2_length: 0.5,
               friction1: 0, friction2: 0, gravity: 9.82}
  sampling_time: 0.05
  control_hold: zoh
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]

indices:
  state: [dtheta1, dtheta2, theta1, theta2]
  angles: [theta1, theta2]
  dynamics_inputs: [dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]
  policy_inputs: [dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]
  difference_targets: [dtheta1, dtheta2, theta1, theta2]

start:
  mean: [0, 0, 3.141592653589793, 3.141592653589793]   # both links hanging down
  std: [0.1, 0.1, 0.01, 0.01]

policy:
  type: rbf
  basis_functions: 200
  max_control: [3.5]                  # [N m]

cost:
  type: double_pendulum_distance      # loss_pendubot: outer tip to upright
  link_lengths: [0.5, 0.5]
  # The original's width 0.25 averaged with a wide one. At 0.25 alone the hanging tip (2 m from
  # upright) costs 1 - e^-32, the cost is flat where the search starts and it stalls; width 1
  # gives a gradient from the start, width 0.25 the precision to balance. The task's test stays
  # at 0.25 (learning.success.at_width).
  width: [0.25, 1]

dynmodel:
  type: gp
  inducing_points: 300

learning:
  horizon: 60                         # T = 3 s
  random_rollouts: 1
  iterations: 40
  success:                            # solved: both links stay near upright
    cost_below: 0.2
    at_width: 0.25                    # the test of the original's width
    over_last: 1.0                    # the last second of the 3 s horizon
  optimiser:
    max_iterations: 150
    evaluations_per_iteration: 20     # the original's MFEPLS for this scenario
