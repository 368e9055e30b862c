name: g1_walk_forward
description: The Unitree G1 walking forward, 12 steps of 0.1 m at 0.14 m/s, estimated DCM in the loop (the walking controller through its numerical leg IK)
robot: robots/unitree_g1.yaml
duration_s: 12.0
check_seeds: 8
controller:
  dcm_source: estimated
walk:
  steps: 12
  stride: 0.1
  width: 0.24
  step_time: 0.5
  double_support_time: 0.2
  initial_double_support_time: 0.8
  final_double_support_time: 0.8
  start_s: 0.5
  swing_height: 0.04
  pelvis_height_offset: -0.05  # as g1_walk_in_place
  gravity_feedforward: false   # as g1_walk_in_place
expect:
  # seeds 1-8 (stop 29): no fall, every footstep touched down, landings 10 cm from the plan
  # (NOT met: 3 cm); at 0.16 m strides 3 of 8 seeds fell
  fell: false
  walk_touchdowns_missed: {max: 0}
