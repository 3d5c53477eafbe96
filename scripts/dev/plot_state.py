#!/usr/bin/env python3
"""Render a mesher state dump (JSON: nodes, quads, front loops) to PNG, for debugging."""
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection

d = json.load(open(sys.argv[1]))
P = d["nodes"]
fig, ax = plt.subplots(figsize=(10, 10))
polys = [[P[i][:2] for i in q] for q in d["quads"]]
ax.add_collection(PolyCollection(polys, facecolor="#cde", edgecolor="k", linewidth=0.3))
for loop in d.get("front", []):
    xs = [p[0] for p in loop] + [loop[0][0]]
    ys = [p[1] for p in loop] + [loop[0][1]]
    ax.plot(xs, ys, "r-", linewidth=1)
    ax.plot(xs[:1], ys[:1], "go")
if len(sys.argv) > 3:
    x0, x1, y0, y1 = map(float, sys.argv[3].split(","))
    ax.set_xlim(x0, x1); ax.set_ylim(y0, y1)
else:
    ax.autoscale()
ax.set_aspect("equal")
fig.savefig(sys.argv[2], dpi=100)
