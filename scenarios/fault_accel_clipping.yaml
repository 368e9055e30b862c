name: fault_accel_clipping
description: Standing; a 200 m/s² impact on x for 10 ms at 1.5 s clips the BMI088 accelerometer at its ±6 g range
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: accel_clipping, start_s: 1.5, duration_s: 0.01, magnitude: 200, axis: x}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
