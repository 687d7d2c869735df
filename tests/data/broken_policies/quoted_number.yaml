# A linear policy file with a quoted number.
type: linear
inputs: [x, v]
max_control: []
weights: [[0.5, "-1"]]
bias: [0.25]
