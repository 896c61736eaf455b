#!/usr/bin/env python3
"""Generates tres's three low-poly glTF 2.0 models: the aircraft, the rocket and the crewman.

    python3 assets/generate_models.py [--out DIR]     (default: assets/models beside this script)

Python 3 standard library only. The output is byte-identical from run to run: every coordinate
is rounded to 1e-6 ft before it is packed as float32, the JSON is written with sorted keys and
no timestamp, and nothing depends on dictionary or file-system order.

Units and axes: the files hold FEET in tres's model axes, not glTF's metres and +Z-forward
convention. Aircraft: the aircraft axes A of docs/model.md (x forward, y up, z out the right wing,
origin at the seated crewman's CG). Rocket: x along the axis toward the nose, origin at its CG.
Crewman: x chest-forward, y foot-to-head, z to his right, origin at his CG. The three sets of
axes are right-handed and y is up, as in glTF, so the loader's glTF-to-tres matrix is the
identity (assets/src/model.cpp says so where it is applied).

Every surface has explicit flat normals on per-face vertices (smooth-normal generation darkens
flat slabs, docs/rendering-stack.md). The closed parts (fuselage with its open cockpit well, the left and
right halves of the wing and the tailplane, fin, and every rocket and crewman part) are
watertight with outward winding; the script checks that before writing, because the clearance
judgement's inside test relies on it. Each wing and tailplane half ends at the fuselage's side,
its root face ROOT_BURIAL inside the skin, so that no surface of it lies deep inside the
fuselage (the clearance judgement measures to every surface of a part).

The aircraft is a likeness laid out after docs/aircraft.md: every position is an estimate
matched to the published overall dimensions of the A-1H, not a survey of the airframe.
"""

import argparse
import base64
import json
import math
import pathlib
import struct
import sys

# ---------------------------------------------------------------------------------------------
# Numbers and small vector helpers


def q6(x):
    """Rounds to 1e-6 ft so that libm differences in the last bit do not reach the files;
    `+ 0.0` turns -0.0 into 0.0."""
    return round(x, 6) + 0.0


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def lerp(a, b, s):
    return a + (b - a) * s


def table(rows, x):
    """Piecewise-linear lookup in rows [(x, v0, v1, ...)] sorted by increasing x."""
    if x <= rows[0][0]:
        return rows[0][1:]
    for lo, hi in zip(rows, rows[1:]):
        if x <= hi[0]:
            s = (x - lo[0]) / (hi[0] - lo[0])
            return tuple(lerp(a, b, s) for a, b in zip(lo[1:], hi[1:]))
    return rows[-1][1:]


# ---------------------------------------------------------------------------------------------
# Meshes


class Mesh:
    """Triangles with flat normals, one material colour. Points are rounded on entry so that
    shared corners of neighbouring triangles are bit-identical (the watertightness check and
    the clearance judgement's inside test both depend on it)."""

    def __init__(self, closed):
        self.closed = closed
        self.tris = []

    def tri(self, a, b, c):
        a, b, c = (tuple(q6(v) for v in p) for p in (a, b, c))
        n = cross(sub(b, a), sub(c, a))
        if norm(n) < 1e-9:
            raise ValueError(f"degenerate triangle {a} {b} {c}")
        self.tris.append((a, b, c))

    def quad(self, a, b, c, d):
        """a-b-c-d counter-clockwise seen from outside."""
        self.tri(a, b, c)
        self.tri(a, c, d)

    def quad_facing(self, a, b, c, d, outward):
        """A planar quad wound so that its normal points along `outward`."""
        if dot(cross(sub(b, a), sub(c, a)), outward) < 0:
            a, b, c, d = a, d, c, b
        self.quad(a, b, c, d)

    def loft(self, rings, cap_start=True, cap_end=True):
        """Skin between rings of equal size. Winding rule: with the rings stacked along the loft
        axis k and each ring running from axis i toward axis j, (i, j, k) a cyclic order of
        (x, y, z) [x-loft: ring from +y toward +z; z-loft: from +x toward +y; y-loft: from +z
        toward +x], quad (r[j], r[j+1], s[j+1], s[j]) faces outward. A ring of one point is a
        tip (a cone's apex)."""
        for r, s in zip(rings, rings[1:]):
            if len(r) == 1:
                for j in range(len(s)):
                    self.tri(r[0], s[(j + 1) % len(s)], s[j])
            elif len(s) == 1:
                for j in range(len(r)):
                    self.tri(r[j], r[(j + 1) % len(r)], s[0])
            else:
                n = len(r)
                for j in range(n):
                    self.quad(r[j], r[(j + 1) % n], s[(j + 1) % n], s[j])
        if cap_start and len(rings[0]) > 1:
            self.cap(rings[0], reverse=True)
        if cap_end and len(rings[-1]) > 1:
            self.cap(rings[-1], reverse=False)

    def cap(self, ring, reverse):
        """A fan from the ring's centroid (every cap here is star-shaped about it)."""
        c = scale((sum(p[0] for p in ring), sum(p[1] for p in ring), sum(p[2] for p in ring)),
                  1.0 / len(ring))
        n = len(ring)
        for j in range(n):
            a, b = ring[j], ring[(j + 1) % n]
            if reverse:
                self.tri(c, b, a)
            else:
                self.tri(c, a, b)

    def check_closed(self, name):
        """Every directed edge once and its reverse once (watertight, consistently wound) and a
        positive enclosed volume (wound outward)."""
        edges = {}
        volume = 0.0
        for a, b, c in self.tris:
            for e in ((a, b), (b, c), (c, a)):
                edges[e] = edges.get(e, 0) + 1
            volume += dot(a, cross(b, c)) / 6.0
        for (a, b), count in edges.items():
            if count != 1 or edges.get((b, a), 0) != 1:
                raise ValueError(f"{name}: edge {a} -> {b} is not shared by exactly two "
                                 f"consistently wound triangles")
        if volume <= 0.0:
            raise ValueError(f"{name}: enclosed volume {volume} is not positive (wound inward)")
        return volume


# ---------------------------------------------------------------------------------------------
# The aircraft (docs/aircraft.md). A axes: x forward, y up, z right wing; ft; origin at the seated CG.

COCKPIT_FWD_X = 2.0     # the opening has no top surface from here ...
COCKPIT_AFT_X = -4.0    # ... to here,
COCKPIT_HALF_Z = 1.25   # for |z| up to this,
COCKPIT_RIM_Y = 0.5     # with its rim at this height (HTSTR above the seated CG).
COCKPIT_FLOOR_Y = -2.5  # floor of the well: above the wing's upper surface at the root
NOSE_X = 14.0           # spinner tip
TAIL_X = -24.85         # fuselage tail end; 38.85 ft overall
THRUST_LINE_Y = -0.5    # propeller centre height

# Fuselage sections: x, deck centre height y_top, deck half-width a, shoulder height y_sh at
# |z| = a, half-width w, height y_w of the widest point, bottom y_bot, lower-arc exponent.
# Estimates: a 5 ft wide cowl at x = 8, a flat deck at the rim height over the cockpit, a
# turtle deck behind it and a 2 ft deep tail end; the belly under the wing is deep enough to
# enclose the wing's centre section (lowest -4.45 at x = 2), so that each wing half's root
# lies wholly on the fuselage's side.
FUSELAGE_ROWS = [
    (-24.85, 0.50, 0.20, 0.48, 0.50, -0.50, -1.50, 2.0),
    (-23.50, 0.52, 0.20, 0.50, 0.55, -0.50, -1.50, 2.0),
    (-22.00, 0.56, 0.22, 0.52, 0.62, -0.50, -1.55, 2.0),
    (-20.00, 0.63, 0.25, 0.57, 0.75, -0.55, -1.65, 2.0),
    (-18.00, 0.72, 0.30, 0.62, 0.90, -0.60, -1.80, 2.0),
    (-15.50, 0.85, 0.35, 0.70, 1.15, -0.70, -2.10, 2.0),
    (-13.00, 1.00, 0.40, 0.80, 1.40, -0.85, -2.50, 2.0),
    (-10.50, 1.15, 0.50, 0.90, 1.65, -1.00, -3.00, 2.2),
    (-8.50, 1.25, 0.60, 0.95, 1.85, -1.15, -3.40, 2.3),
    (-6.50, 1.30, 0.80, 0.95, 2.05, -1.25, -3.85, 2.4),
    (-5.00, 1.05, 1.05, 0.75, 2.15, -1.30, -4.20, 2.4),
    (-4.00, 0.50, 1.25, 0.50, 2.20, -1.30, -4.35, 2.4),
    (2.00, 0.50, 1.25, 0.50, 2.25, -1.30, -4.45, 2.4),
    (3.00, 0.70, 1.15, 0.65, 2.30, -1.20, -4.40, 2.4),
    (4.00, 1.00, 1.00, 0.90, 2.35, -1.10, -4.25, 2.3),
    (6.00, 1.60, 0.60, 1.55, 2.45, -0.80, -3.50, 2.2),
    (8.00, 1.95, 0.35, 1.95, 2.50, -0.60, -3.10, 2.0),
    (10.00, 1.95, 0.30, 1.95, 2.50, -0.55, -3.05, 2.0),
    (11.00, 1.85, 0.30, 1.85, 2.45, -0.50, -2.95, 2.0),
    (12.00, 1.65, 0.30, 1.65, 2.25, -0.50, -2.75, 2.0),
    (12.35, 1.35, 0.30, 1.35, 1.95, -0.50, -2.45, 2.0),  # cowl lip
]
SPINNER_ROWS = [(12.45, 1.10), (12.90, 1.00), (13.30, 0.80), (13.70, 0.45)]  # x, radius
FUSELAGE_STATIONS = [-24.85, -23.5, -22.0, -20.0, -18.0, -15.5, -13.0, -10.5, -8.5, -6.5, -5.0,
                     -4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 11.0, 12.0,
                     12.35]
DECK_SEGMENTS = 4
UPPER_ARC_SEGMENTS = 4
LOWER_ARC_SEGMENTS = 5


def fuselage_ring(x, y_top, a, y_sh, w, y_w, y_bot, n_low):
    """One section, running from +y toward +z (the x-loft winding rule): across the deck from
    the left shoulder to the right one, down the right side (upper arc to the widest point,
    lower arc to the keel), up the left side. The deck is a parabola of crown y_top - y_sh
    (flat where that is zero, over the cockpit), so the shoulders sit exactly at |z| = a."""
    crown = y_top - y_sh
    deck = []
    for k in range(DECK_SEGMENTS + 1):
        z = -a + 2.0 * a * k / DECK_SEGMENTS
        deck.append((x, y_sh + crown * (1.0 - (z / a) ** 2), z))
    right = []
    for m in range(1, UPPER_ARC_SEGMENTS + 1):  # shoulder to widest point; horizontal at the shoulder
        t = 0.5 * math.pi * m / UPPER_ARC_SEGMENTS
        right.append((x, y_w + (y_sh - y_w) * math.cos(t), a + (w - a) * math.sin(t)))
    for m in range(1, LOWER_ARC_SEGMENTS + 1):  # widest point to keel, a superellipse quarter
        t = 0.5 * math.pi * m / LOWER_ARC_SEGMENTS
        c, s = math.cos(t), math.sin(t)
        zc = w * (c ** (2.0 / n_low)) if m < LOWER_ARC_SEGMENTS else 0.0
        right.append((x, y_w - (y_w - y_bot) * (s ** (2.0 / n_low)), zc))
    left = [(p[0], p[1], -p[2]) for p in reversed(right[:-1])]  # keel (z = 0) not repeated
    return deck + right + left


def spinner_ring(x, r):
    return fuselage_ring(x, THRUST_LINE_Y + r, 0.2 * r, THRUST_LINE_Y + r, r, THRUST_LINE_Y,
                         THRUST_LINE_Y - r, 2.0)


def build_fuselage():
    """A lofted, closed body with a well let into it under the cockpit opening: walls at
    |z| = COCKPIT_HALF_Z and x = COCKPIT_FWD_X, COCKPIT_AFT_X, and a floor. The well is outside
    the solid, so a crewman rising through the opening is clear of the fuselage."""
    mesh = Mesh(closed=True)
    rings = [fuselage_ring(x, *table(FUSELAGE_ROWS, x)) for x in FUSELAGE_STATIONS]
    rings += [spinner_ring(x, r) for x, r in SPINNER_ROWS]
    rings.append([(NOSE_X, THRUST_LINE_Y, 0.0)])
    xs = FUSELAGE_STATIONS + [x for x, _ in SPINNER_ROWS]

    n = len(rings[0])
    for i, (r, s) in enumerate(zip(rings, rings[1:])):
        if len(s) == 1:
            for j in range(n):
                mesh.tri(r[j], r[(j + 1) % n], s[0])
            continue
        open_top = COCKPIT_AFT_X <= xs[i] and xs[i + 1] <= COCKPIT_FWD_X
        for j in range(n):
            if open_top and j < DECK_SEGMENTS:
                continue  # the cockpit opening: no deck quads here
            mesh.quad(r[j], r[(j + 1) % n], s[(j + 1) % n], s[j])
    mesh.cap(rings[0], reverse=True)  # tail end

    # The well. Its rim is the deck of the stations over the cockpit (flat, at the rim height).
    cockpit = [i for i, x in enumerate(xs) if COCKPIT_AFT_X <= x <= COCKPIT_FWD_X and len(rings[i]) > 1]
    for i in cockpit:
        for k in range(DECK_SEGMENTS + 1):
            p = rings[i][k]
            off_rim = abs(p[1] - COCKPIT_RIM_Y) > 1e-12
            off_edge = k in (0, DECK_SEGMENTS) and abs(abs(p[2]) - COCKPIT_HALF_Z) > 1e-12
            if off_rim or off_edge:
                raise ValueError(f"cockpit rim not at y = {COCKPIT_RIM_Y}, |z| = {COCKPIT_HALF_Z} at x = {xs[i]}")

    def floor(p):
        return (p[0], COCKPIT_FLOOR_Y, p[2])

    for i, i2 in zip(cockpit, cockpit[1:]):
        left_a, left_b = rings[i][0], rings[i2][0]
        right_a, right_b = rings[i][DECK_SEGMENTS], rings[i2][DECK_SEGMENTS]
        mesh.quad_facing(right_a, right_b, floor(right_b), floor(right_a), (0, 0, -1))
        mesh.quad_facing(left_a, left_b, floor(left_b), floor(left_a), (0, 0, 1))
        for k in range(DECK_SEGMENTS):
            a, b = rings[i][k], rings[i][k + 1]
            c, d = rings[i2][k + 1], rings[i2][k]
            mesh.quad_facing(floor(a), floor(b), floor(c), floor(d), (0, 1, 0))
    for i, facing in ((cockpit[0], (1, 0, 0)), (cockpit[-1], (-1, 0, 0))):
        for k in range(DECK_SEGMENTS):
            a, b = rings[i][k], rings[i][k + 1]
            mesh.quad_facing(a, b, floor(b), floor(a), facing)

    # The well must lie inside the skin: at the floor's height every cockpit section's right
    # side (a polyline from the shoulder down to the keel) must be outboard of the wall.
    for i in cockpit:
        side = rings[i][DECK_SEGMENTS:DECK_SEGMENTS + UPPER_ARC_SEGMENTS + LOWER_ARC_SEGMENTS + 1]
        for p, p2 in zip(side, side[1:]):
            if p2[1] <= COCKPIT_FLOOR_Y <= p[1]:
                z = lerp(p[2], p2[2], (p[1] - COCKPIT_FLOOR_Y) / (p[1] - p2[1]))
                if z < COCKPIT_HALF_Z + 0.1:
                    raise ValueError(f"cockpit well breaks through the skin at x = {xs[i]}")
                break
        else:
            raise ValueError(f"cockpit floor below the keel at x = {xs[i]}")
    return mesh


def naca_half_thickness(xc, t):
    """NACA 4-digit symmetric half-thickness at chord fraction xc, closed trailing edge."""
    return 5.0 * t * (0.2969 * math.sqrt(xc) - 0.1260 * xc - 0.3516 * xc ** 2 + 0.2843 * xc ** 3
                      - 0.1036 * xc ** 4)


AIRFOIL_POINTS = 9  # chordwise points per surface, leading and trailing edges included


def airfoil(le, te, t, up):
    """Section points from the leading edge over the `up` surface to the trailing edge and back
    along the other: positions le + s(te - le) + h(s) * up for the upper surface, - h for the
    lower; cosine spacing. `le`, `te` 3-vectors; returns the closed ring (TE once)."""
    chord = norm(sub(te, le))
    fr = [0.5 * (1.0 - math.cos(math.pi * i / (AIRFOIL_POINTS - 1))) for i in range(AIRFOIL_POINTS)]
    upper = []
    lower = []
    for s in fr:
        base = add(le, scale(sub(te, le), s))
        h = 0.0 if s in (0.0, 1.0) else naca_half_thickness(s, t) * chord
        upper.append(add(base, scale(up, h)))
        lower.append(add(base, scale(up, -h)))
    return upper + list(reversed(lower[1:-1]))  # LE, upper..., TE, lower... (back toward LE)


WING_Y = -3.5
WING_HALF_SPAN = 25.0
WING_DIHEDRAL_FROM = 6.0
WING_DIHEDRAL_DEG = 6.0
WING_STATIONS = [0.0, 3.0, 6.0, 9.5, 13.0, 17.0, 21.0, 25.0]  # z of the right half; 0 is the centre line
ROOT_BURIAL = 0.1     # ft: how far a half's root reaches inside the fuselage's skin (docs/aircraft.md: at most 0.25)
ROOT_CAP_STEPS = 4    # cells of a root face from the upper surface round to the lower one


def wing_chord_y(z):
    return WING_Y + max(0.0, abs(z) - WING_DIHEDRAL_FROM) * math.tan(math.radians(WING_DIHEDRAL_DEG))


def wing_rings():
    """The right wing's sections from the centre line out: straight tapered, root chord 11 ft
    (x +5 to -6) on the centre line, tip chord 5 ft (x +2.5 to -2.5) at z = 25, flat centre
    section, 6 deg dihedral outboard of z = 6; thickness 15 % on the centre line to 9 % at the
    tip. Sections lie in planes z = const (sheared for dihedral, not rotated), so the tip is a
    flat cap at z = 25. Each ring runs from +x (LE) toward +y (the z-loft winding rule)."""
    rings = []
    for z in WING_STATIONS:
        f = z / WING_HALF_SPAN
        y = wing_chord_y(z)
        rings.append(airfoil((lerp(5.0, 2.5, f), y, z), (lerp(-6.0, -2.5, f), y, z), lerp(0.15, 0.09, f),
                             (0.0, 1.0, 0.0)))
    return rings


TAIL_Y = -0.5
TAILPLANE_STATIONS = [0.0, 4.25, 8.5]  # z of the right half


def tailplane_rings():
    """The right tailplane's sections: straight tapered, 17 ft span at y = -0.5, root x -20.0 to
    -24.5 on the centre line, tip -22.0 to -24.5; 10 % thick on the centre line, 8 % at the tip."""
    rings = []
    for z in TAILPLANE_STATIONS:
        f = z / 8.5
        rings.append(airfoil((lerp(-20.0, -22.0, f), TAIL_Y, z), (-24.5, TAIL_Y, z), lerp(0.10, 0.08, f),
                             (0.0, 1.0, 0.0)))
    return rings


def segment_hits(p, q, tris):
    """Parameters s in [0, 1] at which the segment p-q crosses the triangles (Moller-Trumbore),
    in increasing order."""
    d = sub(q, p)
    hits = []
    for a, b, c in tris:
        e1, e2 = sub(b, a), sub(c, a)
        h = cross(d, e2)
        det = dot(e1, h)
        if abs(det) < 1e-15:
            continue
        w = sub(p, a)
        u = dot(w, h) / det
        if u < 0.0 or u > 1.0:
            continue
        k = cross(w, e1)
        v = dot(d, k) / det
        if v < 0.0 or u + v > 1.0:
            continue
        t = dot(e2, k) / det
        if 0.0 <= t <= 1.0:
            hits.append(t)
    hits.sort()  # a crossing through an edge or a vertex of the mesh is found once per triangle
    return [t for i, t in enumerate(hits) if i == 0 or t - hits[i - 1] > 1e-9]


def near_box(tris, lo, hi):
    """The triangles whose bounding boxes meet the box lo-hi."""
    return [t for t in tris
            if all(min(p[k] for p in t) <= hi[k] and max(p[k] for p in t) >= lo[k] for k in range(3))]


def right_half(name, rings, fuselage):
    """The right half (z > 0) of a lifting surface whose full sections `rings` run from the
    centre line out, as a closed solid from its root at the fuselage's side to the tip.

    The root follows the fuselage's skin: each spanwise line of the surface (ring point j from
    ring to ring) is followed inboard from the tip to where it enters the fuselage, and the root
    point is put ROOT_BURIAL further in along it, so the outer surface is the full surface's own
    and no gap shows at the junction. The root face closes the ring along the skin, ROOT_BURIAL
    inside it: for each chordwise pair of upper and lower root points, the points between them
    are pushed out, perpendicular to the pair's chord, to the skin and set back by ROOT_BURIAL.
    So no surface of the half lies much deeper than ROOT_BURIAL inside the fuselage (the faces
    between those points cut a little deeper across the skin's curve: tests/assets measures
    0.145 ft at the deepest, under docs/aircraft.md's 0.25), since the clearance judgement measures
    to every surface of a part."""
    n = len(rings[0])
    lo = tuple(min(p[k] for r in rings[:3] for p in r) - 1.0 for k in range(3))
    hi = tuple(max(p[k] for r in rings[:3] for p in r) + 1.0 for k in range(3))
    skin = near_box(fuselage.tris, lo, hi)

    root, segment = [], None
    for j in range(n):
        crossings = [(k, t) for k in range(len(rings) - 1) for t in segment_hits(rings[k][j], rings[k + 1][j], skin)]
        if len(crossings) % 2 == 0:
            raise ValueError(f"{name}: spanwise line {j} does not run from inside the fuselage to outside")
        k, t = max(crossings)
        if segment not in (None, k):
            raise ValueError(f"{name}: the root crosses more than one segment of the loft")
        segment = k
        a, b = rings[k][j], rings[k + 1][j]
        s = t - ROOT_BURIAL / norm(sub(b, a))
        if s < 0.0:
            raise ValueError(f"{name}: root point {j} too near a section to be set back")
        root.append(add(a, scale(sub(b, a), s)))

    mesh = Mesh(closed=True)
    mesh.loft([root] + rings[segment + 1:], cap_start=False, cap_end=True)

    # The root face. Ring points: 0 the LE, 1 .. m-1 the upper surface, m the TE, then the lower
    # surface back toward the LE; upper i pairs with lower n - i. Column i runs from the upper
    # point through points on the skin to the lower one; the LE and TE columns are single points.
    m = n // 2
    columns = [[root[0]] * (ROOT_CAP_STEPS + 1)]
    for i in range(1, m):
        upper, lower = root[i], root[n - i]
        chord = sub(lower, upper)
        out = (0.0, chord[2], -chord[1])
        out = scale(out, 1.0 / norm(out))
        if out[2] <= 0.0:
            raise ValueError(f"{name}: root column {i} does not face outboard")
        column = [upper]
        for step in range(1, ROOT_CAP_STEPS):
            p = add(upper, scale(chord, step / ROOT_CAP_STEPS))
            hits = segment_hits(sub(p, out), add(p, out), skin)
            if not hits:
                raise ValueError(f"{name}: no skin within 1 ft of root face point {p}")
            t = min(hits, key=lambda h: abs(h - 0.5))
            column.append(add(p, scale(out, 2.0 * t - 1.0 - ROOT_BURIAL)))
        column.append(lower)
        columns.append(column)
    columns.append([root[m]] * (ROOT_CAP_STEPS + 1))
    for c0, c1 in zip(columns, columns[1:]):
        for k in range(ROOT_CAP_STEPS):
            # Wound against the loft's use of the ring edges, so the solid closes consistently.
            a, b, c, d = c0[k], c0[k + 1], c1[k + 1], c1[k]
            if a != b:
                mesh.tri(a, b, c)
            if c != d:
                mesh.tri(a, c, d)
    return mesh


def mirrored(mesh):
    """The mirror image in z (left from right), wound to face outward again."""
    out = Mesh(closed=mesh.closed)
    flip = lambda p: (p[0], p[1], -p[2])
    for a, b, c in mesh.tris:
        out.tri(flip(a), flip(c), flip(b))
    return out


FIN_STATIONS = [0.0, 0.5, 2.0, 3.5, 5.0, 6.5]  # y; the first is a root extension inside the fuselage
FIN_TOP_Y = 6.5


def build_fin():
    """Swept: root (y = 0.5) from x -19.0 to -24.85, top (y = 6.5) from -22.5 to -24.85, with a
    root extension down to y = 0 inside the fuselage so that no gap shows at the tail's crown;
    10 % thick at the root, 8 % at the top; the top is a flat cap. The rudder is not a separate
    surface."""
    mesh = Mesh(closed=True)
    rings = []
    for y in FIN_STATIONS:
        f = max(0.0, (y - 0.5) / (FIN_TOP_Y - 0.5))
        le, te = lerp(-19.0, -22.5, f), TAIL_X
        ring = airfoil((le, y, 0.0), (te, y, 0.0), lerp(0.10, 0.08, f), (0.0, 0.0, -1.0))
        # y-loft winding: the ring must run from +z toward +x. airfoil() runs LE -> (-z side)
        # -> TE -> (+z side) -> LE; from a +z point that heads forward, as required.
        rings.append(ring)
    mesh.loft(rings)
    return mesh


PROPELLER_RADIUS = 6.75
PROPELLER_X = 12.5
PROPELLER_SEGMENTS = 32


def build_propeller_disc():
    """The disc swept by the blades, zero thickness, in the node's x = 0 plane, normal +x
    (double-sided material). Node-local: the node sits at (12.5, -0.5, 0)."""
    mesh = Mesh(closed=False)
    ring = []
    for j in range(PROPELLER_SEGMENTS):
        t = 2.0 * math.pi * j / PROPELLER_SEGMENTS
        ring.append((0.0, PROPELLER_RADIUS * math.cos(t), PROPELLER_RADIUS * math.sin(t)))
    for j in range(PROPELLER_SEGMENTS):
        mesh.tri((0.0, 0.0, 0.0), ring[j], ring[(j + 1) % PROPELLER_SEGMENTS])
    return mesh


def build_blades():
    """Four blades just ahead of the disc, drawn for recognition only (not judged)."""
    mesh = Mesh(closed=True)
    for b in range(4):
        t = 2.0 * math.pi * (b + 0.5) / 4.0
        radial = (0.0, math.cos(t), math.sin(t))
        side = (0.0, -math.sin(t), math.cos(t))
        rings = []
        for r, chord in ((0.9, 0.9), (2.5, 1.05), (5.0, 0.85), (6.65, 0.45)):
            c = add((0.12, 0.0, 0.0), scale(radial, r))
            half = scale(side, 0.5 * chord)
            thick = (0.06, 0.0, 0.0)
            # radial loft; ring order chosen so that outward winding follows (checked below)
            rings.append([add(c, half), add(c, thick), sub(c, half), sub(c, thick)])
        before = len(mesh.tris)
        mesh.loft(rings)
        part = Mesh(closed=True)
        part.tris = mesh.tris[before:]
        try:
            part.check_closed("blade")
        except ValueError:  # wound inward: flip this blade
            mesh.tris[before:] = [(a, c, b) for a, b, c in mesh.tris[before:]]
    return mesh


def build_canopy():
    """Bubble over the opening, x +2.0 to -4.0, top y = 3.0, open at the bottom; drawn as an
    option only (jettisoned before the rocket fires) and never judged."""
    mesh = Mesh(closed=False)
    xc, half_len, height = -1.0, 3.0, 3.0 - COCKPIT_RIM_Y
    stations = [1.9, 1.5, 0.8, 0.0, -1.0, -2.0, -2.9, -3.5, -3.9]
    rings = []
    for x in stations:
        u = abs(x - xc) / half_len
        h = height * (1.0 - u ** 3) ** (1.0 / 3.0)
        wz = COCKPIT_HALF_Z * (1.0 - u ** 4) ** 0.25
        ring = []
        for k in range(11):  # from the left rim over the top to the right rim (from +y to +z)
            t = -0.5 * math.pi + math.pi * k / 10
            ring.append((x, COCKPIT_RIM_Y + h * math.cos(t), wz * math.sin(t)))
        rings.append(ring)
    for r, s in zip(rings, rings[1:]):
        for j in range(len(r) - 1):
            mesh.quad(r[j], r[j + 1], s[j + 1], s[j])
    front, back = (COCKPIT_FWD_X, COCKPIT_RIM_Y, 0.0), (COCKPIT_AFT_X, COCKPIT_RIM_Y, 0.0)
    for j in range(len(rings[0]) - 1):
        mesh.tri(rings[0][j + 1], rings[0][j], back)
        mesh.tri(rings[-1][j], rings[-1][j + 1], front)
    return mesh


# ---------------------------------------------------------------------------------------------
# The rocket (R axes: x toward the nose, origin at the CG; RL = 2.36 ft, tie point XLR = 1.2 ft aft)

RL = 2.36
XLR = 1.2
ROCKET_RADIUS = 0.2
ROCKET_SIDES = 12


def circle_ring_x(x, r, sides=ROCKET_SIDES, yc=0.0):
    """A ring in the plane x = const, from +y toward +z (x-loft winding rule)."""
    return [(x, yc + r * math.cos(2.0 * math.pi * j / sides), r * math.sin(2.0 * math.pi * j / sides))
            for j in range(sides)]


def build_rocket_body():
    mesh = Mesh(closed=True)
    mesh.loft([circle_ring_x(-0.98, ROCKET_RADIUS), circle_ring_x(0.68, ROCKET_RADIUS)])
    return mesh


def build_rocket_nose():
    """Node-local: the node sits at x = 0.68 (the body's front); an ogive to the tip at RL/2."""
    mesh = Mesh(closed=True)
    length = RL / 2.0 - 0.68
    rings = [circle_ring_x(0.0, ROCKET_RADIUS), circle_ring_x(0.2 * length, 0.185),
             circle_ring_x(0.5 * length, 0.14), circle_ring_x(0.8 * length, 0.07), [(length, 0.0, 0.0)]]
    mesh.loft(rings)
    return mesh


def build_rocket_nozzle():
    mesh = Mesh(closed=True)
    mesh.loft([circle_ring_x(-RL / 2.0, 0.17), circle_ring_x(-1.08, 0.12), circle_ring_x(-0.98, 0.13)])
    return mesh


# ---------------------------------------------------------------------------------------------
# The crewman (M axes: x chest, y foot-to-head, z right; origin at the CG; HMH 2.5, HMF 3.5)

HMH = 2.5
HMF = 3.5
XLM2 = 1.5
LIMB_SIDES = 8


def ellipse_ring_y(y, rx, rz, cx=0.0, cz=0.0, sides=LIMB_SIDES):
    """A ring in the plane y = const running from +z toward +x (y-loft winding rule)."""
    return [(cx + rx * math.sin(2.0 * math.pi * j / sides), y, cz + rz * math.cos(2.0 * math.pi * j / sides))
            for j in range(sides)]


def limb(sections):
    """A closed y-loft from (y, rx, rz) sections listed bottom to top."""
    mesh = Mesh(closed=True)
    mesh.loft([ellipse_ring_y(y, rx, rz) for y, rx, rz in sections])
    return mesh


def box(mesh, lo, hi):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    c = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    for idx, facing in (((0, 3, 2, 1), (0, 0, -1)), ((4, 5, 6, 7), (0, 0, 1)), ((0, 1, 5, 4), (0, -1, 0)),
                        ((3, 7, 6, 2), (0, 1, 0)), ((0, 4, 7, 3), (-1, 0, 0)), ((1, 2, 6, 5), (1, 0, 0))):
        mesh.quad_facing(*(c[i] for i in idx), facing)
    return mesh


def build_head():
    """A low-poly helmet: a UV sphere of radius 0.42 centred 0.53 above the neck joint, so that
    its top is HMH above the CG with the joint at y = 1.55."""
    mesh = Mesh(closed=True)
    r, cy = 0.42, 0.53
    rings = [[(0.0, cy - r, 0.0)]]
    for i in range(1, 6):
        phi = math.pi * i / 6.0
        rings.append(ellipse_ring_y(cy - r * math.cos(phi), r * math.sin(phi), r * math.sin(phi)))
    rings.append([(0.0, cy + r, 0.0)])
    mesh.loft(rings)
    return mesh


def build_torso():
    """Hips to shoulders (node-local, the node at the hip joint y = -0.5), with the neck."""
    mesh = limb([(-0.15, 0.40, 0.55), (0.45, 0.37, 0.50), (0.95, 0.38, 0.52), (1.65, 0.45, 0.68),
                 (2.0, 0.38, 0.58)])
    neck = limb([(1.95, 0.17, 0.17), (2.2, 0.16, 0.16)])
    mesh.tris += neck.tris
    return mesh


# ---------------------------------------------------------------------------------------------
# glTF 2.0 writing

FLOAT = 5126
UINT = 5125
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


class Gltf:
    def __init__(self, name, extras):
        self.doc = {
            "asset": {"version": "2.0", "generator": "tres assets/generate_models.py",
                      "extras": {"units": "ft",
                                 "axes": "tres model axes (right-handed, y up): " + extras.pop("axes"),
                                 "likeness": extras.pop("likeness")}},
            "scene": 0, "scenes": [{"name": name, "nodes": [0]}],
            "nodes": [], "meshes": [], "materials": [], "accessors": [], "bufferViews": [],
        }
        self.blob = bytearray()
        self.root_extras = extras
        self.closed_volumes = {}

    def _view(self, data, target):
        while len(self.blob) % 4:
            self.blob.append(0)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob),
                                        "byteLength": len(data), "target": target})
        self.blob += data
        return len(self.doc["bufferViews"]) - 1

    def _mesh(self, name, mesh, color, alpha=1.0, double_sided=False):
        pos, nrm = [], []
        for a, b, c in mesh.tris:
            n = cross(sub(b, a), sub(c, a))
            n = scale(n, 1.0 / norm(n))
            for p in (a, b, c):
                pos.append(p)
                nrm.append(tuple(q6(v) for v in n))
        count = len(pos)
        pdata = b"".join(struct.pack("<3f", *p) for p in pos)
        ndata = b"".join(struct.pack("<3f", *n) for n in nrm)
        idata = struct.pack(f"<{count}I", *range(count))
        lo = [min(f32(p[k]) for p in pos) for k in range(3)]
        hi = [max(f32(p[k]) for p in pos) for k in range(3)]
        acc = self.doc["accessors"]
        acc.append({"bufferView": self._view(pdata, ARRAY_BUFFER), "componentType": FLOAT,
                    "count": count, "type": "VEC3", "min": lo, "max": hi})
        acc.append({"bufferView": self._view(ndata, ARRAY_BUFFER), "componentType": FLOAT,
                    "count": count, "type": "VEC3"})
        acc.append({"bufferView": self._view(idata, ELEMENT_ARRAY_BUFFER), "componentType": UINT,
                    "count": count, "type": "SCALAR"})
        material = {"name": name, "doubleSided": double_sided,
                    "pbrMetallicRoughness": {"baseColorFactor": [color[0], color[1], color[2], alpha],
                                             "metallicFactor": 0.0, "roughnessFactor": 0.8}}
        if alpha < 1.0:
            material["alphaMode"] = "BLEND"
        self.doc["materials"].append(material)
        self.doc["meshes"].append({"name": name, "primitives": [{
            "attributes": {"POSITION": len(acc) - 3, "NORMAL": len(acc) - 2},
            "indices": len(acc) - 1, "material": len(self.doc["materials"]) - 1, "mode": 4}]})
        return len(self.doc["meshes"]) - 1

    def node(self, name, parent=None, translation=(0.0, 0.0, 0.0), mesh=None, color=(0.7, 0.7, 0.7),
             alpha=1.0, double_sided=False, extras=None):
        """Adds a node (child of `parent`, an index) with an optional mesh in node-local axes."""
        node = {"name": name}
        if any(translation):
            node["translation"] = [q6(v) for v in translation]
        if mesh is not None:
            if mesh.closed:
                self.closed_volumes[name] = mesh.check_closed(name)
            node["mesh"] = self._mesh(name, mesh, color, alpha, double_sided)
        if extras:
            node["extras"] = extras
        self.doc["nodes"].append(node)
        index = len(self.doc["nodes"]) - 1
        if parent is not None:
            self.doc["nodes"][parent].setdefault("children", []).append(index)
        elif index == 0 and self.root_extras:
            node["extras"] = self.root_extras
        return index

    def write(self, path):
        self.doc["buffers"] = [{"byteLength": len(self.blob),
                                "uri": "data:application/octet-stream;base64," +
                                       base64.b64encode(bytes(self.blob)).decode("ascii")}]
        text = json.dumps(self.doc, sort_keys=True, indent=1, separators=(",", ": "), allow_nan=False)
        path.write_text(text + "\n", encoding="ascii", newline="\n")


AIRCRAFT_GREY = (0.42, 0.45, 0.48)
WING_GREY = (0.50, 0.53, 0.56)


def write_aircraft(out):
    g = Gltf("aircraft", {"axes": "aircraft axes A: x forward, y up, z out the right wing, origin at "
                                  "the seated crewman's CG",
                          "likeness": "low-poly likeness of an A-1H/J-like attack aircraft; every "
                                      "position an estimate matched to the published overall "
                                      "dimensions (docs/aircraft.md), not a survey",
                          "length_ft": 38.85, "span_ft": 50.0})
    root = g.node("aircraft")
    fuselage = build_fuselage()
    g.node("fuselage", root, mesh=fuselage, color=AIRCRAFT_GREY)
    wing = right_half("wing", wing_rings(), fuselage)
    tailplane = right_half("tailplane", tailplane_rings(), fuselage)
    g.node("wing_left", root, mesh=mirrored(wing), color=WING_GREY)
    g.node("wing_right", root, mesh=wing, color=WING_GREY)
    g.node("tailplane_left", root, mesh=mirrored(tailplane), color=WING_GREY)
    g.node("tailplane_right", root, mesh=tailplane, color=WING_GREY)
    g.node("fin", root, mesh=build_fin(), color=AIRCRAFT_GREY)
    prop = g.node("propeller", root, translation=(PROPELLER_X, THRUST_LINE_Y, 0.0),
                  mesh=build_propeller_disc(), color=(0.12, 0.12, 0.12), alpha=0.35, double_sided=True,
                  extras={"judged_as": "propeller disc", "radius_ft": PROPELLER_RADIUS})
    g.node("propeller_blades", prop, mesh=build_blades(), color=(0.08, 0.08, 0.08))
    g.node("canopy", root, mesh=build_canopy(), color=(0.55, 0.70, 0.80), alpha=0.35, double_sided=True,
           extras={"judged": False})
    g.write(out / "aircraft.gltf")


def write_rocket(out):
    g = Gltf("rocket", {"axes": "rocket axes R: x along the axis toward the nose, origin at the CG",
                        "likeness": "a cylinder with a nose cone and a nozzle, RL long",
                        "RL_ft": RL, "XLR_ft": XLR})
    root = g.node("rocket")
    g.node("body", root, mesh=build_rocket_body(), color=(0.75, 0.20, 0.15))
    g.node("nose", root, translation=(0.68, 0.0, 0.0), mesh=build_rocket_nose(), color=(0.85, 0.85, 0.82))
    g.node("nozzle", root, mesh=build_rocket_nozzle(), color=(0.20, 0.20, 0.22))
    g.node("tie_point", root, translation=(-XLR, 0.0, 0.0), extras={"XLR_ft": XLR})
    g.write(out / "rocket.gltf")


SUIT = (0.30, 0.36, 0.22)
HELMET = (0.85, 0.85, 0.80)
DARK = (0.06, 0.06, 0.07)


def write_crewman(out):
    g = Gltf("crewman", {"axes": "crewman axes M: x chest-forward, y foot-to-head, z to his right, "
                                 "origin at his CG",
                         "likeness": "a jointed low-poly figure, HMH above and HMF below the CG",
                         "HMH_ft": HMH, "HMF_ft": HMF, "XLM2_ft": XLM2})
    root = g.node("crewman")
    torso = g.node("torso", root, translation=(0.0, -0.5, 0.0), mesh=build_torso(), color=SUIT)
    head = g.node("head", torso, translation=(0.0, 2.05, 0.0), mesh=build_head(), color=HELMET)
    g.node("visor", head, mesh=box(Mesh(closed=True), (0.30, 0.40, -0.26), (0.43, 0.64, 0.26)), color=DARK)
    for side, sz in (("left", -1.0), ("right", 1.0)):
        upper = g.node(f"upper_arm_{side}", torso, translation=(0.0, 1.9, 0.78 * sz),
                       mesh=limb([(-0.95, 0.15, 0.15), (-0.05, 0.18, 0.18)]), color=SUIT)
        fore = g.node(f"forearm_{side}", upper, translation=(0.0, -0.95, 0.0),
                      mesh=limb([(-0.85, 0.12, 0.12), (0.05, 0.15, 0.15)]), color=SUIT)
        g.node(f"hand_{side}", fore, translation=(0.0, -0.85, 0.0),
               mesh=box(Mesh(closed=True), (-0.1, -0.32, -0.06), (0.12, 0.02, 0.06)), color=DARK)
        thigh = g.node(f"thigh_{side}", torso, translation=(0.0, 0.0, 0.3 * sz),
                       mesh=limb([(-1.4, 0.19, 0.19), (0.0, 0.26, 0.26)]), color=SUIT)
        shin = g.node(f"shin_{side}", thigh, translation=(0.0, -1.35, 0.0),
                      mesh=limb([(-1.4, 0.14, 0.14), (0.05, 0.19, 0.19)]), color=SUIT)
        g.node(f"foot_{side}", shin, translation=(0.0, -1.4, 0.0),
               mesh=box(Mesh(closed=True), (-0.2, -0.25, -0.16), (0.75, 0.05, 0.16)), color=DARK)
    g.node("harness", root, translation=(0.0, XLM2, 0.0), extras={"XLM2_ft": XLM2})
    g.write(out / "crewman.gltf")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent / "models",
                        help="folder for aircraft.gltf, rocket.gltf, crewman.gltf")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    write_aircraft(args.out)
    write_rocket(args.out)
    write_crewman(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
