# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# A scenario for a new system, written from scratch: a 1 kg mass on a spring (2 N/m) with a
# damper (0.5 N s/m), pushed by a force of at most 5 N. The task: move the mass from rest at
# x = 0 to x = 1 m and hold it there (holding it takes 2 N against the spring).
#
# Check it with `pilco check examples/mass_spring_damper.yaml`; simulate it with random forces
# with `pilco rollout examples/mass_spring_damper.yaml --out trial.csv`. `pilco list` shows
# every component and parameter used below.
name: mass_spring_damper
description: move a damped mass on a spring to x = 1 m and hold it there
seed: 7

plant:
  # A linear system is described entirely here: dz/dt = A z + B u with z = (x, v).
  type: linear_system
  parameters:
    state_names: [x, v]           # position [m], velocity [m/s]
    A: [[0, 1],                   # dx/dt = v
        [-2, -0.5]]               # dv/dt = (-k x - c v + u) / m
    B: [[0],
        [1]]
  sampling_time: 0.1              # the policy acts every 0.1 s
  control_hold: zoh               # and its force is held in between
  measurement_noise_std: [0.005, 0.01]

indices:
  state: [x, v]                   # what the dynamics model predicts and the cost sees
  angles: []                      # no angles, so no sin/cos inputs
  dynamics_inputs: [x, v]         # the force is appended automatically
  policy_inputs: [x, v]
  difference_targets: [x, v]      # learn x_{t+1} - x_t: easier than the next state itself

start:                            # N(mean, diag(std^2)) over the plant's states
  mean: [0, 0]
  std: [0.02, 0.02]

policy:
  type: rbf                       # a smooth nonlinear controller, squashed into +-5 N
  basis_functions: 20
  max_control: [5]

cost:
  # 1 - exp(-d^2 / (2 width^2)) with d^2 = (z - target)' W (z - target): mostly the distance
  # to x = 1, a little of the speed, so that the mass arrives at rest.
  type: saturating
  target: [1, 0]
  weights: [[1, 0],
            [0, 0.1]]
  width: 0.25

dynmodel:
  type: gp

learning:
  horizon: 50                     # 5 s per trial
  random_rollouts: 1
  iterations: 10
