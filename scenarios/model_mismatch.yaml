name: model_mismatch
description: 20 N s forward push; the robot-side URDF's link masses are off (torso +5 %, 3 % random on every link)
duration_s: 4.0
check_seeds: 8  # owcomm check gates every seed 1-8 (issue 13: the gates had been fitted to seed 1)
model_mismatch:
  link_mass_scale: {torso: 1.05}
  mass_noise_rel: 0.03
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0029}  # regression gate; measured 2.4 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.032
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.482
  dcm_est_lag_s: {min: -0.005, max: 0.005}  # issue target |lag| <= 5 ms; measured 1.4 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.131
  centroidal_dcm_jump_error_rel: {max: 0.05}  # issue 13 target (rigid-body centroidal reference, docs/lipm.md); 8 seeds: mean 0.028, worst 0.038
  fell: false
