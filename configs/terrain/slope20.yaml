# A 20 deg slope, mu 0.6 (tan 20 deg = 0.36), laid like configs/terrain/slope25.yaml: rising towards the world diagonal
# (1, 1) (rpy: pitch -20 deg, then yaw 45 deg), the robot starting at the origin facing up it
# (the composition sets the simulator's initial.yaw_rad to 45 deg, aligned to the terrain). The 25 deg slope leaves the trot too
# little friction (docs/results.md "Simbody runs"); this one is the same motion with a 0.24 friction margin.
name: slope20
surfaces:
  - name: slope
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [0.0, -20.0, 45.0]
    friction: 0.6
