# Paper motion (3): floor, and a platform whose top face (centre (0.5, 0, 0.15) m) rises 15 deg towards +x (box 0.2 m
# thick rotated -15 deg about y; its top spans x = 0.21..0.79, 4 cm ahead of the standing robot's front feet). The
# robot leaps from the origin onto it (configs/scenarios/paper_leap.yaml). The offline scenario leap_platform
# (services/mpc_planner/compare) keeps the 0.2 m / 20 deg geometry. Floor friction 0.8 as configs/terrain/flat.yaml:
# the take-off pushes forward at up to 0.6 f_n (the mu the scenario publishes for the floor); platform 0.6.
name: leap_platform
surfaces:
  - name: floor
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    friction: 0.8
  - name: platform
    shape: box
    center_m: [0.5259, 0.0, 0.0534]
    size_m: [0.6, 1.5, 0.2]
    rpy_deg: [0.0, -15.0, 0.0]
    friction: 0.6
