# A control limit that is not positive.
type: linear
inputs: [x, v]
max_control: [0]
weights: [[0.5, -1]]
bias: [0.25]
