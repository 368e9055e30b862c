name: fault_gyro_spike
description: Standing; one gyro sample reads 1000 rad/s more on x at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: gyro_spike, start_s: 1.5, magnitude: 1000, axis: x}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
