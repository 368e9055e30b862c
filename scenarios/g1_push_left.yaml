name: g1_push_left
description: The Unitree G1, 5 N s push to its left on the pelvis at 1 s (0.1 s)
robot: robots/unitree_g1.yaml
duration_s: 4.0
check_seeds: 8
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [0, 5, 0]}
expect:
  # issue 14 targets, 8 seeds: DCM <= 8 mm met (mean 2.10, worst 2.30 mm); est < low-pass met
  # (est/lpf mean 0.675, worst 0.752); lag mean -9.3 ms, worst -6.3 ms (no issue 14 target)
  dcm_est_rmse_m: {max: 0.008}
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}
  dcm_est_to_raw_rmse_ratio: {max: 0.333}
  fell: false
