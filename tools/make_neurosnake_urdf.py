#!/usr/bin/python3
"""Generate the NeuroSnake robot model: models/neurosnake/neurosnake.urdf and its meshes.

    tools/make_neurosnake_urdf.py [--out DIR]      (default DIR: models/neurosnake)

Writes
    DIR/neurosnake.urdf          head, module_1 .. module_13, tail, the eye head and the DVS mount
    DIR/meshes/module.obj        one body module (cylinder along x, darker recessed joint ring)
    DIR/meshes/head.obj          head module with a rounded front
    DIR/meshes/tail.obj          tail module, tapered
    DIR/meshes/neurosnake.mtl    the two mesh materials (shell, joint_ring)

The robot is the 13-module snake of Table I / Sec. II of the NeuroSnake paper (diameter 60 mm,
length 70 cm, 2 kg, 12.8 kg.cm servos at 0.07 s/60 deg); which numbers are estimates, the mass
choice and the conventions are in models/neurosnake/README.md. Python 3 standard library only;
the output is deterministic, so regenerating without changes gives identical files.
"""
import argparse
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# ---------------------------------------------------------------- numbers (SI units)
N_MODULES = 13
RADIUS = 0.030                  # Table I: diameter 60 mm
TOTAL_LENGTH = 0.700            # Table I: length 70 cm (head front to tail end)
HEAD_LENGTH = 0.065             # estimate: the head houses the eyes and the DVS
TAIL_LENGTH = 0.050             # estimate
PITCH = (TOTAL_LENGTH - HEAD_LENGTH - TAIL_LENGTH) / N_MODULES   # 0.045 m joint to joint
GAP = 0.003                     # clearance between neighbouring bodies (collision and visual)

# Masses. Table I says "module 0.3 kg, full 2 kg", which cannot both hold (13 x 0.3 > 2);
# the full mass is kept and the module mass lowered (README: "Masses").
MODULE_MASS = 0.130
TAIL_MASS = 0.110
HEAD_ASSEMBLY_MASS = 0.200      # head link + eye bracket + eyes + cameras + DVS
EYE_TILT_MASS = 0.010
EYE_MASS = 0.005
CAMERA_MASS = 0.001
DVS_MASS = 0.003
HEAD_MASS = HEAD_ASSEMBLY_MASS - EYE_TILT_MASS - 2 * EYE_MASS - 2 * CAMERA_MASS - DVS_MASS

# Body joints: 180 deg range (Sec. II), DS1509MG servo from Table I.
KGCM = 9.80665 * 0.01                           # 1 kg.cm in N.m
BODY_LIMIT = math.pi / 2                        # +-90 deg
BODY_EFFORT = 12.8 * KGCM                       # 1.2553 N.m
BODY_VELOCITY = (math.pi / 3) / 0.07            # 0.07 s / 60 deg = 14.96 rad/s
# Axes (right-hand rule; the chain trails along -x behind each joint). Positive lateral angle:
# the module's +x turns toward +y, so the rear swings toward -y and the head turns right
# relative to the body behind it. Positive dorsal angle: the module's +x turns toward -z, so
# the rear lifts (+z) and the head pitches down relative to it. Negate an axis to flip a sign.
LATERAL_AXIS = (0, 0, 1)                        # odd joints: yaw
DORSAL_AXIS = (0, 1, 0)                         # even joints: pitch

# Eye head (virtual model of the NRP experiment, Sec. V-A; no numbers given: estimates).
EYE_TILT_LIMIT = math.radians(30)
EYE_PAN_LIMIT = math.radians(45)
EYE_EFFORT = 0.1
EYE_VELOCITY = 10.0
EYE_Y = 0.015                   # eyes at +-15 mm
EYE_RADIUS = 0.006
DOME_DEPTH = 0.012              # the head's rounded front: half-ellipsoid cap this deep

# Head frame: on the body axis, at the middle of the head's 65 mm.
HEAD_FRONT = HEAD_LENGTH / 2                    # +0.0325: apex of the dome
HEAD_REAR = -HEAD_LENGTH / 2                    # joint_1
DOME_START = HEAD_FRONT - DOME_DEPTH
EYE_X = HEAD_FRONT - 0.002                      # eye tilt and pan axes
CAMERA_X = EYE_RADIUS + 0.0005                  # camera frame just in front of the eyeball
DVS_XYZ = (DOME_START, 0.0, 0.033)              # front face of the DVS housing, on top
DVS_BOX = (0.014, 0.016, 0.010)

COLOURS = {
    'lateral': (0.93, 0.45, 0.08, 1.0),         # modules behind a yaw (lateral) joint
    'dorsal': (0.22, 0.22, 0.24, 1.0),          # modules behind a pitch (dorsal) joint
    'head': (0.85, 0.85, 0.82, 1.0),
    'tail': (0.45, 0.45, 0.47, 1.0),
    'eye': (0.05, 0.05, 0.05, 1.0),
    'sensor': (0.08, 0.08, 0.10, 1.0),
}

SEGMENTS = 32                   # mesh resolution around the axis


def f(v, digits=9):
    s = '%.*g' % (digits, v)
    return '0' if s in ('-0', '0') else s


def vec(*vs, digits=9):
    return ' '.join(f(v, digits) for v in vs)


# ---------------------------------------------------------------- inertia
def cylinder_x(m, r, length):
    """Solid cylinder along x: (ixx, iyy, izz)."""
    return (m * r * r / 2, m * (3 * r * r + length * length) / 12, m * (3 * r * r + length * length) / 12)


def box(m, a, b, c):
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def sphere(m, r):
    i = 2 * m * r * r / 5
    return (i, i, i)


# ---------------------------------------------------------------- meshes
def revolve(pieces, segments=SEGMENTS):
    """Surface of revolution about x from a profile.

    pieces: list of (material, rings); each ring is (x, r, nx, nr): a circle of radius r at x
    with the normal (nx, nr) in the (x, radial) plane. Consecutive rings of a piece are joined
    by a strip with smooth normals; a ring of radius 0 closes it with a fan. Neighbouring pieces
    share positions but not normals (hard edges). Faces are wound counter-clockwise seen from
    outside. Returns (vertices, normals, groups) with groups [(material, [triangles])].
    """
    verts, norms, groups = [], [], []
    for material, rings in pieces:
        idx = []
        for x, r, nx, nr in rings:
            n = math.hypot(nx, nr)
            nx, nr = nx / n, nr / n
            if r == 0.0:
                verts.append((x, 0.0, 0.0))
                norms.append((nx, 0.0, 0.0) if abs(nr) < 1e-12 else (math.copysign(1.0, nx), 0.0, 0.0))
                idx.append([len(verts)] * segments)
                continue
            ring = []
            for k in range(segments):
                a = 2 * math.pi * k / segments
                c, s = math.cos(a), math.sin(a)
                verts.append((x, r * c, r * s))
                norms.append((nx, nr * c, nr * s))
                ring.append(len(verts))
            idx.append(ring)
        tris = []
        for a_ring, b_ring in zip(idx, idx[1:]):
            for k in range(segments):
                k1 = (k + 1) % segments
                for t in ((a_ring[k], a_ring[k1], b_ring[k1]), (a_ring[k], b_ring[k1], b_ring[k])):
                    if len(set(t)) < 3:
                        continue
                    tris.append(orient(t, verts, norms))
        groups.append((material, tris))
    return verts, norms, groups


def orient(t, verts, norms):
    p = [verts[i - 1] for i in t]
    u = [p[1][j] - p[0][j] for j in range(3)]
    w = [p[2][j] - p[0][j] for j in range(3)]
    fn = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    vn = [sum(norms[i - 1][j] for i in t) for j in range(3)]
    return t if sum(fn[j] * vn[j] for j in range(3)) >= 0 else (t[0], t[2], t[1])


def disc(x, r, facing):
    """Flat cap at x (facing +1: normal +x, -1: normal -x) as rings for revolve()."""
    return [(x, 0.0, facing, 0.0), (x, r, facing, 0.0)]


def band(x0, r0, x1, r1):
    """Straight segment of the profile from (x0, r0) to (x1, r1), flat-shaded along the profile."""
    dx, dr = x1 - x0, r1 - r0
    nx, nr = -dr, dx                            # perpendicular; the outward one has nr > 0
    if nr < 0:
        nx, nr = -nx, -nr
    assert nr > 0, 'band() is for segments that are not radial'
    return [(x0, r0, nx, nr), (x1, r1, nx, nr)]


def write_obj(path, title, mesh):
    verts, norms, groups = mesh
    ntri = sum(len(t) for _, t in groups)
    lines = ['# NeuroSnake %s; metres, x along the body axis (front +x), generated by'
             ' tools/make_neurosnake_urdf.py' % title,
             '# %d vertices, %d triangles' % (len(verts), ntri),
             'mtllib neurosnake.mtl', 'o %s' % os.path.splitext(os.path.basename(path))[0]]
    lines += ['v %s' % vec(*v, digits=6) for v in verts]
    lines += ['vn %s' % vec(*n, digits=6) for n in norms]
    for material, tris in groups:
        lines.append('usemtl %s' % material)
        lines += ['f %s' % ' '.join('%d//%d' % (i, i) for i in t) for t in tris]
    with open(path, 'w') as fh:
        fh.write('\n'.join(lines) + '\n')
    return ntri


def module_mesh():
    """Centred on the module's middle; the joint (front) end is +x."""
    h = (PITCH - GAP) / 2                       # 0.021
    ring_r, ring_w, chamfer = RADIUS - 0.004, 0.006, 0.002
    return revolve([
        ('joint_ring', disc(h, ring_r, +1)),
        ('joint_ring', band(h, ring_r, h - ring_w, ring_r)),
        ('shell', [(h - ring_w, ring_r, 1, 0), (h - ring_w, RADIUS, 1, 0)]),
        ('shell', [(h - ring_w, RADIUS, 0, 1), (-h + chamfer, RADIUS, 0, 1)]),
        ('shell', band(-h + chamfer, RADIUS, -h, RADIUS - chamfer)),
        ('shell', disc(-h, RADIUS - chamfer, -1)),
    ])


def head_mesh():
    """In the head frame (x = 0 mid-head); rear face at the joint gap, half-ellipsoid front."""
    rear, chamfer = HEAD_REAR + GAP / 2, 0.002
    dome = []
    steps = 8
    for i in range(steps + 1):
        phi = (math.pi / 2) * i / steps
        s, c = math.sin(phi), math.cos(phi)
        dome.append((DOME_START + DOME_DEPTH * s, RADIUS * c if i < steps else 0.0,
                     s / DOME_DEPTH, c / RADIUS))
    return revolve([
        ('shell', disc(rear, RADIUS - chamfer, -1)),
        ('shell', band(rear, RADIUS - chamfer, rear + chamfer, RADIUS)),
        ('shell', [(rear + chamfer, RADIUS, 0, 1), (DOME_START, RADIUS, 0, 1)]),
        ('shell', dome),
    ])


def tail_mesh():
    """In the tail frame (x = 0 at the fixed joint with module_13), extending to -TAIL_LENGTH."""
    front, chamfer, end = -GAP / 2, 0.002, -TAIL_LENGTH
    taper_start, r_end, fillet = -0.020, 0.021, 0.004
    arc = []
    steps = 4
    for i in range(steps + 1):
        a = (math.pi / 2) * i / steps
        s, c = math.sin(a), math.cos(a)
        arc.append((end + fillet - fillet * s, r_end - fillet + fillet * c, -s, c))
    return revolve([
        ('shell', disc(front, RADIUS - chamfer, +1)),
        ('shell', band(front, RADIUS - chamfer, front - chamfer, RADIUS)),
        ('shell', [(front - chamfer, RADIUS, 0, 1), (taper_start, RADIUS, 0, 1)]),
        ('shell', band(taper_start, RADIUS, end + fillet, r_end)),
        ('shell', arc),
        ('shell', disc(end, r_end - fillet, -1)),
    ])


MTL = """# NeuroSnake mesh materials, generated by tools/make_neurosnake_urdf.py.
# The URDF <material> gives each link its colour; shell is white so that a renderer that
# multiplies the two shows the URDF colour, and joint_ring darkens it.
newmtl shell
Ka 0 0 0
Kd 1 1 1
Ks 0.2 0.2 0.2
Ns 30
d 1

newmtl joint_ring
Ka 0 0 0
Kd 0.35 0.35 0.35
Ks 0.1 0.1 0.1
Ns 10
d 1
"""


# ---------------------------------------------------------------- URDF
class Urdf:
    def __init__(self):
        self.out = []

    def add(self, s=''):
        self.out.append(s)

    def material(self, name):
        return '<material name="%s"><color rgba="%s"/></material>' % (name, vec(*COLOURS[name]))

    def link(self, name, mass, com, inertia, visuals=(), collision=None, comment=None):
        if comment:
            self.add('  <!-- %s -->' % comment)
        self.add('  <link name="%s">' % name)
        self.add('    <inertial>')
        self.add('      <origin xyz="%s" rpy="0 0 0"/>' % vec(*com))
        self.add('      <mass value="%s"/>' % f(mass))
        self.add('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>' % tuple(f(i) for i in inertia))
        self.add('    </inertial>')
        for xyz, rpy, geom, mat in visuals:
            self.add('    <visual>')
            self.add('      <origin xyz="%s" rpy="%s"/>' % (vec(*xyz), vec(*rpy)))
            self.add('      <geometry>%s</geometry>' % geom)
            self.add('      %s' % self.material(mat))
            self.add('    </visual>')
        if collision:
            xyz, rpy, geom = collision
            self.add('    <collision>')
            self.add('      <origin xyz="%s" rpy="%s"/>' % (vec(*xyz), vec(*rpy)))
            self.add('      <geometry>%s</geometry>' % geom)
            self.add('    </collision>')
        self.add('  </link>')

    def joint(self, name, kind, parent, child, xyz, axis=None, limit=None, comment=None):
        if comment:
            self.add('  <!-- %s -->' % comment)
        self.add('  <joint name="%s" type="%s">' % (name, kind))
        self.add('    <parent link="%s"/>' % parent)
        self.add('    <child link="%s"/>' % child)
        self.add('    <origin xyz="%s" rpy="0 0 0"/>' % vec(*xyz))
        if axis:
            self.add('    <axis xyz="%s"/>' % vec(*axis))
        if limit:
            lo, hi, effort, velocity = limit
            self.add('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                     % (f(lo), f(hi), f(effort), f(velocity)))
        self.add('  </joint>')


ALONG_X = (0.0, math.pi / 2, 0.0)   # rotates a URDF cylinder's z axis onto x


def cyl(r, length):
    return '<cylinder radius="%s" length="%s"/>' % (f(r), f(length))


def build_urdf():
    u = Urdf()
    u.add('<?xml version="1.0"?>')
    u.add('<!-- NeuroSnake: 13-module snake robot with a stereo eye head and a DVS mount.')
    u.add('     Generated by tools/make_neurosnake_urdf.py; edit the script, not this file.')
    u.add('     SI units. x forward (the head is at +x, the body trails along -x), y left, z up.')
    u.add('     Base link: head (frame on the body axis, mid-head; z = 0.030 puts the robot on')
    u.add('     the ground). Odd joint_n: lateral plane (axis z); even joint_n: dorsal (axis y).')
    u.add('     Numbers, sources and conventions: README.md next to this file. -->')
    u.add('<robot name="neurosnake">')
    u.add()

    # head
    h_rear = HEAD_REAR + GAP / 2
    h_front = HEAD_FRONT - DOME_DEPTH / 2       # collision cylinder covers half the dome
    h_len = h_front - h_rear
    h_com = ((h_front + h_rear) / 2, 0.0, 0.0)
    u.link('head', HEAD_MASS, h_com, cylinder_x(HEAD_MASS, RADIUS, h_len),
           visuals=[((0, 0, 0), (0, 0, 0), '<mesh filename="meshes/head.obj"/>', 'head')],
           collision=(h_com, ALONG_X, cyl(RADIUS, h_len)),
           comment='head module (base link): %g m long, the eyes at its front, the DVS on top' % HEAD_LENGTH)
    u.add()

    # eye head: tilt (pitch) carries both pans (yaw); cameras fixed in front of the eyeballs
    u.joint('eye_tilt', 'revolute', 'head', 'eye_tilt_link', (EYE_X, 0, 0), (0, 1, 0),
            (-EYE_TILT_LIMIT, EYE_TILT_LIMIT, EYE_EFFORT, EYE_VELOCITY),
            comment='eyes: tilt about y (positive looks down), then pan about z (positive looks left)')
    u.link('eye_tilt_link', EYE_TILT_MASS, (0, 0, 0), box(EYE_TILT_MASS, 0.008, 2 * EYE_Y + 0.010, 0.008))
    for side, y in (('left', EYE_Y), ('right', -EYE_Y)):
        u.joint('eye_pan_' + side, 'revolute', 'eye_tilt_link', 'eye_' + side, (0, y, 0), (0, 0, 1),
                (-EYE_PAN_LIMIT, EYE_PAN_LIMIT, EYE_EFFORT, EYE_VELOCITY))
        u.link('eye_' + side, EYE_MASS, (0, 0, 0), sphere(EYE_MASS, EYE_RADIUS),
               visuals=[((0, 0, 0), (0, 0, 0), '<sphere radius="%s"/>' % f(EYE_RADIUS), 'eye')])
        u.joint('camera_' + side, 'fixed', 'eye_' + side, 'camera_' + side, (CAMERA_X, 0, 0),
                comment='320x240 camera mount: looks along +x of camera_%s, +z up' % side)
        u.link('camera_' + side, CAMERA_MASS, (0, 0, 0), box(CAMERA_MASS, 0.004, 0.004, 0.004))
    u.add()

    u.joint('dvs', 'fixed', 'head', 'dvs', DVS_XYZ,
            comment='128x128 DVS mount on top of the head: looks along +x of dvs, +z up')
    bx = DVS_BOX
    u.link('dvs', DVS_MASS, (-bx[0] / 2, 0, 0), box(DVS_MASS, *bx),
           visuals=[((-bx[0] / 2, 0, 0), (0, 0, 0), '<box size="%s"/>' % vec(*bx), 'sensor')])
    u.add()

    # body modules
    m_len = PITCH - GAP
    m_com = (-PITCH / 2, 0.0, 0.0)
    parent, joint_x = 'head', HEAD_REAR
    for n in range(1, N_MODULES + 1):
        lateral = n % 2 == 1
        u.joint('joint_%d' % n, 'revolute', parent, 'module_%d' % n, (joint_x, 0, 0),
                LATERAL_AXIS if lateral else DORSAL_AXIS,
                (-BODY_LIMIT, BODY_LIMIT, BODY_EFFORT, BODY_VELOCITY),
                comment='module %d: %s plane' % (n, 'lateral (yaw, axis z)' if lateral else 'dorsal (pitch, axis y)'))
        u.link('module_%d' % n, MODULE_MASS, m_com, cylinder_x(MODULE_MASS, RADIUS, m_len),
               visuals=[(m_com, (0, 0, 0), '<mesh filename="meshes/module.obj"/>',
                         'lateral' if lateral else 'dorsal')],
               collision=(m_com, ALONG_X, cyl(RADIUS, m_len)))
        parent, joint_x = 'module_%d' % n, -PITCH
        u.add()

    # tail
    t_len = TAIL_LENGTH - GAP / 2
    t_com = (-GAP / 2 - t_len / 2, 0.0, 0.0)
    u.joint('tail', 'fixed', 'module_%d' % N_MODULES, 'tail', (-PITCH, 0, 0),
            comment='tail module (power supply on the real robot), rigid on module_%d' % N_MODULES)
    u.link('tail', TAIL_MASS, t_com, cylinder_x(TAIL_MASS, RADIUS, t_len),
           visuals=[((0, 0, 0), (0, 0, 0), '<mesh filename="meshes/tail.obj"/>', 'tail')],
           collision=(t_com, ALONG_X, cyl(RADIUS, t_len)))
    u.add('</robot>')
    return '\n'.join(u.out) + '\n'


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out', default=os.path.join(ROOT, 'models', 'neurosnake'))
    args = ap.parse_args()
    os.makedirs(os.path.join(args.out, 'meshes'), exist_ok=True)

    with open(os.path.join(args.out, 'neurosnake.urdf'), 'w') as fh:
        fh.write(build_urdf())
    with open(os.path.join(args.out, 'meshes', 'neurosnake.mtl'), 'w') as fh:
        fh.write(MTL)
    tris = {}
    for name, title, mesh in (('module', 'body module', module_mesh()),
                              ('head', 'head module', head_mesh()),
                              ('tail', 'tail module', tail_mesh())):
        tris[name] = write_obj(os.path.join(args.out, 'meshes', name + '.obj'), title, mesh)

    total = HEAD_MASS + EYE_TILT_MASS + 2 * (EYE_MASS + CAMERA_MASS) + DVS_MASS \
        + N_MODULES * MODULE_MASS + TAIL_MASS
    print('wrote %s: total mass %.3f kg, length %.3f m (head %.3f + %d x %.4f + tail %.3f), '
          'triangles: %s' % (os.path.relpath(args.out), total,
                             HEAD_LENGTH + N_MODULES * PITCH + TAIL_LENGTH, HEAD_LENGTH,
                             N_MODULES, PITCH, TAIL_LENGTH,
                             ', '.join('%s %d' % kv for kv in tris.items())))


if __name__ == '__main__':
    main()
