# Paper motion (1): a 25 deg slope, mu 0.6 (tan 25 deg = 0.47 < 0.6), rising towards the world diagonal (1, 1)
# (rpy: pitch -25 deg, then yaw 45 deg). The robot starts at the origin on the slope (sim_bridge
# initial.align_to_terrain), heading along world x, i.e. 45 deg off the fall line, and turns uphill
# (configs/scenarios/paper_slope25.yaml). Why the diagonal: the planner's and the WBC's plane pyramids have their
# tangent axes along world x and y projected onto the plane; a pyramid inscribed in the Coulomb cone (mu / sqrt(2))
# then has its corners near the fall line, where it reaches mu / sqrt(2) / sin(47.8 deg) = 0.57 of f_n >= tan 25 deg.
# With the fall line along world x it would reach only 0.42 < 0.47 (no stand possible), and with the pyramid at
# mu 0.6 itself 76 % of the planned stance forces lay outside the true cone and the feet slid downhill. docs/results.md.
name: slope25
surfaces:
  - name: slope
    shape: half_space
    point_m: [0.0, 0.0, 0.0]
    rpy_deg: [0.0, -25.0, 45.0]
    friction: 0.6
