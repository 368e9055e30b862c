name: sensors_mpu6050
description: 20 N s forward push with the MPU-6050 IMU preset (estimator noise densities matched)
duration_s: 4.0
check_seeds: 8  # owcomm check gates every seed 1-8 (issue 13: the gates had been fitted to seed 1)
sensors:
  imu: {preset: mpu6050}
estimator:
  initial_gyro_bias_stddev: 0.35  # MPU-6050 zero-rate offset ±20 °/s
  accel_noise_density: 0.003923
  gyro_noise_density: 8.727e-5
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0030}  # regression gate; measured 2.4 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.031
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.504
  dcm_est_lag_s: {min: -0.005, max: 0.005}  # issue target |lag| <= 5 ms; measured 1.6 ms
  fell: false
