disturbance:
  - {type: step, offset: 1, t_on: 2, t_off: [3, null, 4, null, 5, null]}
  - {type: sine, amplitude: 0.1, omega: 2, phase: 0.3}
substeps: 4
output: {decimation: 10}
