# The Unitree G1 29-DoF (models/third_party/unitree_g1): 33.34 kg. What the MJCF lacks, the
# harness adds: a box sole around each foot's four contact spheres, an F/T site with force and
# torque sensors at each ankle, an orientation sensor at the pelvis IMU (the keys set to "").
name: unitree_g1
model: ../models/third_party/unitree_g1/g1_29dof_rev_1_0.xml
base_body: pelvis
floor_geom: floor
feet:
  left:
    body: left_ankle_roll_link
    sole_geom: ""
    ft_site: ""
    force_sensor: ""
    torque_sensor: ""
  right:
    body: right_ankle_roll_link
    sole_geom: ""
    ft_site: ""
    force_sensor: ""
    torque_sensor: ""
imu:
  site: imu_in_pelvis
  accelerometer: imu-pelvis-linear-acceleration
  gyro: imu-pelvis-angular-velocity
  orientation: ""
joints:
  ankle_pitch: [left_ankle_pitch_joint, right_ankle_pitch_joint]
  ankle_roll: [left_ankle_roll_joint, right_ankle_roll_joint]
  torso_pitch: waist_pitch_joint
  arms: ["*shoulder*", "*elbow*", "*wrist*"]
keyframe: ""  # qpos0: straight legs, the pelvis at 0.793 m
gain_scale: auto  # m h / (74.2 kg · 0.870 m) = 0.363
joint_armature: 0.05
