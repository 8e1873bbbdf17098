# Dead-band parameters that keep the adaptive law (astsmc, Shtessel adaptation) stable in the
# realistic world: paper-realistic = turbulence, a gust, real rotor drag, four lagging rotors
# and noisy, delayed sensors. With the preset's dead band (mu = 0.05, omega1 as in the paper)
# astsmc diverges there at t = 7.0 s. docs/tuning.md (worked example) shows what this finds.
#   quadtwist tune tunings/deadband-realistic.yaml --out results/deadband-realistic
tune:
  base: paper-realistic
  controller: astsmc
  parameters:
    controller.mu[0:3]:     {bounds: [0.005, 1], log: true}    # dead band |s| ≤ mu, x y z
    controller.mu[3:6]:     {bounds: [0.005, 1], log: true}    # phi theta psi
    controller.omega1[0:3]: {bounds: [0.1, 10], log: true}     # adaptation rate of lambda1, x y z
    controller.omega1[3:6]: {bounds: [0.1, 20], log: true}     # phi theta psi
  objective: {metric: itae_p, plus: {chattering_u1: 0.001}}
  aggregate: mean
  evaluate_on:
    campaign:
      flights: 4
      seed: 3
      vary:
        vehicle.mass:           {scale: {uniform: [0.8, 1.2]}}
        vehicle.inertia:        {scale: {uniform: [0.8, 1.2]}}
        wind.turbulence.w20:    {uniform: [0, 15.43]}
        initial_state.position: {uniform: [-0.5, 0.5]}
      success: {steady_rmse_p: 0.05, max_tilt_deg: 60}
  validate_on: {flights: 16, seed: 4}
  optimizer: {algorithm: crs2, max_evaluations: 120, seed: 1}
