type: linear
inputs: [x, v, dtheta, sin(theta), cos(theta)]
max_control: []
weights:
  - [0.5, -1, 2, 0, 1]
bias: [0]
