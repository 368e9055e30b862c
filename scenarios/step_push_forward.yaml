name: step_push_forward
description: 40 N s forward push on the pelvis at 1 s (0.1 s), beyond what the ankles recover (35.3-36.3 N s over 5 s); the robot steps into the one-step capture region (estimated DCM)
duration_s: 5.0
check_seeds: 8
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [40, 0, 0]}
stepping: {}  # swing_time 0.5 s was chosen on this push, seeds 1-8 (0.3 s: 2/8 recover at 40 N s; docs/walking.md)
expect:
  fell: false  # seeds 1-8 recover; without stepping (stepping: null) all 8 fall
  steps_taken: {min: 1}
  step_in_capture_region: {min: 1}
  step_landing_error_m: {max: 0.08}  # the landed sole centre against the chosen footstep: 3.4-6.7 cm on seeds 1-8 (gate: worst + 20 %)
