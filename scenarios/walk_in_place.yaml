name: walk_in_place
description: Stepping in place, 12 steps of 0.6 s, DCM plan as the reference, estimated DCM in the loop
duration_s: 14.0
check_seeds: 8
controller:
  dcm_source: estimated
walk:
  steps: 12
  stride: 0.0
  width: 0.2
  step_time: 0.6
  double_support_time: 0.2
  initial_double_support_time: 0.8
  final_double_support_time: 0.8
  start_s: 0.5
expect:
  fell: false  # seeds 1-32: no fall on any (1 with the DCM fed back in W); 13 footsteps landed, 1.1-5.2 cm mean landing error, seeds 1-8
