name: fault_accel_spike
description: Standing; one accelerometer sample reads 1e4 m/s² more on x at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: accel_spike, start_s: 1.5, magnitude: 10000, axis: x}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
