# An empty grid list.
scenarios: [../../../configs/pendulum.yaml]
seeds: [1]
grid: {learning.horizon: []}
