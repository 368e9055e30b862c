name: capturability_stepping
description: Largest forward pelvis impulse (0.1 s push) recovered with a recovery step (stepping), by bisection over 5 s
duration_s: 5.0
sweep:
  push: 0
  direction: [1, 0, 0]
  min_ns: 0
  max_ns: 80
  resolution_ns: 0.5
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
stepping: {}
expect:
  # measured 42.5 N s on seed 1 (41.6-52.5 on seeds 1-8, the bisection's; ankles alone over 5 s:
  # 35.3-36.3 N s, `owcomm sweep scenarios/capturability.yaml --set duration_s=5`). Recovery is
  # not monotonic in the impulse (docs/walking.md, *Push recovery by stepping*)
  max_recovered_impulse_ns: {min: 40}
