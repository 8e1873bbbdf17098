tune:
  base: paper-deadband
  controller: pid
  parameters:
    controller.kp[0:3]: [1, 20]
    controller.kd[2]: {bounds: [0.5, 10], log: true}
  objective: {metric: iae_p, plus: {energy_u1: 0.0001, max_tilt_deg: 0.01}}
  evaluate_on: nominal
  aggregate: max
  optimizer: {algorithm: bobyqa, max_evaluations: 5, seed: 2}
