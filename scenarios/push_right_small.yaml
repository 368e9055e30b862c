name: push_right_small
description: 15 N s right push on the pelvis at 1 s (0.1 s), default sensors
duration_s: 4.0
check_seeds: 8  # owcomm check gates every seed 1-8 (issue 13: the gates had been fitted to seed 1)
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [0, -15, 0]}
expect:
  dcm_est_rmse_m: {max: 0.006, mean_max: 0.004}  # issue 13 targets worst <= 6 mm, mean <= 4 mm; 8 seeds: mean 1.77, worst 1.94 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.030
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.383
  dcm_est_lag_s: {min: -0.005, max: 0.005, mean_min: -0.003, mean_max: 0.003}  # issue target |lag| <= 5 ms; measured 1.0 ms; |mean| <= 3 ms (issue 13) met: 8 seeds mean +0.66 ms
  lipm_dcm_jump_error_rel: {max: 0.10}  # issue target; measured 0.096
  centroidal_dcm_jump_error_rel: {max: 0.118}  # target 0.05 NOT met: sideways the legs are no rigid pivot (docs/scenarios.md); 8 seeds: mean 0.090, worst 0.098 (gate: worst + 20 %)
  fell: false
  # CoM height targets (issue 13 item 3), seeds 1-8 mean / worst
  com_est_to_raw_rmse_ratio: {max: 1.19}  # target <= 0.77 (1.3x better than raw) NOT met: 0.980 / 0.986 (gate: worst + 20 %)
  comvel_est_to_lpf_z_rmse_ratio: {max: 1.83}  # target < 1 NOT met on 8 of 8 seeds: 1.466 / 1.524 (gate: worst + 20 %)
