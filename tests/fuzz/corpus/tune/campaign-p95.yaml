tune:
  base: paper-wind
  controller: stsmc
  parameters:
    controller.lambda1[0:3]: [0.5, 10]
    controller.lambda2[0:3]: [0.1, 20]
  objective: {metric: steady_rmse_p}
  evaluate_on: {campaign: {flights: 3, seed: 9, vary: {vehicle.mass: {normal: [1, 0.1], min: 0.7}}}}
  validate_on: {flights: 2, seed: 10}
  aggregate: p95
  optimizer: {algorithm: isres, max_evaluations: 10, seed: 4}
