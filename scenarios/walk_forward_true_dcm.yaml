name: walk_forward_true_dcm
description: walk_forward with the TRUE DCM in the loop (the controller's reference run; walk_forward has the estimate)
duration_s: 14.0
check_seeds: 8
controller:
  dcm_source: true
walk:
  steps: 12
  stride: 0.16
  width: 0.2
  step_time: 0.6
  double_support_time: 0.2
  initial_double_support_time: 0.8
  final_double_support_time: 0.8
  start_s: 0.5
expect:
  fell: false  # seeds 1-32: none falls (2 with the DCM fed back in W, walk.dcm_relative_to_feet: false)
