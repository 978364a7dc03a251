# Flat ground at z = 0 (docs/simulator.md: terrain file format).
name: flat
surfaces:
  - name: ground
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    friction: 0.8
