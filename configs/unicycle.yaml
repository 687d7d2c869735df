# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# Unicycling: a robotic unicycle (wheel, frame, turntable) balances upright and stays at the
# origin, using the wheel motor and the turntable motor. A rollout ends when the roll or pitch
# exceeds 90 degrees (it has fallen over). Settings of the original package's
# settings_unicycle.m (linear policy, 10 random rollouts).
name: unicycle
seed: 1

plant:
  type: unicycle
  equations: physical                 # "original" reproduces dynamics_unicycle.m exactly
  sampling_time: 0.15
  control_hold: zoh
  # dtheta dphi dpsiw dpsif dpsit: 0.01; x y theta phi psiw psif psit: 0.003
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01, 0.01,
                          0.003, 0.003, 0.003, 0.003, 0.003, 0.003, 0.003]
  constraints:
    - {state: theta, min: -1.5707963267948966, max: 1.5707963267948966}   # roll
    - {state: psif, min: -1.5707963267948966, max: 1.5707963267948966}    # pitch

indices:
  # roll, yaw, wheel, pitch and turntable rates, the origin in the unicycle's frame, roll,
  # yaw and pitch (the original's dyno)
  state: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif]
  angles: []
  dynamics_inputs: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, psif]
  policy_inputs: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif]
  difference_targets: [dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif]

start:
  # in the plant's ODE state order: dtheta dphi dpsiw dpsif dpsit x y theta phi psiw psif psit
  mean: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  std: [0.02, 0.02, 0.02, 0.02, 0.02, 0.1, 0.1, 0.02, 0.02, 0.02, 0.02, 0.02]

policy:
  type: linear                        # conCat(conlin, gSat)
  max_control: [10, 50]               # turntable, wheel [N m]
  initial_weight_std: 0.01

cost:
  type: unicycle_distance             # loss_unicycle
  wheel_radius: 0.22
  rod_length: 0.81
  width: 1

dynmodel:
  type: gp
  inducing_points: 300
  full_iterations: 300
  sparse_iterations: 300

learning:
  horizon: 67                         # T = 10 s
  random_rollouts: 10
  random_action_scale: 0.2            # the original's random actions within u_max / 5
  iterations: 40
  success:                            # solved: it balances for the whole 10 s (a fall, |roll| or
    cost_below: 1                     #   |pitch| beyond pi/2, ends the rollout: a failure) and is
    over_last: 1.0                    #   upright over the last second: roll and pitch within
    states:                           #   pi/10 (18 deg; the rod's top at >= 90% of its height).
      - {state: theta, min: -0.3141592653589793, max: 0.3141592653589793}   # roll
      - {state: psif, min: -0.3141592653589793, max: 0.3141592653589793}    # pitch
                                      # cost_below 1: the saturating cost is below 1 anywhere, so
                                      # the distance from the origin (in the cost) is not tested
  optimiser:
    max_iterations: 150
    max_evaluations: 150              # the original's opt.length = -150: 150 evaluations
    evaluations_per_iteration: 20     # the original's MFEPLS for this scenario
    # Off: with a budget of evaluations, refusing trial points unevaluated saves no time (each
    # search still spends its 150) but lets it go further on a model of a few dozen transitions.
    # Measured on seed 1: not solved in 40 iterations with it on, solved at trial 18 with it off.
    skip_predicted_rejections: false
    fresh_starts: 2                   # two searches from random policies beside the previous one,
    fresh_starts_until_solved: true   #   until a trial has solved the task, kept only when 10%
    fresh_start_margin: 0.1           #   below the previous policy's J (as the cart-pole's; seed 2
                                      #   solved at trial 16, not in 40 iterations without them)
