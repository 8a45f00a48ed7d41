#!/usr/bin/python3
"""Generate the URDF of the AIBO-like dog: models/aibo/aibo.urdf.

    tools/make_aibo_urdf.py [--out FILE]      (default FILE: models/aibo/aibo.urdf)

Writes the link/joint tree, limits, collision shapes, visuals and inertias of an ERS-7-like
dog. The inertia of every link comes from its geometry with the link's mass spread evenly
over it: the solids of tools/make_aibo_meshes.py (integrated on a fine grid) for the meshed
links, closed formulas for the cylinders, spheres and boxes of the others. The numbers and
where they come from are in models/aibo/README.md. Python 3 standard library only; the
output is deterministic, so regenerating without changes gives identical files.
Run tools/make_aibo_meshes.py first if the solids changed, then tools/check_aibo_poses.py.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_aibo_meshes import SHAPES  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEG = math.pi / 180

# ---------------------------------------------------------------- masses (kg)
BODY_MASS = 0.610               # ERS-7 trunk (Webots ERS-7 model: 0.613)
HEAD_GROUP_MASS = 0.190         # ERS-7 head, here with neck, pan link, jaw and camera
NECK_MASS = 0.020               # estimate (Webots: 0.015)
PAN_MASS = 0.010                # estimate (Webots: 0.01)
JAW_MASS = 0.020                # estimate
CAMERA_MASS = 0.002             # estimate
HEAD_MASS = HEAD_GROUP_MASS - NECK_MASS - PAN_MASS - JAW_MASS - CAMERA_MASS   # 0.138
SHOULDER_MASS = 0.050           # Webots ERS-7 model; makes the total 1.6 kg (README: "Masses")
UPPER_LEG_MASS = 0.073          # ERS-7 upper leg
LOWER_LEG_MASS = 0.073          # ERS-7 lower leg
TAIL_PAN_MASS = 0.004           # estimate
TAIL_MASS = 0.012               # estimate

# ---------------------------------------------------------------- geometry (m)
BODY_BOX = (0.200, 0.110, 0.090)    # trunk collision box, centred on the body frame
HIP_X = 0.065                       # hips (J1/J2 axes) at x = +-0.065 ...
HIP_Y = 0.065                       # ... y = +-0.065 ...
HIP_Z = 0.0                         # ... at the height of the body centre
UPPER_LEG = 0.070                   # hip to knee
LOWER_LEG = 0.068                   # knee to the centre of the foot sphere
FOOT_RADIUS = 0.012
LEG_RADIUS = 0.008                  # leg segment collision cylinders
NECK_XYZ = (0.070, 0.0, 0.030)      # neck_tilt axis in the body frame (estimate)
NECK_LENGTH = 0.080                 # neck_tilt to head_pan/head_tilt (ERS-7-like)
MOUTH_XYZ = (0.046, 0.0, -0.025)    # mouth axis in the head frame, behind and under the muzzle
CAMERA_XYZ = (0.090, 0.0, -0.008)   # the muzzle tip, in the head frame
TAIL_XYZ = (-0.100, 0.0, 0.030)     # tail_pan axis: top of the trunk's rear face

# ---------------------------------------------------------------- joints
# velocity (rad/s): Webots ERS-7 model (neck 3.0107, J1 2.8143, J2 2.498, J3 2.8361); mouth and
# tail are estimates (the tail must wag +-30 deg at 2 Hz). effort (N.m): estimates for AIBO servos.
NECK_VEL, LEG_J1_VEL, LEG_J2_VEL, KNEE_VEL = 3.0, 2.81, 2.50, 2.84
MOUTH_VEL, TAIL_PAN_VEL, TAIL_TILT_VEL = 3.0, 9.0, 4.5
NECK_EFFORT, HEAD_EFFORT, MOUTH_EFFORT, TAIL_EFFORT, LEG_EFFORT = 1.0, 0.6, 0.3, 0.1, 1.5

# ---------------------------------------------------------------- colours (rgba)
WHITE = ('aibo_white', (0.93, 0.93, 0.92, 1.0))
SILVER = ('aibo_silver', (0.72, 0.73, 0.76, 1.0))
DARK = ('aibo_dark_grey', (0.22, 0.22, 0.24, 1.0))
BLACK = ('aibo_black', (0.04, 0.04, 0.05, 1.0))

LEGS = {  # prefix: (x sign, y sign, front?)
    'fl': (1, 1, True), 'fr': (1, -1, True), 'hl': (-1, 1, False), 'hr': (-1, -1, False),
}


# ---------------------------------------------------------------- mass properties
def solid_properties(shapes, step):
    """Volume, centre and second moments (about the centre) of a union of solids, on a grid."""
    lo, hi = [1e9] * 3, [-1e9] * 3
    for s in shapes:
        a, b = s.bounds()
        lo = [min(lo[i], a[i]) for i in range(3)]
        hi = [max(hi[i], b[i]) for i in range(3)]
    n = [max(1, int(math.ceil((hi[i] - lo[i]) / step))) for i in range(3)]
    lo = [0.5 * (lo[i] + hi[i]) - 0.5 * n[i] * step for i in range(3)]     # grid centred on the solid
    count = 0
    sx = sy = sz = sxx = syy = szz = sxy = sxz = syz = 0.0
    for i in range(n[0]):
        x = lo[0] + (i + 0.5) * step
        for j in range(n[1]):
            y = lo[1] + (j + 0.5) * step
            for k in range(n[2]):
                z = lo[2] + (k + 0.5) * step
                p = (x, y, z)
                if any(s.contains(p) for s in shapes):
                    count += 1
                    sx += x; sy += y; sz += z
                    sxx += x * x; syy += y * y; szz += z * z
                    sxy += x * y; sxz += x * z; syz += y * z
    c = (sx / count, sy / count, sz / count)
    # covariance per unit mass; a cell's own extent adds step^2/12 on each axis
    cov = [[sxx / count - c[0] * c[0] + step * step / 12, sxy / count - c[0] * c[1], sxz / count - c[0] * c[2]],
           [0, syy / count - c[1] * c[1] + step * step / 12, syz / count - c[1] * c[2]],
           [0, 0, szz / count - c[2] * c[2] + step * step / 12]]
    cov[1][0], cov[2][0], cov[2][1] = cov[0][1], cov[0][2], cov[1][2]
    return count * step ** 3, c, cov


def inertia_from_cov(mass, cov):
    """Inertia tensor about the centre from the covariance (per unit mass)."""
    tr = cov[0][0] + cov[1][1] + cov[2][2]
    return [[mass * ((tr if i == j else 0.0) - cov[i][j]) for j in range(3)] for i in range(3)]


def mesh_link_inertia(name, mass, step):
    vol, c, cov = solid_properties(SHAPES[name], step)
    return c, inertia_from_cov(mass, cov), vol


def cylinder_inertia(mass, r, length, axis):
    """Solid cylinder about its centre, axis 'x', 'y' or 'z'."""
    ia = 0.5 * mass * r * r
    it = mass * (3 * r * r + length * length) / 12
    d = {'x': (ia, it, it), 'y': (it, ia, it), 'z': (it, it, ia)}[axis]
    return [[d[0], 0, 0], [0, d[1], 0], [0, 0, d[2]]]


def sphere_inertia(mass, r):
    i = 0.4 * mass * r * r
    return [[i, 0, 0], [0, i, 0], [0, 0, i]]


def box_inertia(mass, sx, sy, sz):
    return [[mass * (sy * sy + sz * sz) / 12, 0, 0], [0, mass * (sx * sx + sz * sz) / 12, 0],
            [0, 0, mass * (sx * sx + sy * sy) / 12]]


# ---------------------------------------------------------------- XML writing
def f(v):
    s = f'{v:.6g}'
    return '0' if s in ('-0', '0') else s


def vec(v):
    return ' '.join(f(x) for x in v)


class Urdf:
    def __init__(self):
        self.out = []

    def add(self, text=''):
        self.out.append(text)

    def material(self, mat, ind):
        name, rgba = mat
        return f'{ind}<material name="{name}"><color rgba="{vec(rgba)}"/></material>'

    def link(self, name, mass, com, inertia, visuals=(), collisions=(), comment=None):
        a = self.add
        if comment:
            a(f'  <!-- {comment} -->')
        a(f'  <link name="{name}">')
        com = [round(v, 7) for v in com]                    # 0.1 um: grid noise off the symmetry planes
        tiny = 1e-6 * (inertia[0][0] + inertia[1][1] + inertia[2][2])
        inertia = [[0.0 if i != j and abs(inertia[i][j]) < tiny else inertia[i][j] for j in range(3)] for i in range(3)]
        a('    <inertial>')
        a(f'      <origin xyz="{vec(com)}" rpy="0 0 0"/>')
        a(f'      <mass value="{f(mass)}"/>')
        i = inertia
        a(f'      <inertia ixx="{i[0][0]:.4e}" ixy="{i[0][1]:.4e}" ixz="{i[0][2]:.4e}" '
          f'iyy="{i[1][1]:.4e}" iyz="{i[1][2]:.4e}" izz="{i[2][2]:.4e}"/>')
        a('    </inertial>')
        for geom, xyz, rpy, mat in visuals:
            a('    <visual>')
            a(f'      <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>')
            a(f'      <geometry>{geom}</geometry>')
            a(self.material(mat, '      '))
            a('    </visual>')
        for geom, xyz, rpy in collisions:
            a('    <collision>')
            a(f'      <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>')
            a(f'      <geometry>{geom}</geometry>')
            a('    </collision>')
        a('  </link>')

    def joint(self, name, kind, parent, child, xyz, axis=None, lower=None, upper=None, effort=None,
              velocity=None, comment=None):
        a = self.add
        if comment:
            a(f'  <!-- {comment} -->')
        a(f'  <joint name="{name}" type="{kind}">')
        a(f'    <parent link="{parent}"/>')
        a(f'    <child link="{child}"/>')
        a(f'    <origin xyz="{vec(xyz)}" rpy="0 0 0"/>')
        if axis is not None:
            a(f'    <axis xyz="{vec(axis)}"/>')
            a(f'    <limit lower="{lower * DEG:.4f}" upper="{upper * DEG:.4f}" effort="{f(effort)}" '
              f'velocity="{f(velocity)}"/>')
        a('  </joint>')


def box(s):
    return f'<box size="{vec(s)}"/>'


def cyl(r, length):
    return f'<cylinder radius="{f(r)}" length="{f(length)}"/>'


def sph(r):
    return f'<sphere radius="{f(r)}"/>'


def mesh(name):
    return f'<mesh filename="meshes/{name}.obj"/>'


HALF_PI = math.pi / 2
ALONG_X = (0, HALF_PI, 0)     # turns a cylinder's z axis onto x
ALONG_Y = (HALF_PI, 0, 0)     # ... onto y


def build(u):
    a = u.add
    a('<?xml version="1.0"?>')
    a('<!-- AIBO ERS-7-like dog. Generated by tools/make_aibo_urdf.py; numbers, sources and sign')
    a('     conventions in README.md. x forward, y left, z up; SI units; angles in radians.')
    a('     Pitch joints (neck_tilt, head_tilt, front J1, front knee) turn about -y: positive')
    a('     lifts the nose / swings the front foot forward. Hind J1 and hind knee turn about +y:')
    a('     positive swings the hind foot backward. J2 positive spreads a leg outward (both sides).')
    a('     Knees: positive bends; front knees point backward, hind knees forward. -->')
    a('<robot name="aibo">')
    a()

    # ---- body
    c, inertia, _ = mesh_link_inertia('body', BODY_MASS, 0.002)
    u.link('body', BODY_MASS, c, inertia,
           visuals=[(mesh('body'), (0, 0, 0), (0, 0, 0), WHITE)],
           collisions=[(box(BODY_BOX), (0, 0, 0), (0, 0, 0))],
           comment='trunk; frame at its centre')
    a()

    # ---- neck and head
    u.joint('neck_tilt', 'revolute', 'body', 'neck', NECK_XYZ, (0, -1, 0), -80, 3, NECK_EFFORT, NECK_VEL,
            comment='positive tilts the neck back (head up); -80 deg bends it forward and down')
    u.link('neck', NECK_MASS, (0, 0, NECK_LENGTH / 2), cylinder_inertia(NECK_MASS, 0.014, NECK_LENGTH, 'z'),
           visuals=[(cyl(0.014, NECK_LENGTH), (0, 0, NECK_LENGTH / 2), (0, 0, 0), DARK)])
    u.joint('head_pan', 'revolute', 'neck', 'head_pan_link', (0, 0, NECK_LENGTH), (0, 0, 1), -93, 93,
            HEAD_EFFORT, NECK_VEL, comment='positive turns the head to the left')
    u.link('head_pan_link', PAN_MASS, (0, 0, 0), sphere_inertia(PAN_MASS, 0.016),
           visuals=[(sph(0.016), (0, 0, 0), (0, 0, 0), DARK)])
    u.joint('head_tilt', 'revolute', 'head_pan_link', 'head', (0, 0, 0), (0, -1, 0), -20, 50,
            HEAD_EFFORT, NECK_VEL, comment='positive lifts the nose')
    c, inertia, _ = mesh_link_inertia('head', HEAD_MASS, 0.001)
    u.link('head', HEAD_MASS, c, inertia,
           visuals=[(mesh('head'), (0, 0, 0), (0, 0, 0), WHITE)],
           collisions=[(box((0.092, 0.084, 0.072)), (0.028, 0, 0.012), (0, 0, 0)),      # cranium
                       (box((0.048, 0.054, 0.036)), (0.066, 0, -0.008), (0, 0, 0))],    # muzzle
           comment='frame on the head_tilt axis')
    u.joint('mouth', 'revolute', 'head', 'jaw', MOUTH_XYZ, (0, 1, 0), 0, 55, MOUTH_EFFORT, MOUTH_VEL,
            comment='positive opens the mouth (the jaw tip moves down); 0 is shut')
    c, inertia, _ = mesh_link_inertia('jaw', JAW_MASS, 0.0006)
    u.link('jaw', JAW_MASS, c, inertia,
           visuals=[(mesh('jaw'), (0, 0, 0), (0, 0, 0), SILVER)],
           collisions=[(box((0.046, 0.042, 0.016)), (0.021, 0, -0.007), (0, 0, 0))])
    u.joint('nose_camera', 'fixed', 'head', 'nose_camera', CAMERA_XYZ,
            comment='camera at the muzzle tip; it looks along +x of its link with +z up')
    u.link('nose_camera', CAMERA_MASS, (0, 0, 0), box_inertia(CAMERA_MASS, 0.008, 0.008, 0.008),
           visuals=[(cyl(0.004, 0.002), (0.001, 0, 0), ALONG_X, BLACK)])
    a()

    # ---- tail
    u.joint('tail_pan', 'revolute', 'body', 'tail_pan_link', TAIL_XYZ, (0, 0, 1), -60, 60, TAIL_EFFORT,
            TAIL_PAN_VEL, comment='positive swings the tail tip to the right (-y)')
    u.link('tail_pan_link', TAIL_PAN_MASS, (0, 0, 0), sphere_inertia(TAIL_PAN_MASS, 0.009),
           visuals=[(sph(0.009), (0, 0, 0), (0, 0, 0), DARK)])
    u.joint('tail_tilt', 'revolute', 'tail_pan_link', 'tail', (0, 0, 0), (0, 1, 0), 0, 60, TAIL_EFFORT,
            TAIL_TILT_VEL, comment='positive raises the tail; 0 points it straight back')
    c, inertia, _ = mesh_link_inertia('tail', TAIL_MASS, 0.0005)
    u.link('tail', TAIL_MASS, c, inertia,
           visuals=[(mesh('tail'), (0, 0, 0), (0, 0, 0), SILVER)],
           collisions=[(cyl(0.006, 0.042), (-0.039, 0, 0), ALONG_X)])
    a()

    # ---- legs (one mesh solid for all four upper legs, one for all four lower legs)
    cu, iu, _ = mesh_link_inertia('upper_leg', UPPER_LEG_MASS, 0.0008)
    cl, il, _ = mesh_link_inertia('lower_leg', LOWER_LEG_MASS, 0.0008)
    for p, (sx, sy, front) in LEGS.items():
        side = 'left' if sy > 0 else 'right'
        where = 'front' if front else 'hind'
        pitch = (0, -1, 0) if front else (0, 1, 0)
        j1 = (-120, 135) if front else (-135, 120)
        u.joint(f'{p}_j1', 'revolute', 'body', f'{p}_shoulder', (sx * HIP_X, sy * HIP_Y, HIP_Z), pitch, j1[0], j1[1],
                LEG_EFFORT, LEG_J1_VEL,
                comment=f'{where} {side} leg. J1 (rotator): positive swings the foot '
                        f'{"forward" if front else "backward"}')
        u.link(f'{p}_shoulder', SHOULDER_MASS, (0, 0, 0), cylinder_inertia(SHOULDER_MASS, 0.016, 0.016, 'y'),
               visuals=[(cyl(0.016, 0.016), (0, 0, 0), ALONG_Y, DARK)])
        u.joint(f'{p}_j2', 'revolute', f'{p}_shoulder', f'{p}_upper_leg', (0, 0, 0), (sy, 0, 0), -15, 93,
                LEG_EFFORT, LEG_J2_VEL, comment='J2 (abductor): positive spreads the leg outward')
        u.link(f'{p}_upper_leg', UPPER_LEG_MASS, cu, iu,
               visuals=[(mesh('upper_leg'), (0, 0, 0), (0, 0, 0), WHITE)],
               collisions=[(cyl(LEG_RADIUS, 0.046), (0, 0, -0.035), (0, 0, 0))])
        u.joint(f'{p}_j3', 'revolute', f'{p}_upper_leg', f'{p}_lower_leg', (0, 0, -UPPER_LEG), pitch, -30, 127,
                LEG_EFFORT, KNEE_VEL,
                comment=f'knee: positive bends it, the foot moving {"forward" if front else "backward"} '
                        f'(the knee points {"backward" if front else "forward"})')
        u.link(f'{p}_lower_leg', LOWER_LEG_MASS, cl, il,
               visuals=[(mesh('lower_leg'), (0, 0, 0), (0, 0, 0), WHITE),
                        (cyl(0.012, 0.024), (0, 0, 0), ALONG_Y, DARK)],
               collisions=[(sph(FOOT_RADIUS), (0, 0, -LOWER_LEG), (0, 0, 0)),                # the foot, first
                           (cyl(LEG_RADIUS, 0.040), (0, 0, -0.030), (0, 0, 0))])
        a()
    a('</robot>')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out', default=os.path.join(ROOT, 'models', 'aibo', 'aibo.urdf'))
    args = ap.parse_args()
    u = Urdf()
    build(u)
    with open(args.out, 'w') as fh:
        fh.write('\n'.join(u.out) + '\n')
    total = (BODY_MASS + HEAD_GROUP_MASS + 4 * (SHOULDER_MASS + UPPER_LEG_MASS + LOWER_LEG_MASS)
             + TAIL_PAN_MASS + TAIL_MASS)
    print(f'wrote {os.path.relpath(args.out)}; total mass {total:.3f} kg')


if __name__ == '__main__':
    main()
