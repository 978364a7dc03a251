# Paper motion (3): floor, and a platform whose top face passes through (0.5, 0, 0.2) m rising 20 deg towards +x
# (box rotated -20 deg about y; its top spans x = 0.25..0.82). The robot leaps from the origin onto it.
# Same geometry as the offline scenario leap_platform (services/mpc_planner/compare, docs/results.md).
name: leap_platform
surfaces:
  - name: floor
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    friction: 0.6
  - name: platform
    shape: box
    center_m: [0.534, 0.0, 0.106]
    size_m: [0.6, 1.5, 0.2]
    rpy_deg: [0.0, -20.0, 0.0]
    friction: 0.6
