name: fault_encoder_stuck
description: Standing; the left knee encoder is stuck for 0.5 s at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: encoder_stuck, start_s: 1.5, duration_s: 0.5, joint: l_knee}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
