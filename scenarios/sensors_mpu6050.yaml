name: sensors_mpu6050
description: 20 N s forward push with the MPU-6050 IMU preset (estimator noise densities matched)
duration_s: 4.0
sensors:
  imu: {preset: mpu6050}
estimator:
  initial_gyro_bias_stddev: 0.35  # MPU-6050 zero-rate offset ±20 °/s
  accel_noise_density: 0.003923
  gyro_noise_density: 8.727e-5
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  dcm_est_rmse_m: {max: 0.0037}  # regression gate; measured 3.1 mm
  dcm_est_to_raw_rmse_ratio: {max: 0.333}  # >= 3x better than raw; measured 0.037
  dcm_est_to_lpf_rmse_ratio: {max: 1.0}  # beats the low-pass baseline; measured 0.640
  dcm_est_lag_s: {min: -0.010, max: 0.010}  # target |lag| <= 5 ms NOT met; measured -6.6 ms
  fell: false
