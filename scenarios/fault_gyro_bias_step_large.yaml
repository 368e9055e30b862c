name: fault_gyro_bias_step_large
description: Standing; a 1 rad/s gyro bias step on the pitch axis at 1.5 s, to the end
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: gyro_bias_step, start_s: 1.5, magnitude: 1.0, axis: y}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
