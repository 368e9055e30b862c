name: fault_kinematics_late
description: Standing; the joint encoders arrive one tick late for 0.5 s at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: kinematics_late, start_s: 1.5, duration_s: 0.5}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
