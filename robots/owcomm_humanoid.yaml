# The project humanoid (models/README.md): 74.2 kg, standing CoM 0.870 m above the soles.
# Every key is docs/robots.md's; `owcomm robot check robots/owcomm_humanoid.yaml` checks it.
name: owcomm_humanoid
model: ../models/owcomm_humanoid.xml   # the robot-side URDF is converted from it
base_body: pelvis
floor_geom: floor
feet:
  left:
    body: l_foot
    sole_geom: l_sole
    ft_site: l_ankle_ft
    force_sensor: l_ankle_force
    torque_sensor: l_ankle_torque
  right:
    body: r_foot
    sole_geom: r_sole
    ft_site: r_ankle_ft
    force_sensor: r_ankle_force
    torque_sensor: r_ankle_torque
imu:
  site: imu
  accelerometer: imu_acc
  gyro: imu_gyro
  orientation: imu_quat
joints:
  ankle_pitch: [l_ankle_pitch, r_ankle_pitch]
  ankle_roll: [l_ankle_roll, r_ankle_roll]
  torso_pitch: torso_pitch
  arms: ["*shoulder*", "*elbow*"]
keyframe: stand
# models/README.md's standing CoM height, which every gate was measured with (measured in the
# keyframe: 0.8696 m; `owcomm robot check` prints both)
com_height_m: 0.870
