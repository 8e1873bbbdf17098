# A small falsification for the report.html check (tests/html/browser_check.py).
falsify:
  base: paper-deadband
  set: {duration: 6}
  requirements: {near: "always[4, 6] (e_p <= 0.016)"}
  search:
    controller.model.mass: [0.5, 1.5]
    vehicle.drag: [0, 1.5]
  optimizer: {algorithm: lhs, max_evaluations: 10, seed: 1}
  runs: 2
  stop: worst
