# Nothing to find (docs/falsify.md#the-shipped-examples): the box of deadband-mass-estimate.yaml
# against a looser bound, 3 cm, which no point of the box breaks. Every run says "not
# falsified in 40 evaluations; closest ρ = …": a search proves nothing, so it never says "holds".
#   quadtwist falsify falsifications/deadband-nothing.yaml --out results/deadband-nothing
falsify:
  base: paper-deadband
  set: {duration: 8}
  requirements:
    near: "always[5, 8] (e_p <= 0.03)"
  requirement: near
  search:
    controller.model.mass: [0.5, 1.5]
    vehicle.drag: [0, 1.5]
  optimizer: {algorithm: auto, max_evaluations: 40, seed: 1}
  runs: 20
  stop: first
