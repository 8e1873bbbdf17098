# Which adaptive law survives the realistic world: the claim-6 draws of
# campaigns/realistic.yaml (rotors with a 50 ms motor lag, noisy 5 ms-late sensors, wind and
# turbulence, mass, inertia, drag and start position drawn per flight), flown by the
# paper's law with its dead band, the dual-layer and barrier gain laws
# (docs/controller.md#dual-layer, #barrier), with and without the anti-windup freeze
# (docs/controller.md#anti-windup), and the fixed-gain laws. Every law flies the same
# flights. Run it with
#   quadtwist campaign campaigns/laws-realistic.yaml --out results/laws-realistic
campaign:
  base: paper-realistic
  flights: 40
  seed: 7
  controllers: [astsmc, "astsmc:dual_layer", "astsmc:dual_layer+freeze", "astsmc:barrier",
                "astsmc:barrier+freeze", stsmc, smc, pid]
  vary:
    vehicle.mass:           {scale: {uniform: [0.8, 1.2]}}
    vehicle.inertia:        {scale: {uniform: [0.8, 1.2]}}   # each element independently
    vehicle.drag:           {uniform: [0.2, 0.6]}
    wind.turbulence.w20:    {uniform: [0, 15.43]}
    initial_state.position: {uniform: [-0.5, 0.5]}          # x, y, z independently
  success: {steady_rmse_p: 0.05, max_tilt_deg: 60}
