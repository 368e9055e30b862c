name: mujoco_humanoid_push_forward
description: MuJoCo's sample humanoid, 6 N s forward push on the torso at 1 s (0.1 s; 70 % of its forward limit of 8.4 N s, its ankle motors giving 20 N m)
robot: robots/mujoco_humanoid.yaml
duration_s: 4.0
check_seeds: 8
pushes:
  - {body: torso, start_s: 1.0, duration_s: 0.1, impulse_ns: [6, 0, 0]}
expect:
  # issue 14 targets, 8 seeds: DCM <= 8 mm met (mean 1.88, worst 1.96 mm); est < low-pass met
  # (est/lpf mean 0.423, worst 0.446)
  dcm_est_rmse_m: {max: 0.008}
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}
  dcm_est_to_raw_rmse_ratio: {max: 0.333}
  fell: false
