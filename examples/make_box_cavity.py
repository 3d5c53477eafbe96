#!/usr/bin/env python3
"""Write box-cavity.obj: the closed quad surface of a box with a box-shaped cavity, for `ila hex`
(two-shell sweep). Outer box [0, 6]^3, cavity [2, 4.5] x [1.5, 4] x [2, 4] (off centre), both
shells a structured N x N grid on each of their six faces (same topology). Outer quads face
outwards, cavity quads face into the cavity (away from the solid). Tags: g tag_1 outer,
g tag_2 cavity. Usage: /usr/bin/python3 examples/make_box_cavity.py [N] [OUT]"""
import sys

N = int(sys.argv[1]) if len(sys.argv) > 1 else 6
OUT = sys.argv[2] if len(sys.argv) > 2 else "box-cavity.obj"


def shell(lo, hi, n, inward, nodes, quads):
    index = {}

    def node(i, j, k):
        key = (i, j, k)
        if key not in index:
            index[key] = len(nodes)
            nodes.append(tuple(lo[a] + (hi[a] - lo[a]) * key[a] / n for a in range(3)))
        return index[key]

    out = []
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3  # (u, v, axis) is right-handed
        for side in (0, n):
            for a in range(n):
                for b in range(n):
                    def p(da, db):
                        c = [0, 0, 0]
                        c[axis], c[u], c[v] = side, a + da, b + db
                        return node(*c)
                    q = [p(0, 0), p(1, 0), p(1, 1), p(0, 1)]  # counter-clockwise around +axis
                    if (side == 0) != inward:
                        q.reverse()
                    out.append(q)
    quads.extend(out)
    return len(out)


nodes, quads = [], []
n_outer = shell((0, 0, 0), (6, 6, 6), N, False, nodes, quads)
shell((2, 1.5, 2), (4.5, 4, 4), N, True, nodes, quads)
with open(OUT, "w") as f:
    f.write("# box with a box cavity, %d x %d quads per face (examples/make_box_cavity.py)\n" % (N, N))
    for x in nodes:
        f.write("v %.17g %.17g %.17g\n" % x)
    for i, q in enumerate(quads):
        if i == 0:
            f.write("g tag_1\n")
        if i == n_outer:
            f.write("g tag_2\n")
        f.write("f %s\n" % " ".join(str(k + 1) for k in q))
