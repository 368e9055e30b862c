name: com_offset_standing
description: standing 6 s; the robot-side URDF's CoM is 20 mm behind the true one (the torso's CoM moved), the CoM offset estimated from the ankle CoP
duration_s: 6.0
settle_s: 2.0  # issue 13: DCM RMS after 2 s
check_seeds: 8
model_mismatch:
  com_shift_m: [-0.02, 0.0, 0.0]
com_offset: {enabled: true}
expect:
  dcm_est_rmse_m: {max: 0.004}  # issue 13 target (20 mm model offset, after 2 s); 8 seeds: mean 1.63, worst 1.97 mm
  com_offset_est_rmse_m: {max: 0.003}  # issue 13 target: the offset within 3 mm; worst 0.94 mm
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # the low-pass baseline carries the 20 mm; worst 0.095
  fell: false
