# deploy/bench_loop: stand up, then 20 s of trotting in place (timing figures, not tracking).
name: bench_trot_20s
description: stand up, balance, trot in place for 20 s
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: false}  # timing runs to the end
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: trot, mode: locomotion, gait: trot, duration_s: 20.0, body_height_m: 0.29, measure: true}
success:
  no_fall: true
