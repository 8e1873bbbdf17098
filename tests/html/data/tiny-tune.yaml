# A tiny tuning for the report.html browser test (tests/html/browser_check.py): two dead-band
# parameters, the nominal flight, four evaluations.
tune:
  base: paper-deadband
  controller: astsmc
  parameters:
    controller.mu[0:3]: [0.01, 0.2]
    controller.mu[3:6]: [0.01, 0.2]
  objective: {metric: itae_p}
  evaluate_on: nominal
  validate_on: {flights: 2, seed: 4}
  optimizer: {algorithm: bobyqa, max_evaluations: 4, seed: 1}
