#!/usr/bin/python3
"""Check the AIBO-like dog's poses and motor sequences against its URDF.

    tools/check_aibo_poses.py [--urdf FILE] [--motions FILE] [--pose NAME] [--sweep]

For every pose in models/aibo/motions.yaml it sets the joints (the others at zero), rests the
robot on flat ground on its four foot spheres, and prints the body height, pitch and roll, the
feet, the lowest point of every other collision shape, the clearance between collision shapes
of links that no joint connects (which matters when self-collision is on) and how far the
centre of mass lies inside the feet's support polygon. It then checks that every joint value
in the poses and keyframes keeps 3 deg from the URDF limits, that no keyframe asks a joint to
move faster than its velocity limit (assuming a minimum-jerk move between keyframes, peak speed
1.875 x the mean, from any of the poses as the start) and that every loop ends where it starts.
--sweep also moves the head, mouth and tail joints through their ranges in the stand pose and
reports the smallest self-clearance. Exit status 1 when a check fails.

Python 3 standard library only; reads the motions file with a small reader for exactly the
subset of YAML that file uses (flow mappings one per line under block keys).
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEG = math.pi / 180
MARGIN_DEG = 3.0            # keep joint values this far inside the limits
PEAK_FACTOR = 1.875         # peak / mean speed of a minimum-jerk move
STAND_PITCH_TOL_DEG = 1.0
STAND_FEET_TOL_M = 0.002
CONTACT_TOL_M = 0.0005      # a shape lower than this above the ground counts as touching
LEGS = ('fl', 'fr', 'hl', 'hr')


# ---------------------------------------------------------------- small linear algebra
def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def scale(a, s):
    return [x * s for x in a]


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def axis_angle(axis, a):
    x, y, z = scale(axis, 1 / norm(axis))
    c, s, t = math.cos(a), math.sin(a), 1 - math.cos(a)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


class Frame:
    """A rigid transform: p_parent = R p + t."""

    def __init__(self, r=None, t=None):
        self.r = r or [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        self.t = t or [0.0, 0.0, 0.0]

    def __mul__(self, o):
        return Frame(mat_mul(self.r, o.r), add(mat_vec(self.r, o.t), self.t))

    def apply(self, p):
        return add(mat_vec(self.r, p), self.t)

    def inverse(self):
        rt = transpose(self.r)
        return Frame(rt, scale(mat_vec(rt, self.t), -1))


# ---------------------------------------------------------------- URDF
def floats(s, n=3):
    v = [float(x) for x in (s or '').split()]
    return v if v else [0.0] * n


def origin_frame(el):
    o = el.find('origin') if el is not None else None
    if o is None:
        return Frame()
    return Frame(rpy_matrix(*floats(o.get('rpy'))), floats(o.get('xyz')))


class Shape:
    def __init__(self, kind, frame, dims):
        self.kind, self.frame, self.dims = kind, frame, dims    # box: half extents; sphere: r; cylinder: r, half length

    def sdf_local(self, p):
        if self.kind == 'sphere':
            return norm(p) - self.dims[0]
        if self.kind == 'box':
            q = [abs(p[i]) - self.dims[i] for i in range(3)]
            outside = norm([max(x, 0.0) for x in q])
            return outside + min(max(q), 0.0)
        r, hl = self.dims
        d = (math.hypot(p[0], p[1]) - r, abs(p[2]) - hl)
        return min(max(d), 0.0) + math.hypot(max(d[0], 0.0), max(d[1], 0.0))

    def surface_local(self):
        pts = []
        if self.kind == 'sphere':
            n, r = 80, self.dims[0]
            for i in range(n):
                z = 1 - 2 * (i + 0.5) / n
                a = i * math.pi * (3 - math.sqrt(5))
                s = math.sqrt(1 - z * z)
                pts.append([r * s * math.cos(a), r * s * math.sin(a), r * z])
        elif self.kind == 'box':
            h, m = self.dims, 7
            g = [-1 + 2 * i / (m - 1) for i in range(m)]
            for ax in range(3):
                for sgn in (-1, 1):
                    for u in g:
                        for v in g:
                            p = [0.0, 0.0, 0.0]
                            o = [k for k in range(3) if k != ax]
                            p[ax] = sgn * h[ax]
                            p[o[0]], p[o[1]] = u * h[o[0]], v * h[o[1]]
                            pts.append(p)
        else:
            r, hl = self.dims
            for k in range(9):
                z = -hl + 2 * hl * k / 8
                for i in range(16):
                    a = 2 * math.pi * i / 16
                    pts.append([r * math.cos(a), r * math.sin(a), z])
            for z in (-hl, hl):
                for rr in (0.0, 0.5 * r):
                    for i in range(8):
                        a = 2 * math.pi * i / 8
                        pts.append([rr * math.cos(a), rr * math.sin(a), z])
        return pts

    def lowest(self, up, frame):
        """Smallest value of up.p over the solid, the shape placed by frame (link in body)."""
        f = frame * self.frame
        c = f.t
        if self.kind == 'sphere':
            return dot(up, c) - self.dims[0]
        if self.kind == 'box':
            return min(dot(up, f.apply([sx * self.dims[0], sy * self.dims[1], sz * self.dims[2]]))
                       for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1))
        r, hl = self.dims
        a = [f.r[0][2], f.r[1][2], f.r[2][2]]
        ca = dot(up, a)
        return dot(up, c) - abs(ca) * hl - r * math.sqrt(max(0.0, 1 - ca * ca))


class Robot:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.links = {}
        for l in root.findall('link'):
            inert = l.find('inertial')
            mass, com = 0.0, [0.0, 0.0, 0.0]
            if inert is not None:
                mass = float(inert.find('mass').get('value'))
                com = origin_frame(inert).t
            shapes = []
            for c in l.findall('collision'):
                g = c.find('geometry')[0]
                if g.tag == 'box':
                    dims = [0.5 * x for x in floats(g.get('size'))]
                elif g.tag == 'sphere':
                    dims = [float(g.get('radius'))]
                elif g.tag == 'cylinder':
                    dims = [float(g.get('radius')), 0.5 * float(g.get('length'))]
                else:
                    continue
                shapes.append(Shape(g.tag, origin_frame(c), dims))
            self.links[l.get('name')] = {'mass': mass, 'com': com, 'shapes': shapes}
        self.joints = {}
        self.children = {}
        for j in root.findall('joint'):
            lim = j.find('limit')
            ax = j.find('axis')
            d = {'name': j.get('name'), 'type': j.get('type'), 'parent': j.find('parent').get('link'),
                 'child': j.find('child').get('link'), 'origin': origin_frame(j),
                 'axis': floats(ax.get('xyz')) if ax is not None else [1.0, 0.0, 0.0],
                 'lower': float(lim.get('lower', 0)) if lim is not None else 0.0,
                 'upper': float(lim.get('upper', 0)) if lim is not None else 0.0,
                 'velocity': float(lim.get('velocity', 0)) if lim is not None else 0.0}
            self.joints[d['name']] = d
            self.children.setdefault(d['parent'], []).append(d)
        kids = {j['child'] for j in self.joints.values()}
        self.root = next(n for n in self.links if n not in kids)
        # ODE bodies: a fixed joint merges the child into its parent's body
        self.body_of = {self.root: self.root}
        self.connected = set()
        stack = [self.root]
        while stack:
            p = stack.pop()
            for j in self.children.get(p, []):
                c = j['child']
                if j['type'] == 'fixed':
                    self.body_of[c] = self.body_of[p]
                else:
                    self.body_of[c] = c
                    self.connected.add(frozenset((self.body_of[p], c)))
                stack.append(c)

    def movable(self):
        return [j for j in self.joints.values() if j['type'] != 'fixed']

    def fk(self, q):
        """Link frames in the root (body) frame; q in radians, missing joints at zero."""
        frames = {self.root: Frame()}
        stack = [self.root]
        while stack:
            p = stack.pop()
            for j in self.children.get(p, []):
                f = frames[p] * j['origin']
                a = q.get(j['name'], 0.0)
                if j['type'] != 'fixed' and a:
                    f = f * Frame(axis_angle(j['axis'], a))
                frames[j['child']] = f
                stack.append(j['child'])
        return frames


# ---------------------------------------------------------------- resting on the ground
def feet(robot, frames):
    out = {}
    for p in LEGS:
        link = f'{p}_lower_leg'
        s = next(s for s in robot.links[link]['shapes'] if s.kind == 'sphere')
        out[p] = ((frames[link] * s.frame).t, s.dims[0])
    return out


def rest(robot, q):
    """Rest on the foot spheres: 'up' (world z in the body frame), body height and more."""
    frames = robot.fk(q)
    ft = feet(robot, frames)
    # least-squares plane z = a x + b y + c through the foot centres (body frame)
    pts = [c for c, _ in ft.values()]
    n = len(pts)
    sx = sum(p[0] for p in pts); sy = sum(p[1] for p in pts); sz = sum(p[2] for p in pts)
    sxx = sum(p[0] * p[0] for p in pts); syy = sum(p[1] * p[1] for p in pts); sxy = sum(p[0] * p[1] for p in pts)
    sxz = sum(p[0] * p[2] for p in pts); syz = sum(p[1] * p[2] for p in pts)
    m = [[sxx, sxy, sx], [sxy, syy, sy], [sx, sy, n]]
    rhs = [sxz, syz, sz]
    a, b, _ = solve3(m, rhs)
    up = scale([-a, -b, 1.0], 1 / math.sqrt(a * a + b * b + 1))
    r = list(ft.values())[0][1]
    h = r - min(dot(up, c) for c, _ in ft.values())        # body origin height above the ground
    return frames, ft, up, h


def solve3(m, v):
    det = lambda a: (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                     + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    d = det(m)
    out = []
    for k in range(3):
        mk = [[v[i] if j == k else m[i][j] for j in range(3)] for i in range(3)]
        out.append(det(mk) / d)
    return out


def clearances(robot, frames):
    """Smallest signed distance between collision shapes of links that no joint connects."""
    placed = []
    for name, l in robot.links.items():
        for s in l['shapes']:
            f = frames[name] * s.frame
            placed.append((name, s, f, [f.apply(p) for p in s.surface_local()]))
    out = {}
    for i in range(len(placed)):
        for k in range(i + 1, len(placed)):
            na, sa, fa, pa = placed[i]
            nb, sb, fb, pb = placed[k]
            ba, bb = robot.body_of[na], robot.body_of[nb]
            if ba == bb or frozenset((ba, bb)) in robot.connected:
                continue
            ia, ib = fa.inverse(), fb.inverse()
            d = min(min(sb.sdf_local(ib.apply(p)) for p in pa), min(sa.sdf_local(ia.apply(p)) for p in pb))
            key = tuple(sorted((na, nb)))
            out[key] = min(out.get(key, 1e9), d)
    return out


def convex_hull(points):
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts
    def half(seq):
        h = []
        for p in seq:
            while len(h) >= 2 and ((h[-1][0] - h[-2][0]) * (p[1] - h[-2][1]) - (h[-1][1] - h[-2][1]) * (p[0] - h[-2][0])) <= 0:
                h.pop()
            h.append(p)
        return h
    lower, upper = half(pts), half(reversed(pts))
    return lower[:-1] + upper[:-1]


def support_margin(hull, p):
    """Distance from p to the nearest edge of a counter-clockwise hull, positive inside."""
    best = 1e9
    for i in range(len(hull)):
        a, b = hull[i], hull[(i + 1) % len(hull)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        length = math.hypot(ex, ey)
        best = min(best, (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / length)
    return best


def report_pose(robot, name, q, stand=False):
    fails = []
    frames, ft, up, h = rest(robot, q)
    pitch = math.asin(max(-1.0, min(1.0, up[0]))) / DEG
    roll = math.asin(max(-1.0, min(1.0, up[1]))) / DEG
    print(f'pose {name}:')
    print(f'  body origin {h * 1000:.1f} mm above the ground ({(h - ft["fl"][1]) * 1000:.1f} mm above the foot '
          f'centres); body pitch {pitch:+.2f} deg (nose up +), roll {roll:+.2f} deg')
    hips = {p: robot.fk(q)[f'{p}_shoulder'].t for p in LEGS}
    for p in LEGS:
        c, r = ft[p]
        print(f'  foot {p}: body-frame ({c[0] * 1000:+.1f}, {c[1] * 1000:+.1f}, {c[2] * 1000:+.1f}) mm, '
              f'{(c[0] - hips[p][0]) * 1000:+.1f} mm ahead of its hip, sole {(dot(up, c) - r + h) * 1000:.2f} mm above the ground')
    zs = [c[2] for c, _ in ft.values()]
    if stand:
        spread = max(zs) - min(zs)
        print(f'  stand: feet heights (body frame) within {spread * 1000:.2f} mm, body pitch {pitch:+.2f} deg')
        if spread > STAND_FEET_TOL_M or abs(pitch) > STAND_PITCH_TOL_DEG or abs(roll) > STAND_PITCH_TOL_DEG:
            fails.append(f'{name}: body not level or feet not at one height')
    # lowest point of the other shapes
    ground = []
    for c, r in ft.values():
        ground.append(sub(c, scale(up, r)))
    low = []
    for lname, l in robot.links.items():
        for i, s in enumerate(l['shapes']):
            if lname.endswith('_lower_leg') and s.kind == 'sphere':
                continue
            z = s.lowest(up, frames[lname]) + h
            low.append((z, f'{lname}[{i}] {s.kind}'))
    low.sort()
    print('  lowest other shapes: ' + ', '.join(f'{n} {z * 1000:.1f} mm' for z, n in low[:4]))
    if low[0][0] < -CONTACT_TOL_M:
        fails.append(f'{name}: {low[0][1]} is {-low[0][0] * 1000:.1f} mm below the ground (the feet would not all touch)')
    box = next(s for s in robot.links[robot.root]['shapes'] if s.kind == 'box')
    print(f'  body box lowest corner {(box.lowest(up, Frame()) + h) * 1000:.1f} mm above the ground')
    # centre of mass and support
    mtot, com = 0.0, [0.0, 0.0, 0.0]
    for lname, l in robot.links.items():
        mtot += l['mass']
        com = add(com, scale(frames[lname].apply(l['com']), l['mass']))
    com = scale(com, 1 / mtot)
    e1 = sub([1.0, 0.0, 0.0], scale(up, up[0]))
    e1 = scale(e1, 1 / norm(e1))
    e2 = cross(up, e1)
    hull = convex_hull([(dot(g, e1), dot(g, e2)) for g in ground])
    cm = (dot(com, e1), dot(com, e2))
    margin = support_margin(hull, cm)
    print(f'  centre of mass {(dot(up, com) + h) * 1000:.1f} mm high, {margin * 1000:.1f} mm inside the support polygon '
          f'(forward {cm[0] * 1000:+.1f} mm along the ground from the body origin)')
    if margin < 0.01:
        fails.append(f'{name}: centre of mass less than 10 mm inside the feet')
    cl = clearances(robot, frames)
    worst = sorted(cl.items(), key=lambda kv: kv[1])[:3]
    print('  self-clearance (unjointed links): ' + ', '.join(f'{a}/{b} {d * 1000:.1f} mm' for (a, b), d in worst))
    if worst[0][1] < 0:
        fails.append(f'{name}: {worst[0][0][0]} and {worst[0][0][1]} overlap')
    return fails


# ---------------------------------------------------------------- the motions file
def parse_motions(text):
    lines = []
    for raw in text.splitlines():
        s = raw.split('#', 1)[0].rstrip()
        if s.strip():
            lines.append((len(s) - len(s.lstrip(' ')), s.strip()))
    value, i = block(lines, 0, lines[0][0])
    if i != len(lines):
        raise ValueError(f'cannot read line {i + 1} of the motions file: {lines[i][1]}')
    return value


def block(lines, i, indent):
    if lines[i][1].startswith('- '):
        out = []
        while i < len(lines) and lines[i][0] == indent and lines[i][1].startswith('- '):
            out.append(flow(lines[i][1][2:].strip()))
            i += 1
        return out, i
    out = {}
    while i < len(lines) and lines[i][0] == indent:
        key, _, rest_ = lines[i][1].partition(':')
        i += 1
        if rest_.strip():
            out[key.strip()] = flow(rest_.strip())
        elif i < len(lines) and lines[i][0] > indent:
            out[key.strip()], i = block(lines, i, lines[i][0])
        else:
            out[key.strip()] = None
    return out, i


def flow(text):
    tokens, cur = [], ''
    for ch in text:
        if ch in '{}[],:':
            if cur.strip():
                tokens.append(cur.strip())
            tokens.append(ch)
            cur = ''
        else:
            cur += ch
    if cur.strip():
        tokens.append(cur.strip())
    pos = [0]

    def value():
        t = tokens[pos[0]]
        pos[0] += 1
        if t == '{':
            d = {}
            while tokens[pos[0]] != '}':
                k = tokens[pos[0]]
                assert tokens[pos[0] + 1] == ':', text
                pos[0] += 2
                d[k] = value()
                if tokens[pos[0]] == ',':
                    pos[0] += 1
            pos[0] += 1
            return d
        if t == '[':
            out = []
            while tokens[pos[0]] != ']':
                out.append(value())
                if tokens[pos[0]] == ',':
                    pos[0] += 1
            pos[0] += 1
            return out
        try:
            return float(t) if any(c in t for c in '.eE') else int(t)
        except ValueError:
            return t

    v = value()
    assert pos[0] == len(tokens), text
    return v


# ---------------------------------------------------------------- checks on the motions
def check_limits(robot, where, joints, fails):
    for j, v in joints.items():
        if j not in robot.joints:
            fails.append(f'{where}: no joint {j}')
            continue
        lo, hi = robot.joints[j]['lower'] / DEG, robot.joints[j]['upper'] / DEG
        if not (lo + MARGIN_DEG - 1e-6 <= v <= hi - MARGIN_DEG + 1e-6):
            fails.append(f'{where}: {j} = {v} deg is not within [{lo:.1f}, {hi:.1f}] with {MARGIN_DEG} deg to spare')


def check_sequence(robot, name, seq, poses, starts, fails):
    kfs = seq['keyframes']
    worst = (0.0, '')
    for start_name, start in starts.items():
        state = dict(start)
        t_prev = 0.0
        states = []
        for k in kfs:
            target = dict(state)
            if 'pose' in k:
                target.update(poses[k['pose']])
            target.update(k.get('joints', {}))
            dt = k['at_s'] - t_prev
            if dt <= 0:
                fails.append(f'sequence {name}: keyframe times must increase')
                return
            for j, v in target.items():
                if j in robot.joints and v != state.get(j, 0.0):
                    speed = PEAK_FACTOR * abs(v - state.get(j, 0.0)) * DEG / dt
                    ratio = speed / robot.joints[j]['velocity']
                    if ratio > worst[0]:
                        worst = (ratio, f'{j} at {k["at_s"]} s from {start_name}: {speed:.2f} rad/s')
            states.append((k['at_s'], dict(target)))
            state, t_prev = target, k['at_s']
        if 'loop_s' in seq:
            a, b = seq['loop_s']
            sa = [s for t, s in states if abs(t - a) < 1e-9]
            sb = [s for t, s in states if abs(t - b) < 1e-9]
            if not sa or not sb:
                fails.append(f'sequence {name}: loop_s times must be keyframe times')
            elif sa[0] != sb[0]:
                diff = sorted(j for j in set(sa[0]) | set(sb[0]) if sa[0].get(j) != sb[0].get(j))
                fails.append(f'sequence {name}: the loop does not end where it starts ({", ".join(diff)})')
    sounds = [f'{k["sound"]}@{k["at_s"]}' for k in kfs if 'sound' in k]
    print(f'  {name}: {len(kfs)} keyframes, ends {kfs[-1]["at_s"]} s'
          + (f', loops {seq["loop_s"]}' if 'loop_s' in seq else '')
          + (f', sounds {" ".join(sounds)}' if sounds else '')
          + f'; fastest {worst[0] * 100:.0f}% of the limit ({worst[1]})')
    if worst[0] > 1.0:
        fails.append(f'sequence {name}: {worst[1]} exceeds the velocity limit')


def subtree(robot, link):
    out, stack = set(), [link]
    while stack:
        l = stack.pop()
        out.add(l)
        stack += [j['child'] for j in robot.children.get(l, [])]
    return out


def sweep(robot, poses, fails):
    base = dict(poses['stand'])
    for j in ('neck_tilt', 'head_pan', 'head_tilt', 'mouth', 'tail_pan', 'tail_tilt'):
        lo, hi = robot.joints[j]['lower'], robot.joints[j]['upper']
        moved = subtree(robot, robot.joints[j]['child'])
        worst = (1e9, '')
        for k in range(13):
            q = {n: v * DEG for n, v in base.items()}
            q[j] = lo + (hi - lo) * k / 12
            for pair, d in clearances(robot, robot.fk(q)).items():
                if (pair[0] in moved) != (pair[1] in moved) and d < worst[0]:
                    worst = (d, f'{pair[0]}/{pair[1]} at {q[j] / DEG:.0f} deg')
        print(f'  {j} over its range (rest as in stand): smallest self-clearance {worst[0] * 1000:.1f} mm ({worst[1]})')
        if worst[0] < 0:
            fails.append(f'sweep of {j}: {worst[1]} overlap')


def check_keyframe_states(robot, name, seq, poses, fails):
    """Ground and self-clearance at every keyframe (after the first, which sets a whole pose)."""
    state = {}
    worst_ground, worst_self = (1e9, ''), (1e9, '')
    for k in seq['keyframes']:
        if 'pose' in k:
            state.update(poses[k['pose']])
        state.update(k.get('joints', {}))
        q = {j: v * DEG for j, v in state.items()}
        frames, ft, up, h = rest(robot, q)
        for lname, l in robot.links.items():
            for s in l['shapes']:
                if lname.endswith('_lower_leg') and s.kind == 'sphere':
                    continue
                z = s.lowest(up, frames[lname]) + h
                if z < worst_ground[0]:
                    worst_ground = (z, f'{lname} at {k["at_s"]} s')
        for pair, d in clearances(robot, frames).items():
            if d < worst_self[0]:
                worst_self = (d, f'{pair[0]}/{pair[1]} at {k["at_s"]} s')
    print(f'    keyframes: lowest shape besides the feet {worst_ground[0] * 1000:.1f} mm above the ground ({worst_ground[1]}), '
          f'smallest self-clearance {worst_self[0] * 1000:.1f} mm ({worst_self[1]})')
    if worst_ground[0] < -CONTACT_TOL_M:
        fails.append(f'sequence {name}: {worst_ground[1]} goes below the ground')
    if worst_self[0] < 0:
        fails.append(f'sequence {name}: {worst_self[1]} overlap')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--urdf', default=os.path.join(ROOT, 'models', 'aibo', 'aibo.urdf'))
    ap.add_argument('--motions', default=os.path.join(ROOT, 'models', 'aibo', 'motions.yaml'))
    ap.add_argument('--pose', help='report this pose only')
    ap.add_argument('--sweep', action='store_true')
    args = ap.parse_args()
    robot = Robot(args.urdf)
    with open(args.motions) as fh:
        motions = parse_motions(fh.read())
    poses = motions['poses']
    fails = []
    total = sum(l['mass'] for l in robot.links.values())
    print(f'{os.path.basename(args.urdf)}: {len(robot.links)} links, {len(robot.movable())} movable joints, '
          f'total mass {total:.3f} kg')
    for name, joints in poses.items():
        if args.pose and name != args.pose:
            continue
        check_limits(robot, f'pose {name}', joints, fails)
        fails += report_pose(robot, name, {j: v * DEG for j, v in joints.items()}, stand=(name == 'stand'))
    if not args.pose:
        print('sequences:')
        starts = {'zero': {}}
        starts.update({n: dict(p) for n, p in poses.items()})
        for name, seq in motions['sequences'].items():
            for k in seq['keyframes']:
                check_limits(robot, f'sequence {name} at {k["at_s"]} s', k.get('joints', {}), fails)
                if 'pose' in k and k['pose'] not in poses:
                    fails.append(f'sequence {name}: no pose {k["pose"]}')
            check_sequence(robot, name, seq, poses, starts, fails)
            check_keyframe_states(robot, name, seq, poses, fails)
    if args.sweep:
        print('sweeps:')
        sweep(robot, poses, fails)
    for f in fails:
        print('FAIL ' + f)
    print('all checks passed' if not fails else f'{len(fails)} checks failed')
    return 1 if fails else 0


if __name__ == '__main__':
    sys.exit(main())
