# A policy type that is not registered.
type: mlp
inputs: [x, v]
max_control: []
