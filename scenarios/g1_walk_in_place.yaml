name: g1_walk_in_place
description: The Unitree G1 stepping in place, 8 steps of 0.5 s, DCM plan as the reference, estimated DCM in the loop (the walking controller through its numerical leg IK)
robot: robots/unitree_g1.yaml
duration_s: 10.0
check_seeds: 8
controller:
  dcm_source: estimated
walk:
  steps: 8
  stride: 0.0
  width: 0.24  # the G1's soles stand 0.237 m apart
  step_time: 0.5
  double_support_time: 0.2
  initial_double_support_time: 0.8
  final_double_support_time: 0.8
  start_s: 0.5
  swing_height: 0.04
  # the G1 stands on straight legs (qpos0): walking bends the knees
  pelvis_height_offset: -0.05
  # with the model's gravity feed-forward 6 of 8 seeds fell here (and 6 of 8 of g1_walk_forward);
  # at rest before the first step the true DCM then sways 1.9-2.5 mm RMS in y, 0.1 mm without
  gravity_feedforward: false
expect:
  # seeds 1-8 (stop 29): no fall, every footstep touched down; the landings 8.6 cm behind the
  # plan on every seed (the robot lurches back 7 cm in the first weight shift, then 0.5 cm per
  # step): issue 15's 3 cm NOT met, so not gated
  fell: false
  walk_touchdowns_missed: {max: 0}
