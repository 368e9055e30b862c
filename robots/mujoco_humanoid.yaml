# MuJoCo's sample humanoid (Debian package libmujoco-samples): 40.8 kg, 21 hinges, capsule feet, no
# sensors. Written by `owcomm robot new`, then the three things it could not guess filled in: a
# box sole under each foot's two capsules (x −0.07…0.14 m, y ±0.04 m, radius 0.027 m: the box
# spans them, its bottom where theirs is), the IMU site on the torso, and `posture: {}` (its
# qpos0 stands 0.215 m above the floor: lowered and settled). Gains scaled automatically.
name: mujoco_humanoid
model: /usr/share/mujoco/model/humanoid/humanoid.xml  # Debian package libmujoco-samples
base_body: torso  # guessed: the body with the free joint
floor_geom: floor
feet:
  left:
    body: left_foot  # guessed: the lowest body on this side
    sole_geom: ""
    sole_center: [0.035, 0.0, -0.022]
    sole_half_size: [0.135, 0.07, 0.005]
    ft_site: ""  # the foot has no force sensor: one is added at its origin
    force_sensor: ""  # added at ft_site
    torque_sensor: ""  # added at ft_site
  right:
    body: right_foot  # guessed: the lowest body on this side
    sole_geom: ""
    sole_center: [0.035, 0.0, -0.022]
    sole_half_size: [0.135, 0.07, 0.005]
    ft_site: ""  # the foot has no force sensor: one is added at its origin
    force_sensor: ""  # added at ft_site
    torque_sensor: ""  # added at ft_site
imu:
  site: imu
  body: torso
  accelerometer: ""  # added at the site
  gyro: ""  # added at the site
  orientation: ""  # added at the site
joints:
  ankle_pitch: [left_ankle_y, right_ankle_y]  # guessed: the hinge about y nearest the foot
  ankle_roll: [left_ankle_x, right_ankle_x]  # guessed: the hinge about x nearest the foot
  torso_pitch: ""  # no torso pitch hinge found: the hip strategy has none
  arms: ["*shoulder*", "*elbow*"]  # guessed: joint names with shoulder, elbow, wrist, arm or hand
keyframe: ""
posture: {}
gain_scale: auto
# com_height_m: measured in the nominal posture when not given
