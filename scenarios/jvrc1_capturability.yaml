name: jvrc1_capturability
description: JVRC-1, largest forward base impulse (0.1 s push) the ankle strategy recovers, by bisection
robot: robots/jvrc1.yaml
duration_s: 3.0
check_seeds: 8
sweep:
  push: 0
  direction: [1, 0, 0]
  min_ns: 0
  max_ns: 80
  resolution_ns: 0.5
pushes:
  - {body: base_link, start_s: 1.0, duration_s: 0.1, impulse_ns: [20, 0, 0]}
expect:
  # 8 seeds: worst 40.0, mean 40.5 N s forward (LIPM limit of the 0.1 s push 37.6 N s); the
  # gate is 10 % below the worst
  max_recovered_impulse_ns: {min: 36}
