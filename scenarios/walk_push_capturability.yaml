name: walk_push_capturability
description: Largest forward pelvis impulse (0.1 s push in the single support of the fourth footstep) walking in place survives, by bisection, estimated DCM in the loop
duration_s: 14.0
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
sweep:
  push: 0
  direction: [1, 0, 0]
  min_ns: 0
  max_ns: 80
  resolution_ns: 0.5
pushes:
  # the fourth footstep swings 3.7-4.3 s (0.5 s start, 0.8 s shift, 0.8 s per step)
  - {body: pelvis, start_s: 3.85, duration_s: 0.1, impulse_ns: [10, 0, 0]}
expect:
  # issue 15: >= 0.9x the figure with the true DCM in the loop (31.25 N s on seed 1: 28.1).
  # Seeds 1-8: estimated 30.3-32.2 (mean 31.3), true 30.9-31.9 (mean 31.5), raw 0-31.9 (README)
  max_recovered_impulse_ns: {min: 28}
