# Overrides that are not a map.
scenarios: ../../../configs/pendulum.yaml
seeds: {from: 1, to: 2}
set: [learning.horizon, 3]
