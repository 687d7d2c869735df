type: linear
inputs: [x, v, dtheta, sin(theta), cos(theta)]
max_control: [10]
weights: [[0, 0, 0, 0, 0]]
bias: [0]
