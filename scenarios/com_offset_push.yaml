name: com_offset_push
description: the robot-side URDF's CoM 20 mm behind the true one, a 20 N s forward push at 3 s (0.1 s); the CoM offset estimated from the ankle CoP, frozen through the push
duration_s: 6.0
settle_s: 2.0  # issue 13: DCM RMS after 2 s
check_seeds: 8
model_mismatch:
  com_shift_m: [-0.02, 0.0, 0.0]
com_offset: {enabled: true}
pushes:
  - {body: pelvis, start_s: 3.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.008}  # issue 13 target (pushed, after 2 s); 8 seeds: mean 2.76, worst 4.00 mm
  com_offset_est_rmse_m: {max: 0.003}  # frozen through the push; worst 1.05 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # worst 0.055
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # worst 0.18
  dcm_est_lag_s: {min: -0.005, max: 0.005}  # issue target |lag| <= 5 ms; 8 seeds: mean +0.0, worst -2.1 ms
  fell: false
