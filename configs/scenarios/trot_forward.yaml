# Trot forward at 0.5 m/s for 10 s (tests/e2e, TV-MPC and convex baseline): distance within 15 % of
# what was commanded, no fall, mean lateral drift < 0.2 m.
name: trot_forward
description: stand up, trot forward 0.5 m/s for 10 s, stop
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.0, body_height_m: 0.29}
  - name: trot_forward
    mode: locomotion
    gait: trot
    duration_s: 10.0
    ramp_s: 0.5
    velocity_body_m_s: [0.5, 0.0, 0.0]
    body_height_m: 0.29
    measure: true
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.29}
success:
  no_fall: true
  distance_tolerance_fraction: 0.15
  max_mean_lateral_drift_m: 0.2
