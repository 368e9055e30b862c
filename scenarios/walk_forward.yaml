name: walk_forward
description: Walking forward, 12 steps of 0.16 m in 0.6 s + 0.2 s double support (0.20 m/s), DCM plan as the reference, estimated DCM in the loop (relative to the feet)
duration_s: 14.0
check_seeds: 8
controller:
  dcm_source: estimated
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
  fell: false  # seeds 1-8 pass; seeds 1-32: 1 falls (22); 7 with the DCM fed back in W (walk.dcm_relative_to_feet: false), 12 before stop 27
