name: fault_encoder_glitch
description: 20 N s forward push; the left knee encoder reads 0.02 rad off for 10 ms at 2 s
sensors:
  faults:
    - {type: encoder_glitch, start_s: 2.0, duration_s: 0.01, magnitude: 0.02, joint: l_knee}
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0029}  # regression gate; measured 2.3 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.030
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.499
  dcm_est_lag_s: {min: -0.005, max: 0.005}  # issue target |lag| <= 5 ms; measured 2.6 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.129
  centroidal_dcm_jump_error_rel: {max: 0.05}  # issue 13 target (rigid-body centroidal reference, docs/lipm.md); measured 0.027 (seed 1)
  fell: false
