# effective scenario of ../../../configs/unicycle.yaml (every default filled in)
name: unicycle
seed: 1
plant:
  type: unicycle
  parameters:
    wheel_mass: 1
    wheel_radius: 0.225
    wheel_inertia_axial: 0.0242
    wheel_inertia_spin: 0.0484
    frame_mass: 23.5
    frame_com_to_wheel: 0.54
    frame_inertia_i: 0.4248
    frame_inertia_j: 0.4608
    frame_inertia_k: 0.8292
    turntable_mass: 10
    turntable_to_frame_com: 0.27
    turntable_inertia_axial: 1.3
    turntable_inertia_spin: 0.2
    gravity: 9.82
  equations: physical
  sampling_time: 0.15
  control_hold: zoh
  hold_time: 0.15
  ode_relative_tolerance: 1e-12
  ode_absolute_tolerance: 1e-12
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01, 0.01, 0.003, 0.003, 0.003, 0.003, 0.003, 0.003, 0.003]
  constraints:
    - state: theta
      min: -1.5707963267948966
      max: 1.5707963267948966
    - state: psif
      min: -1.5707963267948966
      max: 1.5707963267948966
indices:
  state: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif]
  angles: []
  dynamics_inputs: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, psif]
  policy_inputs: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif]
  difference_targets: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif]
start:
  mean: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  std: [0.02, 0.02, 0.02, 0.02, 0.02, 0.1, 0.1, 0.02, 0.02, 0.02, 0.02, 0.02]
  extra_means: []
policy:
  type: linear
  initial_weight_std: 0.01
  max_control: [10, 50]
  squash: true
cost:
  type: unicycle_distance
  wheel_radius: 0.22
  rod_length: 0.81
  width: 1
  exploration: 0
  discount: 1
dynmodel:
  type: gp
  inducing_points: 300
  shared_inducing: true
  full_iterations: 300
  sparse_iterations: 300
  signal_to_noise: 1000
  length_scale_ratio: 100
learning:
  horizon: 67
  random_rollouts: 10
  random_action_scale: 0.2
  iterations: 40
  optimiser:
    max_iterations: 150
    max_evaluations: 150
    tolerance: 1e-06
    memory: 100
    quasi_newton_scaling: step
    evaluations_per_iteration: 20
    stall_iterations: 20
    stall_tolerance: 1e-04
    max_seconds: 0
    max_step: 10
    restart_when_stuck: true
    fresh_starts: 0
  success:
    cost_below: 0.2
    over_last: 1
