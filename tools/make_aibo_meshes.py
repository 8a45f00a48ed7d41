#!/usr/bin/python3
"""Generate the visual meshes of the AIBO-like dog: models/aibo/meshes/*.obj.

    tools/make_aibo_meshes.py [--out DIR]      (default DIR: models/aibo/meshes)

Writes (Wavefront OBJ, metres, each link's own frame, with vertex normals)
    body.obj        the trunk: a rounded box 0.20 x 0.11 x 0.09 m
    head.obj        the cranium, the muzzle (camera at its tip) and the two ear flaps
    jaw.obj         the lower jaw, in the frame of the `mouth` joint
    upper_leg.obj   thigh / upper arm, from the hip down past the knee (all four legs)
    lower_leg.obj   shin / forearm with the paw (all four legs)
    tail.obj        the tail stub, along -x from the tail joints

Every solid is a superellipsoid (a rounded box whose corner roundness is set by two exponents)
or a union of a few of them. The same solids give the links' inertias: tools/make_aibo_urdf.py
imports SHAPES from this file and integrates over them. Python 3 standard library only; the
output is deterministic, so regenerating without changes gives identical files.
"""
import argparse
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Superellipsoid:
    """|x/a|^(2/e2) + |y/b|^(2/e2))^(e2/e1) + |z/c|^(2/e1) <= 1 in its own frame.

    e = 1 gives an ellipsoid, e -> 0 a box; e1 sets the roundness along z, e2 around z.
    The frame is placed at `centre` and turned by `rpy` (roll, pitch, yaw about fixed x, y, z).
    """

    def __init__(self, centre, semi, e1, e2, rpy=(0.0, 0.0, 0.0), nu=32, nv=16):
        self.centre = tuple(centre)
        self.semi = tuple(semi)
        self.e1, self.e2 = e1, e2
        self.rpy = tuple(rpy)
        self.nu, self.nv = nu, nv          # mesh resolution: around z, from pole to pole
        self.rot = rpy_matrix(*rpy)

    def contains(self, p):
        q = [p[i] - self.centre[i] for i in range(3)]
        r = self.rot
        # into the shape frame: R^T q
        x = r[0][0] * q[0] + r[1][0] * q[1] + r[2][0] * q[2]
        y = r[0][1] * q[0] + r[1][1] * q[1] + r[2][1] * q[2]
        z = r[0][2] * q[0] + r[1][2] * q[1] + r[2][2] * q[2]
        a, b, c = self.semi
        ax, by, cz = abs(x / a), abs(y / b), abs(z / c)
        if ax > 1 or by > 1 or cz > 1:
            return False
        xy = (ax ** (2 / self.e2) + by ** (2 / self.e2)) ** (self.e2 / self.e1)
        return xy + cz ** (2 / self.e1) <= 1.0

    def bounds(self):
        """Axis-aligned box (in the parent frame) that holds the solid."""
        lo, hi = [0.0] * 3, [0.0] * 3
        for i in range(3):
            ext = sum(abs(self.rot[i][k]) * self.semi[k] for k in range(3))
            lo[i], hi[i] = self.centre[i] - ext, self.centre[i] + ext
        return lo, hi

    def mesh(self):
        """(vertices, normals, triangles) of the surface, outward normals, counter-clockwise faces."""
        a, b, c = self.semi
        verts, norms = [], []

        def point(eta, omega):
            ce, se = spow(math.cos(eta), self.e1), spow(math.sin(eta), self.e1)
            cw, sw = spow(math.cos(omega), self.e2), spow(math.sin(omega), self.e2)
            p = (a * ce * cw, b * ce * sw, c * se)
            # the gradient of the implicit function: the normal, exact for any e1, e2
            nce, nse = spow(math.cos(eta), 2 - self.e1), spow(math.sin(eta), 2 - self.e1)
            ncw, nsw = spow(math.cos(omega), 2 - self.e2), spow(math.sin(omega), 2 - self.e2)
            n = (nce * ncw / a, nce * nsw / b, nse / c)
            return p, n

        def add(p, n):
            p = matvec(self.rot, p)
            p = tuple(p[i] + self.centre[i] for i in range(3))
            n = normalize(matvec(self.rot, n))
            verts.append(p)
            norms.append(n)
            return len(verts) - 1

        south = add((0.0, 0.0, -c), (0.0, 0.0, -1.0))
        rings = []
        for j in range(1, self.nv):
            eta = -math.pi / 2 + math.pi * j / self.nv
            ring = []
            for i in range(self.nu):
                omega = -math.pi + 2 * math.pi * i / self.nu
                ring.append(add(*point(eta, omega)))
            rings.append(ring)
        north = add((0.0, 0.0, c), (0.0, 0.0, 1.0))
        tris = []
        nu = self.nu
        for i in range(nu):
            tris.append((south, rings[0][(i + 1) % nu], rings[0][i]))
        for j in range(len(rings) - 1):
            lo, hi = rings[j], rings[j + 1]
            for i in range(nu):
                k = (i + 1) % nu
                tris.append((lo[i], lo[k], hi[k]))
                tris.append((lo[i], hi[k], hi[i]))
        for i in range(nu):
            tris.append((north, rings[-1][i], rings[-1][(i + 1) % nu]))
        return verts, norms, tris


def spow(v, e):
    """sign(v) |v|^e"""
    return math.copysign(abs(v) ** e, v) if v != 0 else 0.0


def rpy_matrix(roll, pitch, yaw):
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def matvec(m, v):
    return tuple(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3))


def normalize(v):
    n = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
    return (v[0] / n, v[1] / n, v[2] / n) if n > 0 else (0.0, 0.0, 1.0)


# ---------------------------------------------------------------- the solids, per mesh (link frame)
# Numbers in metres. Frames: body at the trunk centre; head at the head_tilt axis; jaw at the
# mouth axis; legs at their hip (upper) and knee (lower) axes, leg pointing down (-z) at zero
# angles; tail at the tail joints, pointing back (-x). Keep them in step with make_aibo_urdf.py.
SE = Superellipsoid
SHAPES = {
    'body': [
        SE((0.0, 0.0, 0.0), (0.100, 0.055, 0.045), 0.35, 0.45, nu=40, nv=22),
    ],
    'head': [
        SE((0.028, 0.0, 0.012), (0.046, 0.042, 0.036), 0.55, 0.60, nu=32, nv=16),     # cranium
        SE((0.066, 0.0, -0.008), (0.024, 0.027, 0.018), 0.50, 0.60, nu=24, nv=12),    # muzzle, tip at x 0.090
        SE((0.004, 0.046, 0.020), (0.020, 0.004, 0.024), 0.60, 0.60, rpy=(0.30, 0.45, 0.0), nu=16, nv=8),   # left ear
        SE((0.004, -0.046, 0.020), (0.020, 0.004, 0.024), 0.60, 0.60, rpy=(-0.30, 0.45, 0.0), nu=16, nv=8),  # right ear
    ],
    'jaw': [
        SE((0.021, 0.0, -0.007), (0.023, 0.021, 0.008), 0.50, 0.55, nu=24, nv=12),
    ],
    'upper_leg': [
        SE((0.0, 0.0, -0.033), (0.016, 0.011, 0.046), 0.45, 0.60, nu=24, nv=20),
    ],
    'lower_leg': [
        SE((0.0, 0.0, -0.032), (0.013, 0.010, 0.040), 0.45, 0.60, nu=24, nv=18),       # shin
        SE((0.004, 0.0, -0.068), (0.018, 0.013, 0.012), 0.50, 0.55, nu=24, nv=12),     # paw, sole at z -0.080
    ],
    'tail': [
        SE((-0.030, 0.0, 0.0), (0.032, 0.007, 0.008), 0.70, 0.80, nu=20, nv=14),
    ],
}


def write_obj(path, name, shapes):
    verts, norms, tris = [], [], []
    for s in shapes:
        v, n, t = s.mesh()
        base = len(verts)
        verts += v
        norms += n
        tris += [(a + base, b + base, c + base) for a, b, c in t]
    lines = [f'# {name}: AIBO-like dog, generated by tools/make_aibo_meshes.py (metres, link frame)',
             f'# {len(verts)} vertices, {len(tris)} triangles',
             f'o {name}']
    lines += [f'v {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}' for p in verts]
    lines += [f'vn {n[0]:.5f} {n[1]:.5f} {n[2]:.5f}' for n in norms]
    lines += [f'f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}' for a, b, c in tris]
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    return len(tris)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out', default=os.path.join(ROOT, 'models', 'aibo', 'meshes'))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for name, shapes in SHAPES.items():
        n = write_obj(os.path.join(args.out, name + '.obj'), name, shapes)
        print(f'{name}.obj: {n} triangles')


if __name__ == '__main__':
    main()
