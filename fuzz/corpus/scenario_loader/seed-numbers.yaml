name: n
duration_s: 1e308
seed: -9223372036854775809
timestep_s: 4.9e-324
