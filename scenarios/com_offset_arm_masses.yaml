name: com_offset_arm_masses
description: standing 6 s; the robot-side URDF's right arm is 3x too heavy and the head half its weight (the CoM off by link masses), the CoM offset estimated from the ankle CoP
duration_s: 6.0
settle_s: 2.0  # issue 13: DCM RMS after 2 s
check_seeds: 8
model_mismatch:
  link_mass_scale: {r_shoulder_pitch_link: 3.0, r_shoulder_roll_link: 3.0, r_elbow_link: 3.0, head: 0.5}
com_offset: {enabled: true}
expect:
  com_offset_true_m: {min: 0.02, max: 0.03}  # the link masses put the model's CoM 29.2 mm off
  dcm_est_rmse_m: {max: 0.004}  # issue 13 target (after 2 s); 8 seeds: mean 1.56, worst 2.25 mm
  com_offset_est_rmse_m: {max: 0.003}  # issue 13 target; worst 1.71 mm
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # worst 0.077
  fell: false
