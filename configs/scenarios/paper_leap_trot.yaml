# Leap-then-trot (issue 21): the leap of paper_leap.yaml (same platform, target, timing and planner, composition
# paper_leap), then trot on from the landing without a stop: the leap phase ends with the planner's landing stance
# (landing 0.664 s after the trigger + leap_landing_stance_s 0.3 = 0.964 s) and the next phase trots across the
# platform (+y, 0.2 m/s; the platform is 1.5 m wide) with the body aligned to its plane, then trots in place.
#   deploy/launch paper_leap --lockstep --scenario configs/scenarios/paper_leap_trot.yaml --summary out/leap_trot.json
# Test: e2e_paper_leap_then_trot (tests/e2e/test_paper.py LeapThenTrot), labelled known_failing: the trot covers its
# distance without a fall, but the landing is ~10 cm short and the trot drifts 3-5 cm down the slope, so a hind
# stance foot ends past the platform's lower edge.
name: paper_leap_trot
description: stand up, leap 0.5 m forward onto a 15 deg tilted platform 0.15 m higher, trot across it at once
terrain:
  kind: leap
  planes:
    - {point_m: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], mu: 0.8}
    - {point_m: [0.5, 0.0, 0.15], normal: [-0.25882, 0.0, 0.96593], mu: 0.6}
  leg_plane_index: [0, 0, 0, 0]
fall: {min_trunk_height_m: 0.12, max_tilt_rad: 0.8, end_on_fall: true}
phases:
  - {name: stand_up, mode: stand_up, duration_s: 2.5}
  - {name: balance, mode: balance, duration_s: 1.0, body_height_m: 0.29}
  - name: leap
    mode: leap
    duration_s: 0.97
    measure: true
    leap: {position_m: [0.4999, 0.0, 0.4502], quaternion_wxyz: [0.99144, 0.0, -0.13053, 0.0],
           t_liftoff_s: 0.3, t_land_s: 0.664}
  # No balance phase after the landing: the trot starts as soon as the leap phase ends (landing at 0.664 s into it
  # plus the planner's leap_landing_stance_s 0.3).
  - {name: trot_across_platform, mode: locomotion, gait: trot, duration_s: 2.5, ramp_s: 0.5,
     velocity_body_m_s: [0.0, 0.2, 0.0], body_height_m: 0.29, terrain_mode: known_plane, measure: true}
  - {name: stop, mode: locomotion, gait: trot, duration_s: 1.0, ramp_s: 0.5, body_height_m: 0.29,
     terrain_mode: known_plane}
success:
  no_fall: true
