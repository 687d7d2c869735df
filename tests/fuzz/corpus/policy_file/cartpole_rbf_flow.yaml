{type: rbf, inputs: [x, v, dtheta, "sin(theta)", "cos(theta)"], max_control: [10],
 centres: [[0.1, -0.2, 0.3, 0.9, 0.4], [-0.0, 1e-3, 2, -1, 0]], targets: [[1.5], [-2]],
 log_hyper: [[0], [0], [0], [0], [0], [0.5], [-4.6]]}
