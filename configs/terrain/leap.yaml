# Leap: the robot starts on the floor and jumps onto a 20 cm platform whose top is tilted 10 deg (nose up).
name: leap
surfaces:
  - name: floor
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    friction: 0.8
  - name: platform
    shape: box
    center_m: [1.0, 0.0, 0.10]
    size_m: [0.6, 1.5, 0.2]
    rpy_deg: [0.0, -10.0, 0.0]
    friction: 0.7
