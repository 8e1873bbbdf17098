# A small falsifying region (docs/falsify.md#the-shipped-examples): the dead-band law on the
# paper's helix for 8 s, with its estimate of the mass (the vehicle is 1 kg) and the vehicle's
# drag searched. "Within 1.6 cm of the helix from 5 s on" breaks only where the law believes
# the vehicle much lighter than it is — a corner of the box.
#   quadtwist falsify falsifications/deadband-mass-estimate.yaml --out results/deadband-mass-estimate
# The same budget and runs searched at random, for comparison:
#   quadtwist falsify falsifications/deadband-mass-estimate.yaml --algorithm random --out results/deadband-random
falsify:
  base: paper-deadband
  set: {duration: 8}
  requirements:
    near: "always[5, 8] (e_p <= 0.016)"
  requirement: near
  search:
    controller.model.mass: [0.5, 1.5]
    vehicle.drag: [0, 1.5]
  optimizer: {algorithm: auto, max_evaluations: 40, seed: 1}
  runs: 20
  stop: first
