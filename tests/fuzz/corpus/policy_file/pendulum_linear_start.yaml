type: linear
inputs: [dtheta, sin(theta), cos(theta)]
max_control: [2.5]
weights:
  - [0.1, -0.2, 0.05]
bias: [0.1]
