name: fault_gyro_bias_step
description: Standing, then a 0.01 rad/s gyro bias step on the pitch axis at 1.5 s, then a 20 N s forward push at 2.5 s
duration_s: 4.0
sensors:
  faults:
    - {type: gyro_bias_step, start_s: 1.5, magnitude: 0.01, axis: y}
pushes:
  - {body: pelvis, start_s: 2.5, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0029}  # regression gate; measured 2.4 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.034
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.499
  dcm_est_lag_s: {min: -0.005, max: 0.005}  # issue target |lag| <= 5 ms; measured 2.5 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.114
  centroidal_dcm_jump_error_rel: {max: 0.05}  # issue 13 target (rigid-body centroidal reference, docs/lipm.md); measured 0.031 (seed 1)
  fell: false
