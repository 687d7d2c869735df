# A negative seed.
scenarios: [../../../configs/pendulum.yaml]
seeds: [-1]
