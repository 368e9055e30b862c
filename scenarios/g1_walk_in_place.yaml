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
  # blended in over 0.5 s: lowered at once, the G1 lurched back 7 cm in its first weight shift
  # and every landing was 8.6 cm off the plan (8 seeds in place; 1.4 cm blended)
  pelvis_height_time: 0.5
  # with the model's gravity feed-forward 7 of 8 seeds fall here (and 7 of 8 of g1_walk_forward)
  gravity_feedforward: false
expect:
  # seeds 1-8 (stop 29): no fall (none on 32 seeds), every footstep touched down, landings
  # 1.35 cm from the plan (mean; the largest 2.37 cm): issue 15's 3 cm met, gated at the worst
  # + 20 %; the DCM in W 7.3 mm RMS (13.0 worst): <= 6 mm NOT met
  fell: false
  walk_touchdowns_missed: {max: 0}
  walk_landing_error_max_m: {max: 0.0284}
