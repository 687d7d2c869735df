# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# Cart-pole swing-up: a cart pushed along a track by a force must swing a freely hanging pole
# up and balance it above the track's centre. The settings of the original package's
# settings_cp.m (version 0.9): 10 basis functions and a 0.5 m pole (the seed document's
# chapter 4 shows 100 basis functions and 0.6 m as "typical"; the package uses these).
name: cartpole
seed: 1

plant:
  type: cart_pole
  parameters: {cart_mass: 0.5, pole_mass: 0.5, pole_length: 0.5, friction: 0.1, gravity: 9.82}
  sampling_time: 0.1                  # dt [s]
  control_hold: zoh
  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]   # plant.noise = 0.01^2 I

indices:
  state: [x, v, dtheta, theta]        # dyno: what the GP predicts and the cost sees
  angles: [theta]                     # angi
  dynamics_inputs: [x, v, dtheta, sin(theta), cos(theta)]   # dyni
  policy_inputs: [x, v, dtheta, sin(theta), cos(theta)]     # poli
  difference_targets: [x, v, dtheta, theta]                 # difi

start:                                # p(x0) = N(mu0, S0): cart centred, pole hanging down
  mean: [0, 0, 0, 0]
  std: [0.1, 0.1, 0.1, 0.1]

policy:
  type: rbf                           # conCat(congp, gSat)
  basis_functions: 10                 # nc
  max_control: [10]                   # [N]

cost:
  type: cart_pole_distance            # loss_cp: pole tip to upright above x = 0
  pole_length: 0.5
  width: 0.25
  exploration: 0
  discount: 1

dynmodel:
  type: gp                            # gp1d: full GP, FITC above 300 points
  inducing_points: 300
  full_iterations: 300                # trainOpt
  sparse_iterations: 500

learning:
  horizon: 40                         # T = 4 s
  random_rollouts: 1                  # J
  iterations: 15                      # N
  success:                            # solved: the pole tip stays near upright above x = 0
    cost_below: 0.2                   #   (immediate cost of the noise-free state < 0.2)
    over_last: 1.0                    #   over the last second of the 4 s horizon
  optimiser:
    max_iterations: 150               # opt.length
    fresh_starts: 2                   # two searches from random policies beside the previous one,
    fresh_starts_until_solved: true   #   until a trial has solved the task,
    fresh_start_margin: 0.1           #   kept only when 10% below the previous policy's J (seeds
                                      #   1-20 solved in 15 iterations, against 17 without them)
