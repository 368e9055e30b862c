name: fault_quat_bit_flip
description: Standing; one IMU orientation with the top exponent bit of its quaternion x flipped at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: quat_bit_flip, start_s: 1.5, axis: x, bit: 62}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
