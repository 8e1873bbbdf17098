tune:
  base: paper
  controller: astsmc
  parameters:
    controller.beta1[0:3]: [0.1, 20]
    controller.mu: [0.001, 0.5]
  objective: {metric: settling_time, plus: {chattering_u1: 0.001, saturation_share: 1}}
  evaluate_on: nominal
  optimizer: {algorithm: neldermead, max_evaluations: 3}
