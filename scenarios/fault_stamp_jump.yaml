name: fault_stamp_jump
description: Standing; the clock jumps 50 ms ahead at 1.5 s, to the end
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: stamp_jump, start_s: 1.5, magnitude: 0.05}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
