name: fault_encoder_glitch_large
description: Standing; the left knee encoder reads 0.2 rad off for 10 ms at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: encoder_glitch, start_s: 1.5, duration_s: 0.01, magnitude: 0.2, joint: l_knee}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
