name: g1_capturability
description: The Unitree G1, largest forward pelvis impulse (0.1 s push) the ankle strategy recovers, by bisection
robot: robots/unitree_g1.yaml
duration_s: 3.0
check_seeds: 8
sweep:
  push: 0
  direction: [1, 0, 0]
  min_ns: 0
  max_ns: 40
  resolution_ns: 0.25
pushes:
  - {body: pelvis, start_s: 1.0, duration_s: 0.1, impulse_ns: [7, 0, 0]}
expect:
  # 8 seeds: worst 13.0, mean 13.1 N s forward (LIPM limit of the 0.1 s push 15.7 N s; of an
  # instantaneous one 13.1); the gate is 10 % below the worst
  max_recovered_impulse_ns: {min: 11.5}
