# V-valley along the world x axis: two planes rising at 20 deg to either side of the line y = 0, z = 0.
name: v_valley
surfaces:
  - name: left_wall    # rises towards +y
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [20.0, 0.0, 0.0]
    friction: 0.8
  - name: right_wall   # rises towards -y
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [-20.0, 0.0, 0.0]
    friction: 0.8
