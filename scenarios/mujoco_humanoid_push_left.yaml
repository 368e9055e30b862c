name: mujoco_humanoid_push_left
description: MuJoCo's sample humanoid, 6 N s push to its left on the torso at 1 s (0.1 s)
robot: robots/mujoco_humanoid.yaml
duration_s: 4.0
check_seeds: 8
pushes:
  - {body: torso, start_s: 1.0, duration_s: 0.1, impulse_ns: [0, 6, 0]}
expect:
  # issue 14 targets, 8 seeds: DCM <= 8 mm met (mean 3.47, worst 6.41 mm); est < low-pass met
  # (est/lpf mean 0.702, worst 0.878)
  dcm_est_rmse_m: {max: 0.008}
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}
  dcm_est_to_raw_rmse_ratio: {max: 0.333}
  fell: false
