# The walking demo (deploy/demo): stand up, balance, trot forward at 0.5 m/s, turn, stop, lie down.
# Keys: docs/usage.md ("Scenarios"). Times are scenario seconds (simulated time), from the first
# trunk sample the commander sees.
name: walk_demo
description: stand up, balance, trot forward 0.5 m/s, turn left, stop, lie down
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.5, body_height_m: 0.29}
  - {name: trot_in_place, mode: locomotion, gait: trot, duration_s: 1.5, body_height_m: 0.29}
  - name: trot_forward
    mode: locomotion
    gait: trot
    duration_s: 6.0
    ramp_s: 1.0
    velocity_body_m_s: [0.5, 0.0, 0.0]
    body_height_m: 0.29
    measure: true
  - name: turn
    mode: locomotion
    gait: trot
    duration_s: 4.0
    ramp_s: 0.5
    velocity_body_m_s: [0.3, 0.0, 0.0]
    yaw_rate_rad_s: 0.5
    body_height_m: 0.29
    measure: true
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.5, ramp_s: 1.0, body_height_m: 0.29}
  - {name: settle, mode: balance, duration_s: 1.5, body_height_m: 0.29}
  - {name: lie_down, mode: lie_down, duration_s: 2.0}
success:
  no_fall: true
  max_rms_velocity_error_m_s: 0.25
