name: fault_stamp_jitter
description: Standing; the stamps jitter by up to ±0.3 ms for 1 s from 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: stamp_jitter, start_s: 1.5, duration_s: 1.0, magnitude: 0.0003}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
