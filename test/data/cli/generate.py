#!/usr/bin/env python3
"""Regenerates the meshes of test/data/cli (deterministic; run from this directory).

wavy.{off,obj,ply,stl}  the same open 7x7-vertex height field in four formats;
                        generic coordinates and pseudo-random diagonals, so the
                        input is not Delaunay and no four vertices are cocircular
blob.off                a closed genus-0 surface (subdivided octahedron with
                        radial noise), generic coordinates
quads.obj               a non-planar 4x3 quad grid (triangulated on reading)
collinear_face.off      a flat disk with one exactly degenerate (collinear) face
isolated_vertex.off     a tetrahedron whose file vertex 2 is used by no face
"""
import math

seed = 12345
def rnd():
    global seed
    seed = (seed * 1103515245 + 12345) % (1 << 31)
    return seed / float(1 << 31)

def fmt(x):
    return "%.6f" % x

# --- wavy height field
n = 7
V = []
for j in range(n):
    for i in range(n):
        x = i / (n - 1) + (0.04 * (rnd() - 0.5) if 0 < i < n - 1 else 0)
        y = j / (n - 1) + (0.04 * (rnd() - 0.5) if 0 < j < n - 1 else 0)
        z = 0.25 * math.sin(3 * x) * math.cos(2 * y) + 0.02 * rnd()
        V.append((x, y, z))
F = []
for j in range(n - 1):
    for i in range(n - 1):
        a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i
        if rnd() < 0.5:
            F += [(a, b, c), (a, c, d)]
        else:
            F += [(a, b, d), (b, c, d)]

def write_off(name, V, F, comment=None):
    with open(name, "w") as f:
        f.write("OFF\n")
        if comment:
            f.write("# %s\n" % comment)
        f.write("%d %d 0\n" % (len(V), len(F)))
        for p in V:
            f.write(" ".join(fmt(c) for c in p) + "\n")
        for t in F:
            f.write("%d %s\n" % (len(t), " ".join(str(i) for i in t)))

write_off("wavy.off", V, F, "wavy height field, see generate.py")
with open("wavy.obj", "w") as f:
    f.write("# wavy height field, see generate.py\n")
    for p in V:
        f.write("v " + " ".join(fmt(c) for c in p) + "\n")
    for t in F:
        f.write("f " + " ".join(str(i + 1) for i in t) + "\n")
with open("wavy.ply", "w") as f:
    f.write("ply\nformat ascii 1.0\ncomment wavy height field, see generate.py\n")
    f.write("element vertex %d\nproperty double x\nproperty double y\nproperty double z\n" % len(V))
    f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(F))
    for p in V:
        f.write(" ".join(fmt(c) for c in p) + "\n")
    for t in F:
        f.write("3 %d %d %d\n" % t)
with open("wavy.stl", "w") as f:
    f.write("solid wavy\n")
    for t in F:
        f.write("  facet normal 0 0 1\n    outer loop\n")
        for i in t:
            f.write("      vertex " + " ".join(fmt(c) for c in V[i]) + "\n")
        f.write("    endloop\n  endfacet\n")
    f.write("endsolid wavy\n")

# --- blob: octahedron subdivided twice, projected to a noisy sphere
P = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
T = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
for _ in range(2):
    mid = {}
    def m(a, b):
        k = (min(a, b), max(a, b))
        if k not in mid:
            pa, pb = P[a], P[b]
            P.append(tuple((pa[c] + pb[c]) / 2 for c in range(3)))
            mid[k] = len(P) - 1
        return mid[k]
    T2 = []
    for a, b, c in T:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        T2 += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    T = T2
Q = []
for p in P:
    r = math.sqrt(sum(c * c for c in p))
    s = (1 + 0.6 * (rnd() - 0.5)) / r
    Q.append(tuple(c * s * (1.0, 0.8, 0.6)[k] for k, c in enumerate(p)))
write_off("blob.off", Q, T, "noisy subdivided octahedron, see generate.py")

# --- quads: 4x3 quads, non-planar
nx, ny = 5, 4
Vq = [(i + 0.1 * rnd(), j + 0.1 * rnd(), 0.3 * math.sin(i + 2 * j)) for j in range(ny) for i in range(nx)]
with open("quads.obj", "w") as f:
    f.write("# non-planar quad grid, see generate.py\n")
    for p in Vq:
        f.write("v " + " ".join(fmt(c) for c in p) + "\n")
    for j in range(ny - 1):
        for i in range(nx - 1):
            a = j * nx + i + 1
            f.write("f %d %d %d %d\n" % (a, a + 1, a + nx + 1, a + nx))

# --- a flat square with an exactly degenerate face (A, B, M), M the midpoint of
# the interior edge AB: A = 0, M = 1, B = 2, C = 3, D = 4
write_off("collinear_face.off",
          [(0, 0, 0), (1, 0, 0), (2, 0, 0), (1, 1, 0), (1, -1, 0)],
          [(0, 1, 3), (1, 2, 3), (0, 2, 1), (2, 0, 4)],
          "face 2 is exactly degenerate (collinear corners); needs --mollify")

# --- a tetrahedron with an isolated file vertex
write_off("isolated_vertex.off",
          [(0, 0, 0), (1.1, 0.1, 0), (5, 5, 5), (0.2, 0.9, 0.1), (0.3, 0.2, 1.2)],
          [(0, 3, 1), (0, 1, 4), (0, 4, 3), (1, 3, 4)],
          "file vertex 2 is used by no face")
