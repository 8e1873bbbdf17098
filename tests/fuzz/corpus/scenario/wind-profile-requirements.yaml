name: p
wind:
  profile: {times: [0, 1.5, 3], values: [[0, 0, 0], [2, -1, 0.5], [0, 1, 0]]}
requirements: {near: "always[1, 3] (e_p <= 0.05) and eventually (tilt_deg < 5)"}
