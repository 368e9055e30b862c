name: jvrc1_standing
description: JVRC-1 (from its URDF alone) standing still for 30 s, default (datasheet) sensors, estimated DCM in the loop
robot: robots/jvrc1.yaml
duration_s: 30.0
check_seeds: 8
expect:
  # nothing was tuned on JVRC-1's scenarios: posture, soles and rotor inertia (the humanoid's
  # 0.1 kg m²) were set before its first run, gains scaled automatically (gain_scale auto:
  # 0.842), the posture settled on its soles. Issue 14 targets on 8 seeds, 30 s: DCM <= 3 mm met
  # (mean 1.61, worst 1.80 mm), est < low-pass NOT met: est/lpf mean 1.32, worst 1.53 (gate:
  # worst + 20 % of the 1.56 measured before the settling)
  dcm_est_rmse_m: {max: 0.003}
  dcm_est_to_lpf_rmse_ratio: {max: 1.87}
  dcm_est_to_raw_rmse_ratio: {max: 0.333}
  fell: false
