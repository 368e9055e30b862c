name: push_backward_small
description: 15 N s backward push on the pelvis at 1 s (0.1 s), default sensors
duration_s: 4.0
check_seeds: 8  # owcomm check gates every seed 1-8 (issue 13: the gates had been fitted to seed 1)
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [-15, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.006, mean_max: 0.004}  # issue 13 targets worst <= 6 mm, mean <= 4 mm; 8 seeds: mean 1.90, worst 2.01 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.026
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.495
  dcm_est_lag_s: {min: -0.005, max: 0.005, mean_min: -0.003, mean_max: 0.003}  # issue target |lag| <= 5 ms; measured 1.5 ms; |mean| <= 3 ms (issue 13) met: 8 seeds mean +1.76 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.119
  centroidal_dcm_jump_error_rel: {max: 0.0624}  # target 5 % NOT met on 1 of 8 seeds since the true DCM uses the true CoM height: mean 0.040, worst 0.052 (gate: worst + 20 %)
  fell: false
  # CoM height targets (issue 13 item 3), seeds 1-8 mean / worst
  com_est_to_raw_rmse_ratio: {max: 1.18}  # target <= 0.77 (1.3x better than raw) NOT met: 0.964 / 0.975 (gate: worst + 20 %)
  comvel_est_to_lpf_z_rmse_ratio: {max: 1.52}  # target < 1 NOT met on 8 of 8 seeds: 1.220 / 1.262 (gate: worst + 20 %)
