# yaml-language-server: $schema=../../schemas/sweep.schema.json
# pilco sweep: the pendulum with two horizons and without its fresh starts, three seeds each.
#   pilco sweep examples/sweeps/pendulum.yaml --out sweeps/pendulum -j 2
scenarios: [../../configs/pendulum.yaml]     # relative to this file
seeds: {from: 1, to: 3}
set:                                         # every job
  learning.optimiser.max_iterations: 50
grid:                                        # every combination: 2 jobs per seed
  learning.horizon: [30, 40]
variants:                                    # and one more per seed
  - {name: one-search, set: {learning.optimiser.fresh_starts: 0}}
iterations: 10
stop_when_solved: true
