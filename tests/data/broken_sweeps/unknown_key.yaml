# An unknown key.
scenarios: [../../../configs/pendulum.yaml]
seed: [1]
