# The tuned table of campaigns/envelope-laws.yaml (docs/campaigns.md#which-law-survives):
# every contender tuned with the same budget on the same flights at the study's base point,
# then flown on held-back flights there. Each contender tunes its law's built-in parameter
# set (docs/tuning.md#built-in-parameter-sets: dual_layer alpha, margin, r0, gamma, tau;
# barrier width, l_floor, k_reach; astsmc beta1, beta2, mu; stsmc beta1, lambda1, lambda2;
# smc beta1, beta2, k; pid kp, ki, kd).
#   quadtwist tune tunings/envelope-laws.yaml --out results/envelope-laws-tuned
# `quadtwist reproduce` flies it in section 9 with 10-s flights and --tune-budget.
tune:
  base: paper-realistic
  set:                                    # the study's base point (campaigns/envelope-laws.yaml)
    actuators.time_constant: 0.02
    wind.turbulence.w20: 7.72
    vehicle.drag: 0.4
    faults: [{type: rotor, rotor: 2, effectiveness: 1.0, t_start: 5}]
  controllers:
    - {name: paper, set: {controller.type: astsmc, controller.adaptation: paper, controller.mu: 0}}
    - {name: dead band, set: {controller.type: astsmc, controller.adaptation: shtessel, controller.mu: 0.05}}
    - {name: dual-layer, set: {controller.type: astsmc, controller.adaptation: dual_layer}}
    - {name: dual-layer+freeze, set: {controller.type: astsmc, controller.adaptation: dual_layer, controller.anti_windup: freeze}}
    - {name: barrier, set: {controller.type: astsmc, controller.adaptation: barrier}}
    - {name: barrier+freeze, set: {controller.type: astsmc, controller.adaptation: barrier, controller.anti_windup: freeze}}
    - stsmc
    - smc
    - pid
  # Steady error, plus 1 mm per degree of tilt (both criteria need tilt ≤ 60°: a gain that tracks
  # but flips the vehicle at the start must not win) and a little chattering.
  objective: {metric: steady_rmse_p, plus: {max_tilt_deg: 0.001, chattering_u2: 0.0001}}
  aggregate: mean
  evaluate_on:
    campaign:
      flights: 8
      seed: 21
      vary:
        vehicle.inertia:        {scale: {uniform: [0.8, 1.2]}}
        initial_state.position: {uniform: [-0.5, 0.5]}
      success:
        tracks: {steady_rmse_p: 0.05, max_tilt_deg: 60}
        flies:  {steady_rmse_p: 0.5, max_tilt_deg: 60}
  validate_on: {flights: 100, seed: 22}
  optimizer: {algorithm: bobyqa, max_evaluations: 60, seed: 1}
