# An input signal (docs/falsify.md#an-input-signal): the dead-band law on the paper's helix
# with a real rotor drag (0.4; the law believes 0.02), the wind shaped over time by the
# search — its vector at 0, 2.5, 5, 7.5 and 10 s, linear in between, each horizontal
# component within ±4 m/s and the vertical within ±1 m/s. Which wind history breaks
# "within 1.4 cm of the helix from 5 s on"?
#   quadtwist falsify falsifications/wind-profile.yaml --out results/wind-profile
falsify:
  base: paper-deadband
  set: {duration: 10, vehicle.drag: 0.4}
  requirements:
    near: "always[5, 10] (e_p <= 0.014)"
  search:
    wind.profile: {times: [0, 2.5, 5, 7.5, 10], low: [-4, -4, -1], high: [4, 4, 1]}
  optimizer: {algorithm: auto, max_evaluations: 60, seed: 1}
  runs: 20
  stop: first
