#!/usr/bin/env python3
"""Write cube-sphere.obj: the closed all-quad surface of a sphere made of the six N x N grids of a
cube, projected onto the sphere equiangularly (each grid line of a cube face is a great circle at
equal angles), for `ila hex` (no sweep applies: the general 3-D front closes it with a mapped
core). Radius R, centre at the origin, quads counter-clockwise seen from outside (outward).
SHAPE deforms the sphere smoothly (same quad topology): sphere (default), ellipsoid (semi-axes
R, R, 0.3 R), rounded-box (|c|^0.3 per coordinate: flat faces, rounded edges), peanut (2 R long
with a waist of half the radius).
Usage: /usr/bin/python3 examples/make_cube_sphere.py [N] [OUT] [R] [SHAPE]"""
import math
import sys

N = int(sys.argv[1]) if len(sys.argv) > 1 else 4
OUT = sys.argv[2] if len(sys.argv) > 2 else "cube-sphere.obj"
R = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
SHAPE = sys.argv[4] if len(sys.argv) > 4 else "sphere"
SHAPES = {
    "sphere": lambda x, y, z: (x, y, z),
    "ellipsoid": lambda x, y, z: (x, y, 0.3 * z),
    "rounded-box": lambda x, y, z: tuple(math.copysign(abs(c) ** 0.3, c) for c in (x, y, z)),
    "peanut": lambda x, y, z: (2 * x, y * (1 - 0.5 * math.exp(-x * x / 0.1)),
                               z * (1 - 0.5 * math.exp(-x * x / 0.1))),
}
if N < 1 or SHAPE not in SHAPES:
    sys.exit("make_cube_sphere.py: N must be >= 1, SHAPE one of " + ", ".join(SHAPES))

index, nodes, quads = {}, [], []


def node(c):
    """Node of integer cube-lattice point c (coordinates in 0..N), projected onto the sphere."""
    if c not in index:
        # Equiangular: lattice coordinate t in [0, N] -> tan of an angle in [-45, 45] degrees.
        p = [math.tan(math.pi / 4 * (2.0 * t / N - 1)) for t in c]
        r = math.sqrt(sum(x * x for x in p))
        index[c] = len(nodes)
        nodes.append(tuple(R * x for x in SHAPES[SHAPE](*(x / r for x in p))))
    return index[c]


for axis in range(3):
    u, v = (axis + 1) % 3, (axis + 2) % 3  # (u, v, axis) is right-handed
    for side in (0, N):
        for a in range(N):
            for b in range(N):
                def p(da, db):
                    c = [0, 0, 0]
                    c[axis], c[u], c[v] = side, a + da, b + db
                    return node(tuple(c))
                q = [p(0, 0), p(1, 0), p(1, 1), p(0, 1)]  # counter-clockwise around +axis
                if side == 0:
                    q.reverse()
                quads.append(q)

with open(OUT, "w") as f:
    f.write("# cube-sphere, 6 x %d x %d quads, radius %g (examples/make_cube_sphere.py)\n" % (N, N, R))
    for x in nodes:
        f.write("v %.17g %.17g %.17g\n" % x)
    for q in quads:
        f.write("f %d %d %d %d\n" % tuple(i + 1 for i in q))
