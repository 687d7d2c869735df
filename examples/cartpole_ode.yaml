# yaml-language-server: $schema=../schemas/scenario.schema.json
#
# The cart-pole of configs/cartpole.yaml with its equations of motion written in the file
# (`type: ode`). Its rollouts agree with the built-in plant's to 1e-10 (the cli test `ode-plant`).
name: cartpole_ode
seed: 1

plant:
  type: ode
  parameters:
    state_names: [x, v, dtheta, theta]
    angles: [theta]
    constants:
      - {name: M, value: 0.5}         # cart mass [kg]
      - {name: m, value: 0.5}         # pole mass [kg]
      - {name: l, value: 0.5}         # pole length [m]
      - {name: b, value: 0.1}         # friction of the cart [N s/m]
      - {name: g, value: 9.82}
    # [M + m, m l/2 cos(theta); m l/2 cos(theta), m l^2/3] [ddx; ddtheta] = [tau1; tau2],
    # tau1 = u - b v + m l/2 dtheta^2 sin(theta), tau2 = -m l/2 g sin(theta), solved by Cramer's rule.
    derivatives:
      - v
      - ((m*l*l/3)*(u - b*v + 0.5*m*l*dtheta*dtheta*sin(theta)) - (0.5*m*l*cos(theta))*(-0.5*m*l*g*sin(theta))) / ((M + m)*(m*l*l/3) - (0.5*m*l*cos(theta))^2)
      - ((M + m)*(-0.5*m*l*g*sin(theta)) - (0.5*m*l*cos(theta))*(u - b*v + 0.5*m*l*dtheta*dtheta*sin(theta))) / ((M + m)*(m*l*l/3) - (0.5*m*l*cos(theta))^2)
      - dtheta
  sampling_time: 0.1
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
