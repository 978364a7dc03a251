# Paper motion (2): V valley along x, sides rising at 35 deg to either side, mu 0.5
# (tan 35 deg = 0.70 > mu: no foot on a side can push vertically; each side must push inwards). docs/results.md.
# The sides start at |y| = 0.05 m, with a level floor between them (the union of the three half-spaces is the
# valley with a 10 cm flat bottom): the trunk (0.098 m wide) lies level on the floor before it stands up, while
# the feet (|y| ~ 0.11 m under the hips) stand on the 35 deg sides. In a sharp V the folded robot starts tilted
# 35 deg on one side and rolls over while standing up (measured: roll 1.44 rad at 1.25 s).
name: v_valley35
surfaces:
  - name: floor        # level bottom strip, |y| < 0.05 m (below the sides elsewhere)
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    friction: 0.5
  - name: left_wall    # rises towards +y from y = 0.05 m
    shape: half_space
    point_m: [0.0, 0.05, 0.0]
    rpy_deg: [35.0, 0.0, 0.0]
    friction: 0.5
  - name: right_wall   # rises towards -y from y = -0.05 m
    shape: half_space
    point_m: [0.0, -0.05, 0.0]
    rpy_deg: [-35.0, 0.0, 0.0]
    friction: 0.5
