name: fault_stamp_repeat
description: Standing; the stamp repeats for 10 ms at 1.5 s (the clock stalls)
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: stamp_repeat, start_s: 1.5, duration_s: 0.01}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
