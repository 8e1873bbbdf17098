# The worst world inside the bounds (docs/falsify.md): the paper's realistic world at the
# which-law study's base point (docs/campaigns.md#which-law-survives), with five of its axes
# searched at once, each up to where the dual-layer law still holds it alone. Does a
# combination inside those bounds break "tracks"?
#   quadtwist falsify falsifications/realistic-combined.yaml --out results/realistic-combined
falsify:
  base: paper-realistic
  set:
    duration: 10
  controllers:
    - {name: dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer}}
    - stsmc
  requirements:
    # Within 5 cm of the helix from 5 s on, never tilted past 60°.
    tracks: "always[5, 10] (e_p <= 0.05) and always (tilt_deg <= 60)"
  requirement: tracks
  search:
    actuators.time_constant: [0, 0.05]
    sensor_delay: {keys: [sensors.position.delay, sensors.velocity.delay, sensors.attitude.delay],
                   range: [0, 0.02]}
    wind.turbulence.w20: [0, 15.43]
    vehicle.drag: [0.02, 0.6]
    controller.model.mass: [0.7, 1.4]
  optimizer: {algorithm: auto, max_evaluations: 60, seed: 1}
  runs: 10
  stop: first
