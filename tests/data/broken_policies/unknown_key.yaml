# An rbf policy file with a key no policy type has.
type: rbf
inputs: [x, v]
max_control: [10]
centres: [[0.5, 1], [-1, 2]]
targets: [[3], [4]]
log_hyper: [[0.1], [0.2], [0], [-4.6]]
gain: [[1, 2]]
