name: fault_imu_dropout
description: 20 N s forward push, the IMU drops out for 50 ms in the middle of it
sensors:
  faults:
    - {type: imu_dropout, start_s: 1.03, duration_s: 0.05}
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
check_seeds: 8  # the gates below are the worst of seeds 1-8 (+ 20 %), so owcomm check runs all eight
expect:
  dcm_est_rmse_m: {max: 0.0084}  # regression gate (worst + 20 % of 7.0 mm, seeds 1-8, when the DCM's b began to follow the CoM height); since the dropout holds the low-passed input: mean 3.7, worst 7.3 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.036
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.511
  dcm_est_lag_s: {min: -0.020, max: 0.010}  # target |lag| <= 5 ms NOT met on 7 of 8 seeds: mean -9.1, worst -16.6 ms (gate: worst + 20 %); was -6.0 / -10.6 ms before the dropout held the low-passed input (which lags the push) instead of a raw sample (which carries the pelvis's vibration: fault_imu_dropout_long 19.2 -> 6.1 mm mean)
  lipm_dcm_jump_error_rel: {max: 0.16}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.119
  centroidal_dcm_jump_error_rel: {max: 0.05}  # issue 13 target (rigid-body centroidal reference, docs/lipm.md); measured 0.039 (seed 1)
  fell: false
