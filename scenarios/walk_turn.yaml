name: walk_turn
description: Turning 90 degrees in place, 10 steps of 0.157 rad in 0.6 s + 0.2 s double support, DCM plan as the reference, estimated DCM in the loop
duration_s: 14.0
check_seeds: 8
controller:
  dcm_source: estimated
walk:
  steps: 10
  stride: 0.0
  turn: 0.157
  width: 0.2
  step_time: 0.6
  double_support_time: 0.2
  initial_double_support_time: 0.8
  final_double_support_time: 0.8
  start_s: 0.5
expect:
  fell: false  # seeds 1-32: none falls (4 with the DCM fed back in W, walk.dcm_relative_to_feet: false)
