# A linear policy file with a key of the rbf type.
type: linear
inputs: [x, v]
max_control: []
weights: [[0.5, -1]]
bias: [0.25]
centres: [[0.5, 1]]
