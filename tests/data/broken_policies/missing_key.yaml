# An rbf policy file without its log_hyper.
type: rbf
inputs: [x, v]
max_control: [10]
centres: [[0.5, 1], [-1, 2]]
targets: [[3], [4]]
