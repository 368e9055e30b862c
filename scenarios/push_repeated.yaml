name: push_repeated
description: Four 15 N s pushes (forward, left, backward, right) 1 s apart
duration_s: 5.5
check_seeds: 8  # owcomm check gates every seed 1-8 (issue 13: the gates had been fitted to seed 1)
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [15, 0, 0]}
  - {body: pelvis, start_s: 2.0, duration_s: 0.1, impulse_ns: [0, 15, 0]}
  - {body: pelvis, start_s: 3.0, duration_s: 0.1, impulse_ns: [-15, 0, 0]}
  - {body: pelvis, start_s: 4.0, duration_s: 0.1, impulse_ns: [0, -15, 0]}
expect:
  dcm_est_rmse_m: {max: 0.006, mean_max: 0.004}  # issue 13 targets worst <= 6 mm, mean <= 4 mm; 8 seeds: mean 2.29, worst 2.44 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.031
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.338
  dcm_est_lag_s: {min: -0.005, max: 0.005, mean_min: -0.003, mean_max: 0.003}  # issue target |lag| <= 5 ms; measured 0.4 ms; |mean| <= 3 ms (issue 13) met: 8 seeds mean +0.61 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.105
  centroidal_dcm_jump_error_rel: {max: 0.084}  # target 0.05 NOT met: sideways the legs are no rigid pivot (docs/scenarios.md); 8 seeds: mean 0.065, worst 0.069 (gate: worst + 20 %)
  fell: false
  # CoM height targets (issue 13 item 3), seeds 1-8 mean / worst
  com_est_to_raw_rmse_ratio: {max: 1.20}  # target <= 0.77 (1.3x better than raw) NOT met: 0.992 / 0.995 (gate: worst + 20 %)
  comvel_est_to_lpf_z_rmse_ratio: {max: 1.71}  # target < 1 NOT met on 8 of 8 seeds: 1.333 / 1.417 (gate: worst + 20 %)
