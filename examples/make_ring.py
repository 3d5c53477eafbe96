#!/usr/bin/env python3
"""Write perturbed-ring.obj: the closed quad surface of a ring solid that is NOT a solid of
revolution, for `ila hex` (rotational sweep). N slices x M-edge meridians: the ring's centre line
is an ellipse (semi-axes 6 and 4.5) that rises and falls (z = 0.6 sin 2t); the tube's
cross-section is an ellipse (radii 1.2 r(t) and 1.6 r(t), r(t) = 1 + 0.25 sin 3t) that twists by
0.5 sin t along the ring and leans with the centre line's normal; a deterministic jitter of 2 %
of the tube radius moves every node. Quads face outwards. Every slice between neighbouring
meridians is a ring of M quads (a periodic N x M grid).
Usage: /usr/bin/python3 examples/make_ring.py [N] [M] [OUT]"""
import math
import sys

N = int(sys.argv[1]) if len(sys.argv) > 1 else 36
M = int(sys.argv[2]) if len(sys.argv) > 2 else 20
OUT = sys.argv[3] if len(sys.argv) > 3 else "perturbed-ring.obj"


def jitter(i, j, axis):
    """Deterministic pseudo-random number in [-1, 1] (no RNG state, same on every platform)."""
    x = math.sin(12.9898 * i + 78.233 * j + 37.719 * axis) * 43758.5453
    return 2 * (x - math.floor(x)) - 1


nodes = []
for i in range(N):
    t = 2 * math.pi * i / N
    c = (6 * math.cos(t), 4.5 * math.sin(t), 0.6 * math.sin(2 * t))  # centre line
    d = (-6 * math.sin(t), 4.5 * math.cos(t), 1.2 * math.cos(2 * t))  # its tangent
    # In-plane normal (outwards from the ring's axis) and the binormal.
    h = math.hypot(d[0], d[1])
    nrm = (d[1] / h, -d[0] / h, 0.0)
    tl = math.sqrt(sum(x * x for x in d))
    tan = tuple(x / tl for x in d)
    bi = (tan[1] * nrm[2] - tan[2] * nrm[1], tan[2] * nrm[0] - tan[0] * nrm[2],
          tan[0] * nrm[1] - tan[1] * nrm[0])
    r = 1 + 0.25 * math.sin(3 * t)
    for j in range(M):
        ph = 2 * math.pi * j / M + 0.5 * math.sin(t)
        a, b = 1.2 * r * math.cos(ph), 1.6 * r * math.sin(ph)
        p = [c[k] + a * nrm[k] + b * bi[k] for k in range(3)]
        nodes.append(tuple(p[k] + 0.02 * 1.2 * jitter(i, j, k) for k in range(3)))

with open(OUT, "w") as f:
    f.write(f"# perturbed ring: {N} slices x {M}-edge meridians (examples/make_ring.py)\n")
    for p in nodes:
        f.write("v %.12g %.12g %.12g\n" % p)
    for i in range(N):
        for j in range(M):
            a = lambda i, j: (i % N) * M + (j % M) + 1
            f.write(f"f {a(i, j)} {a(i, j + 1)} {a(i + 1, j + 1)} {a(i + 1, j)}\n")
