# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# The pendulum of configs/pendulum.yaml, its equation of motion written in the file as a
# `type: ode` plant: the way to learn a nonlinear system of your own without compiling.
# Its rollouts agree with the built-in plant's to 1e-10 (the cli test `ode-plant`).
name: pendulum_ode
seed: 1

plant:
  type: ode                           # the right-hand side written here, not compiled in
  parameters:
    state_names: [dtheta, theta]
    controls: 1                       # named u
    angles: [theta]
    constants:
      - {name: m, value: 1}           # mass [kg]
      - {name: l, value: 1}           # length [m]
      - {name: b, value: 0.01}        # friction [N m s]
      - {name: g, value: 9.82}        # gravity [m/s^2]
    derivatives:                      # d/dt of each state, in state_names order
      - (u - b*dtheta - 0.5*m*g*l*sin(theta)) / (m*l*l/3)
      - dtheta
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
