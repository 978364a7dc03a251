#!/usr/bin/python3
"""Writes configs/robot/mini_cheetah.urdf from the Mini Cheetah facts in docs/model.md.

Purpose: keep the URDF reproducible. Every number below is a fact from MIT's Mini Cheetah CAD
values (see docs/model.md, "URDF facts"), expressed in our frames: every link frame is parallel
to the trunk frame at q = 0 (x forward, y left, z up). MIT expresses the thigh and shank in a
frame turned by pi about z; the thigh values are converted (CoM y and the xz/yz products flip),
and the hip/knee axes are -y so that MIT's joint-angle convention and closed-form leg
kinematics hold unchanged.

Rotors (0.055 kg each) are lumped rigidly into the link that carries their stator:
ab/ad rotor -> trunk, hip rotor -> ab/ad link, knee rotor -> thigh. Their reflected inertia
(gear ratio^2 * spin inertia) cannot be written in URDF; the model library can add it as joint
armature (RobotModelOptions::rotor_armature).

MIT's thigh inertia violates the triangle inequality; izz of the thigh is raised minimally
(repair_triangle_inequality) so that physics engines accept it.

Usage: /usr/bin/python3 common/model/tools/make_mini_cheetah_urdf.py > configs/robot/mini_cheetah.urdf
"""
import numpy as np

UM = 1e-6  # CAD inertias are given in 1e-6 kg m^2

ROTOR_MASS = 0.055
ROTOR_SPIN_X = np.diag([63.0, 33.0, 33.0]) * UM  # spins about x (ab/ad rotor)
ROTOR_SPIN_Y = np.diag([33.0, 63.0, 33.0]) * UM  # spins about y (hip, knee rotors)

TRUNK = (3.3, np.zeros(3), np.diag([11253.0, 36203.0, 42673.0]) * UM)
# Left-leg values in our (trunk-parallel) frames.
ABAD_L = (0.54, np.array([0.0, 0.036, 0.0]),
          np.array([[381, 58, 0.45], [58, 560, 0.95], [0.45, 0.95, 444]]) * UM)
# MIT: CoM (0, 0.016, -0.02), products (245, 13, 1.5) in a frame turned by pi about z.
THIGH_L = (0.634, np.array([0.0, -0.016, -0.02]),
           np.array([[1983, 245, -13], [245, 2103, -1.5], [-13, -1.5, 408]]) * UM)
SHANK = (0.064, np.array([0.0, 0.0, -0.061]), np.diag([245.0, 248.0, 6.0]) * UM)

HIP_X, HIP_Y = 0.19, 0.049          # ab/ad joint in trunk: (+-0.19, +-0.049, 0)
ABAD_ROTOR_X = 0.125                # ab/ad rotor in trunk: (+-0.125, +-0.049, 0)
L1, L2, L3, L4 = 0.062, 0.209, 0.195, 0.004
HIP_ROTOR_Y = 0.04                  # hip rotor in ab/ad link: (0, +-0.04, 0)
FOOT_RADIUS = 0.02

LIMITS = {  # lower, upper [rad], effort [N m], velocity [rad/s]
    "abad": (-1.2, 1.2, 17.0, 40.0),
    "hip": (-3.0, 3.0, 17.0, 40.0),
    "knee": (-0.2, 2.8, 26.0, 25.7),
}
DAMPING, FRICTION = 0.01, 0.2


def mirror(body):
    """Mirror about the x-z plane: CoM y and the xy, yz products change sign."""
    m, c, inertia = body
    s = np.diag([1.0, -1.0, 1.0])
    return m, s @ c, s @ inertia @ s


def lump(bodies):
    """Rigid sum of (mass, CoM, inertia about CoM) -> same triple about the new CoM."""
    m = sum(b[0] for b in bodies)
    c = sum(b[0] * b[1] for b in bodies) / m
    inertia = np.zeros((3, 3))
    for mi, ci, ii in bodies:
        d = ci - c
        inertia += ii + mi * (d @ d * np.eye(3) - np.outer(d, d))
    return m, c, inertia


def repair_triangle_inequality(body, margin=1e-6):
    """MIT's thigh CAD inertia is not physical: its principal moments (about 1791, 2295 and 408
    1e-6 kg m^2) violate I1 + I2 >= I3, which Simbody and any physical body require. Raise izz
    (the moment about the thigh's long axis, the least certain CAD value) by the smallest amount
    that restores the inequality with `margin` [kg m^2] to spare. Returns (body, added izz)."""
    m, c, inertia = body

    def slack(extra):
        ev = np.linalg.eigvalsh(inertia + np.diag([0.0, 0.0, extra]))
        return ev[0] + ev[1] - ev[2] - margin

    if slack(0.0) >= 0.0:
        return body, 0.0
    lo, hi = 0.0, inertia[2, 2]
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if slack(mid) >= 0.0 else (mid, hi)
    extra = float(f"{hi:.3g}") if slack(float(f"{hi:.3g}")) >= 0.0 else hi
    return (m, c, inertia + np.diag([0.0, 0.0, extra])), extra


def fmt(v):
    return " ".join(f"{x:.10g}" for x in v)


def inertial(body, indent="    "):
    m, c, i = body
    return (f'{indent}<inertial>\n'
            f'{indent}  <origin xyz="{fmt(c)}" rpy="0 0 0"/>\n'
            f'{indent}  <mass value="{m:.10g}"/>\n'
            f'{indent}  <inertia ixx="{i[0,0]:.10g}" ixy="{i[0,1]:.10g}" ixz="{i[0,2]:.10g}" '
            f'iyy="{i[1,1]:.10g}" iyz="{i[1,2]:.10g}" izz="{i[2,2]:.10g}"/>\n'
            f'{indent}</inertial>\n')


def joint(name, parent, child, xyz, axis, kind):
    lo, hi, effort, vel = LIMITS[kind]
    return (f'  <joint name="{name}" type="revolute">\n'
            f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="{fmt(xyz)}" rpy="0 0 0"/>\n    <axis xyz="{fmt(axis)}"/>\n'
            f'    <limit lower="{lo}" upper="{hi}" effort="{effort}" velocity="{vel}"/>\n'
            f'    <dynamics damping="{DAMPING}" friction="{FRICTION}"/>\n  </joint>\n')


LEGS = [("FR", 1, -1), ("FL", 1, 1), ("HR", -1, -1), ("HL", -1, 1)]  # name, x sign, side sign


def main():
    trunk_parts = [TRUNK]
    for _, sx, sy in LEGS:
        trunk_parts.append((ROTOR_MASS, np.array([sx * ABAD_ROTOR_X, sy * HIP_Y, 0.0]), ROTOR_SPIN_X))
    out = ['<?xml version="1.0"?>\n',
           '<!-- Generated by common/model/tools/make_mini_cheetah_urdf.py; facts and frames in\n'
           '     docs/model.md. Rotor masses are lumped into the carrying links; the foot frame\n'
           '     origin is the centre of the 0.02 m contact sphere. -->\n',
           '<robot name="mini_cheetah">\n',
           '  <link name="trunk">\n', inertial(lump(trunk_parts)),
           '    <collision>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
           '      <geometry><box size="0.38 0.098 0.1"/></geometry>\n    </collision>\n',
           '  </link>\n']
    for name, sx, sy in LEGS:
        side = (lambda b: b) if sy > 0 else mirror
        abad = lump([side(ABAD_L), (ROTOR_MASS, np.array([0.0, sy * HIP_ROTOR_Y, 0.0]), ROTOR_SPIN_Y)])
        thigh, _ = repair_triangle_inequality(
            lump([side(THIGH_L), (ROTOR_MASS, np.zeros(3), ROTOR_SPIN_Y)]))
        out += [f'  <link name="{name}_abad">\n', inertial(abad), '  </link>\n',
                f'  <link name="{name}_thigh">\n', inertial(thigh), '  </link>\n',
                f'  <link name="{name}_shank">\n', inertial(SHANK), '  </link>\n',
                f'  <link name="{name}_foot">\n',
                '    <collision>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
                f'      <geometry><sphere radius="{FOOT_RADIUS}"/></geometry>\n    </collision>\n',
                '  </link>\n',
                joint(f"{name}_abad_joint", "trunk", f"{name}_abad",
                      [sx * HIP_X, sy * HIP_Y, 0.0], [1, 0, 0], "abad"),
                joint(f"{name}_hip_joint", f"{name}_abad", f"{name}_thigh",
                      [0.0, sy * L1, 0.0], [0, -1, 0], "hip"),
                joint(f"{name}_knee_joint", f"{name}_thigh", f"{name}_shank",
                      [0.0, 0.0, -L2], [0, -1, 0], "knee"),
                f'  <joint name="{name}_foot_joint" type="fixed">\n'
                f'    <parent link="{name}_shank"/>\n    <child link="{name}_foot"/>\n'
                f'    <origin xyz="{fmt([0.0, sy * L4, -L3])}" rpy="0 0 0"/>\n  </joint>\n']
    out.append('</robot>\n')
    print("".join(out), end="")


if __name__ == "__main__":
    main()
