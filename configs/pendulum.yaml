# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# Pendulum swing-up: a pendulum driven by a limited torque at its joint must swing up from
# hanging down and balance upright. The torque limit (2.5 N m) is below the 4.9 N m needed to
# lift it directly, so the policy has to pump energy in. Settings of the original package's
# settings_pendulum.m; the sampling time 0.1 s is that of the package version the reference
# numbers were computed with (a0b48b7).
name: pendulum
seed: 1

plant:
  type: pendulum
  parameters: {mass: 1, length: 1, friction: 0.01, gravity: 9.82}
  sampling_time: 0.1
  control_hold: zoh
  measurement_noise_std: [0.1, 0.01]  # plant.noise = diag([0.1^2 0.01^2])

indices:
  state: [dtheta, theta]
  angles: [theta]
  dynamics_inputs: [dtheta, sin(theta), cos(theta)]
  policy_inputs: [dtheta, sin(theta), cos(theta)]
  difference_targets: [dtheta, theta]

start:
  mean: [0, 0]                        # hanging down, at rest
  std: [0.1, 0.1]                     # S0 = 0.01 I

policy:
  type: rbf
  basis_functions: 30
  max_control: [2.5]                  # [N m]

cost:
  type: pendulum_distance             # loss_pendulum: tip to upright
  length: 1
  width: 0.5

dynmodel:
  type: gp
  inducing_points: 300                # FITC from 300 transitions on (trial 8), as the original

learning:
  horizon: 40                         # T = 4 s
  random_rollouts: 1
  iterations: 20
  success:                            # solved: the tip stays near upright
    cost_below: 0.2                   #   (immediate cost of the noise-free state < 0.2)
    over_last: 1.0                    #   over the last second of the 4 s horizon
  optimiser:
    max_iterations: 75
    fresh_starts: 2                   # two searches from random policies beside the previous one,
    fresh_starts_until_solved: true   #   until a trial has solved the task (seeds 1-30 by trial 3)
