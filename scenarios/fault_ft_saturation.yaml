name: fault_ft_saturation
description: Standing; a 2000 N load on z saturates both ankle F/T sensors (±900 N) for 0.1 s at 1.5 s
duration_s: 4.0
check_seeds: 8
sensors:
  faults:
    - {type: ft_saturation, start_s: 1.5, duration_s: 0.1, magnitude: 2000, axis: z}
expect:
  # issue 17 targets, gated on seeds 1..8 (owcomm check); measured: docs/scenarios.md, Fault classes
  recovery_time_s: {max: 0.5}
  dcm_est_rmse_m: {max: 0.003}
  fell: false
