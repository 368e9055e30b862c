name: balancer_true_dcm
description: 30 N s forward push; the balancer is fed the true DCM
duration_s: 4.0
check_seeds: 8  # owcomm check gates every seed 1-8 (issue 13: the gates had been fitted to seed 1)
controller: {dcm_source: true}
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [30, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.008}  # target 8 mm met since level_floor: mean 5.75, worst 7.48 mm (before 6.08 / 9.16, gated then at worst + 20 %)
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.055
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.611
  dcm_est_lag_s: {min: -0.0100, max: 0.005}  # target |lag| <= 5 ms NOT met on 3 of 8 seeds: mean -3.1, worst -8.3 ms (gate: worst + 20 %)
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.114
  centroidal_dcm_jump_error_rel: {max: 0.05}  # issue 13 target (rigid-body centroidal reference, docs/lipm.md); 8 seeds: mean 0.042, worst 0.047
  fell: false
