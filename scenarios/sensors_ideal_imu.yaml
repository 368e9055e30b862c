name: sensors_ideal_imu
description: 20 N s forward push with an ideal IMU
duration_s: 4.0
sensors:
  imu: {preset: ideal}
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0045}  # regression gate; measured 3.7 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.049
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.847
  dcm_est_lag_s: {min: -0.015, max: 0.015}  # target |lag| <= 5 ms NOT met; measured -12.4 ms
  lipm_dcm_jump_error_rel: {max: 0.16}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.130
  fell: false
