#!/usr/bin/env python3
# Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Generates examples/data/cad_needles.off, the bundled "bad" mesh of the demo.

A mechanical-part-like closed surface (genus 2), tessellated the way CAD
exporters do it, face by face with as few vertices as possible:

  * a plate 180 x 60 x 15 with two round through-holes (radius 10);
  * an elliptic boss (semi-axes 20 x 9, height 40) standing on the plate.

Each planar face is triangulated by fans from its few corner vertices, so the
finely sampled circles give long needles; the cap of the boss is a fan from a
single vertex of its ellipse, which gives needles and obtuse slivers (angles
near 180 degrees); the hole walls join a fine top circle (48 points) to a
coarse bottom circle (12 points), another source of needles. No face is
degenerate (every triangle has a clearly positive area): the mesh needs no
mollification.

Run once; the output is committed. Usage: make_cad_needles.py [OUT.off]
"""

import math
import os
import sys

PLATE_X, PLATE_Y, PLATE_Z = 180.0, 60.0, 15.0
HOLE_R, HOLE_TOP_N, HOLE_BOTTOM_N = 10.0, 48, 12
BOSS_A, BOSS_B, BOSS_H, BOSS_N = 20.0, 9.0, 40.0, 64
SQUARE = 60.0  # the plate is three 60 x 60 squares: hole, boss, hole

points = []
index_of = {}
triangles = []


def vertex(p):
    """Index of point p (a tuple), created on first use."""
    key = tuple(round(c, 12) for c in p)
    if key not in index_of:
        index_of[key] = len(points)
        points.append(key)
    return index_of[key]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def triangle(i, j, k, outward):
    """Adds triangle (i, j, k), oriented so that its normal points along `outward`."""
    n = cross(sub(points[j], points[i]), sub(points[k], points[i]))
    area2 = math.sqrt(dot(n, n))
    if area2 < 1e-6:
        raise SystemExit(f"degenerate triangle {i} {j} {k}")
    d = dot(n, outward) / area2
    if abs(d) < 1e-9:
        raise SystemExit(f"triangle {i} {j} {k} is perpendicular to its expected normal")
    triangles.append((i, j, k) if d > 0 else (i, k, j))


def loop_points(cx, cy, z, n, a, b):
    """n points on the ellipse of semi-axes a (x) and b (y) around (cx, cy), at height z,
    counterclockwise seen from +z, the first one at angle 0."""
    return [vertex((cx + a * math.cos(2 * math.pi * i / n), cy + b * math.sin(2 * math.pi * i / n), z))
            for i in range(n)]


def polar(p, cx, cy):
    return math.atan2(p[1] - cy, p[0] - cx) % (2 * math.pi)


def annulus(x0, z, loop, up):
    """Triangulates the square [x0, x0+60] x [0, 60] at height z minus the convex loop
    (centred in the square), CAD-style: every loop edge is fanned to the square corner
    of its quadrant, and one triangle per square side joins two consecutive corners
    to the loop vertex facing the side's middle."""
    cx, cy = x0 + SQUARE / 2, SQUARE / 2
    corners = [vertex((x0 + SQUARE, SQUARE, z)), vertex((x0, SQUARE, z)),  # quadrants 0, 1
               vertex((x0, 0.0, z)), vertex((x0 + SQUARE, 0.0, z))]        # quadrants 2, 3
    n = len(loop)
    normal = (0.0, 0.0, 1.0 if up else -1.0)
    for j in range(n):
        a, b = loop[j], loop[(j + 1) % n]
        mid = ((points[a][0] + points[b][0]) / 2, (points[a][1] + points[b][1]) / 2)
        quadrant = int(polar(mid, cx, cy) // (math.pi / 2)) % 4
        triangle(a, b, corners[quadrant], normal)
    for q in range(4):
        # The loop vertex at the angle of the side between corners q and q+1.
        angle = (q + 1) * math.pi / 2 % (2 * math.pi)
        k = min(range(n), key=lambda i: abs((polar(points[loop[i]], cx, cy) - angle + math.pi)
                                            % (2 * math.pi) - math.pi))
        triangle(corners[q], corners[(q + 1) % 4], loop[k], normal)


def plain_square(x0, z, up):
    c = [vertex((x0, 0.0, z)), vertex((x0 + SQUARE, 0.0, z)), vertex((x0 + SQUARE, SQUARE, z)),
         vertex((x0, SQUARE, z))]
    normal = (0.0, 0.0, 1.0 if up else -1.0)
    triangle(c[0], c[1], c[2], normal)
    triangle(c[0], c[2], c[3], normal)


def rectangle(p0, p1, p2, p3, outward):
    """A planar quad p0 p1 p2 p3 (in order) as two triangles."""
    a, b, c, d = (vertex(p) for p in (p0, p1, p2, p3))
    triangle(a, b, c, outward)
    triangle(a, c, d, outward)


def hole_wall(cx, cy, top, bottom):
    """The wall of a through-hole between the fine top loop and the coarse bottom loop:
    each bottom vertex is fanned to the top vertices around it."""
    ratio = len(top) // len(bottom)
    nb = len(bottom)
    for i in range(nb):
        for s in range(-ratio // 2, ratio // 2):
            a, b = top[(ratio * i + s) % len(top)], top[(ratio * i + s + 1) % len(top)]
            mid = points[a]
            triangle(bottom[i], a, b, (cx - mid[0], cy - mid[1], 0.0))  # into the hole
        t = top[(ratio * i + ratio // 2) % len(top)]
        p = points[t]
        triangle(bottom[i], bottom[(i + 1) % nb], t, (cx - p[0], cy - p[1], 0.0))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                              "cad_needles.off")
    holes = [SQUARE / 2, 2 * SQUARE + SQUARE / 2]
    boss_x = SQUARE + SQUARE / 2
    cy = SQUARE / 2
    # Top face of the plate (z = 15): two holes and the foot of the boss.
    hole_top = {x: loop_points(x, cy, PLATE_Z, HOLE_TOP_N, HOLE_R, HOLE_R) for x in holes}
    boss_foot = loop_points(boss_x, cy, PLATE_Z, BOSS_N, BOSS_A, BOSS_B)
    annulus(0.0, PLATE_Z, hole_top[holes[0]], True)
    annulus(SQUARE, PLATE_Z, boss_foot, True)
    annulus(2 * SQUARE, PLATE_Z, hole_top[holes[1]], True)
    # Bottom face (z = 0): coarser hole circles; no loop under the boss.
    hole_bottom = {x: loop_points(x, cy, 0.0, HOLE_BOTTOM_N, HOLE_R, HOLE_R) for x in holes}
    annulus(0.0, 0.0, hole_bottom[holes[0]], False)
    plain_square(SQUARE, 0.0, False)
    annulus(2 * SQUARE, 0.0, hole_bottom[holes[1]], False)
    # Side walls: front and back split at the square boundaries, two ends.
    for k in range(3):
        x0, x1 = k * SQUARE, (k + 1) * SQUARE
        rectangle((x0, 0, 0), (x1, 0, 0), (x1, 0, PLATE_Z), (x0, 0, PLATE_Z), (0, -1, 0))
        rectangle((x0, PLATE_Y, 0), (x1, PLATE_Y, 0), (x1, PLATE_Y, PLATE_Z), (x0, PLATE_Y, PLATE_Z), (0, 1, 0))
    rectangle((0, 0, 0), (0, PLATE_Y, 0), (0, PLATE_Y, PLATE_Z), (0, 0, PLATE_Z), (-1, 0, 0))
    rectangle((PLATE_X, 0, 0), (PLATE_X, PLATE_Y, 0), (PLATE_X, PLATE_Y, PLATE_Z), (PLATE_X, 0, PLATE_Z), (1, 0, 0))
    # Hole walls.
    for x in holes:
        hole_wall(x, cy, hole_top[x], hole_bottom[x])
    # The boss: vertical wall (one rectangle per ellipse segment, split by a diagonal)
    # and a cap fanned from the vertex at the end of the major axis.
    top_z = PLATE_Z + BOSS_H
    boss_top = loop_points(boss_x, cy, top_z, BOSS_N, BOSS_A, BOSS_B)
    for i in range(BOSS_N):
        a, b = boss_foot[i], boss_foot[(i + 1) % BOSS_N]
        c, d = boss_top[(i + 1) % BOSS_N], boss_top[i]
        pa = points[a]
        outward = (pa[0] - boss_x, pa[1] - cy, 0.0)
        triangle(a, b, c, outward)
        triangle(a, c, d, outward)
    for i in range(1, BOSS_N - 1):
        triangle(boss_top[0], boss_top[i], boss_top[i + 1], (0.0, 0.0, 1.0))

    # Sanity: closed, every edge in exactly two triangles with opposite orientations.
    directed = {}
    for t in triangles:
        for k in range(3):
            e = (t[k], t[(k + 1) % 3])
            if e in directed:
                raise SystemExit(f"edge {e} used twice in the same direction")
            directed[e] = True
    for (a, b) in directed:
        if (b, a) not in directed:
            raise SystemExit(f"boundary edge {a} {b}: the surface is not closed")
    chi = len(points) - len(directed) // 2 + len(triangles)

    with open(out, "w") as f:
        f.write("OFF\n")
        f.write("# cad_needles.off: a CAD-like tessellation with needles and obtuse slivers\n")
        f.write("# (plate with two through-holes and an elliptic boss; closed, genus 2).\n")
        f.write("# Generated by examples/data/make_cad_needles.py.\n")
        f.write(f"{len(points)} {len(triangles)} 0\n")
        for p in points:
            f.write(" ".join(repr(float(c)) for c in p) + "\n")
        for t in triangles:
            f.write(f"3 {t[0]} {t[1]} {t[2]}\n")
    print(f"{out}: {len(points)} vertices, {len(triangles)} triangles, Euler characteristic {chi}")


if __name__ == "__main__":
    main()
