name: g1_push_forward
description: The Unitree G1, 7 N s forward push on the pelvis at 1 s (0.1 s; the humanoid's 15 N s scaled by mass)
robot: robots/unitree_g1.yaml
duration_s: 4.0
check_seeds: 8
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [7, 0, 0]}
expect:
  # issue 14 targets, 8 seeds: DCM <= 8 mm met (mean 1.86, worst 2.07 mm); est < low-pass met
  # (est/lpf mean 0.526, worst 0.589); lag mean -3.3 ms, worst -2.2 ms (no issue 14 target)
  dcm_est_rmse_m: {max: 0.008}
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}
  dcm_est_to_raw_rmse_ratio: {max: 0.333}
  fell: false
