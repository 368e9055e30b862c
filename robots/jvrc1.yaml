# JVRC-1 (models/third_party/jvrc1): 62.4 kg, 44 hinges, from its URDF alone. The harness
# compiles the URDF with MuJoCo's importer and adds a floor, the free joint, a motor per hinge
# (the URDF's effort limits) and an inertia box per link to draw; the URDF's meshes are not
# shipped, so this file gives what they would: the box soles. The robot side reads the same URDF.
name: jvrc1
model: ../models/third_party/jvrc1/jvrc1.urdf
urdf: ../models/third_party/jvrc1/jvrc1.urdf
base_body: base_link   # the URDF's root link; PELVIS_S is fused into it (fixed joint)
floor_geom: floor      # added by the URDF import
feet:
  # The soles: estimated from the ankle links' inertia (its equivalent box spans x 0.03 ± 0.10 m,
  # its bottom 0.099 m below the ankle) without the foot meshes: 0.22 × 0.11 m, bottom at
  # z = −0.10 m. F/T sites and sensors are added at the ankle (the URDF's rfsensor/lfsensor
  # links sit there, fused into the ankle links).
  left:
    body: L_ANKLE_P_S
    sole_geom: ""
    sole_center: [0.03, 0.0, -0.095]
    sole_half_size: [0.11, 0.055, 0.005]
    ft_site: ""
    force_sensor: ""
    torque_sensor: ""
  right:
    body: R_ANKLE_P_S
    sole_geom: ""
    sole_center: [0.03, 0.0, -0.095]
    sole_half_size: [0.11, 0.055, 0.005]
    ft_site: ""
    force_sensor: ""
    torque_sensor: ""
imu:
  # the URDF's gyrometer link: on PELVIS_S at its origin, so on base_link at its origin
  site: gyrometer
  body: base_link
  site_pos: [0.0, 0.0, 0.0]
  accelerometer: ""
  gyro: ""
  orientation: ""
joints:
  ankle_pitch: [L_ANKLE_P, R_ANKLE_P]
  ankle_roll: [L_ANKLE_R, R_ANKLE_R]
  torso_pitch: WAIST_P
  arms: ["*SHOULDER*", "*ELBOW*", "*WRIST*", "*THUMB", "*INDEX", "*LITTLE", "NECK_*"]
# knees slightly bent (the URDF's zero pose is straight-legged, at the knee's lower limit)
posture:
  L_HIP_P: -0.2
  L_KNEE: 0.4
  L_ANKLE_P: -0.2
  R_HIP_P: -0.2
  R_KNEE: 0.4
  R_ANKLE_P: -0.2
joint_armature: 0.1   # the project humanoid's; the URDF gives none
gain_scale: auto      # m h / (74.2 kg · 0.870 m) = 0.842
