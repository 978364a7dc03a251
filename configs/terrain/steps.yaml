# Flat floor with three 6 cm steps up along +x, each 0.4 m deep.
name: steps
surfaces:
  - name: floor
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    friction: 0.8
  - name: step1
    shape: box
    center_m: [1.2, 0.0, 0.03]
    size_m: [0.4, 2.0, 0.06]
    friction: 0.8
  - name: step2
    shape: box
    center_m: [1.6, 0.0, 0.06]
    size_m: [0.4, 2.0, 0.12]
    friction: 0.8
  - name: step3
    shape: box
    center_m: [2.2, 0.0, 0.09]
    size_m: [0.8, 2.0, 0.18]
    friction: 0.8
