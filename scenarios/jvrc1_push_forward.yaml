name: jvrc1_push_forward
description: JVRC-1, 12 N s forward push on the base at 1 s (0.1 s; the humanoid's 15 N s scaled by mass)
robot: robots/jvrc1.yaml
duration_s: 4.0
check_seeds: 8
pushes:
  - {body: base_link, start_s: 1.0, duration_s: 0.1, impulse_ns: [12, 0, 0]}
expect:
  # issue 14 targets, 8 seeds: DCM <= 8 mm met (mean 2.23, worst 2.41 mm); est < low-pass met
  # (est/lpf mean 0.702, worst 0.734)
  dcm_est_rmse_m: {max: 0.008}
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}
  dcm_est_to_raw_rmse_ratio: {max: 0.333}
  fell: false
