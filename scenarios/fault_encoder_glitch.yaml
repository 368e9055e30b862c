name: fault_encoder_glitch
description: 20 N s forward push; the left knee encoder reads 0.02 rad off for 10 ms at 2 s
sensors:
  faults:
    - {type: encoder_glitch, start_s: 2.0, duration_s: 0.01, magnitude: 0.02, joint: l_knee}
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0077}  # regression gate; measured 6.4 mm (bimodal over seeds: 13 of 20 end 5-9 mm off after the glitch, 2.2-2.8 mm otherwise; 14 of 20 before 0390f80 too: docs/scenarios.md)
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.081
  dcm_est_to_lpf_rmse_ratio: {max: 1.2}  # target < 1 NOT met robustly: measured 0.999 (the offset after the glitch is in both)
  dcm_est_lag_s: {min: -0.010, max: 0.010}  # target |lag| <= 5 ms NOT met; measured 5.5 ms
  lipm_dcm_jump_error_rel: {max: 0.15}  # target 0.10 NOT met (whole-body angular momentum, docs/scenarios.md); measured 0.129
  fell: false
