# Paper motion (1): a 25 deg slope, mu 0.6 (tan 25 deg = 0.47 < 0.6), rising towards the world diagonal (1, 1)
# (rpy: pitch -25 deg, then yaw 45 deg). The robot starts at the origin on the slope (sim_bridge
# initial.align_to_terrain) facing uphill (the composition sets the simulator's initial.yaw_rad: 45 deg). The diagonal is no longer needed: the controllers' 8-sided friction pyramid
# (common/math/friction_pyramid.hpp) holds >= 0.9 mu = 0.54 >= tan 25 deg = 0.47 in every direction of the plane, and
# the same slope along each world axis is in the gate (tests/e2e/terrain_family.py, test_paper.py Slope25PlusX...). Under
# the former 4-sided pyramid with axes along world x and y it held only 0.42 along an axis (no stand possible).
name: slope25
surfaces:
  - name: slope
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [0.0, -25.0, 45.0]
    friction: 0.6
