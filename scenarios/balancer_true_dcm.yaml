name: balancer_true_dcm
description: 30 N s forward push; the balancer is fed the true DCM
duration_s: 4.0
controller: {dcm_source: true}
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [30, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0052}  # regression gate; measured 4.3 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.055
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.611
  dcm_est_lag_s: {min: -0.005, max: 0.005}  # issue target |lag| <= 5 ms; measured -2.6 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.114
  fell: false
