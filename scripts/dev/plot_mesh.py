#!/usr/bin/env python3
"""Plot a planar quad mesh file to PNG (debugging aid): plot_mesh.py MESH OUT.png"""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import meshio
from matplotlib.collections import PolyCollection

m = meshio.read(sys.argv[1])
q = [c.data for c in m.cells if c.type == "quad"][0]
fig, ax = plt.subplots(figsize=(9, 9))
ax.add_collection(PolyCollection(m.points[q][:, :, :2], facecolor="#cde", edgecolor="k", lw=0.4))
ax.autoscale(); ax.set_aspect("equal")
fig.savefig(sys.argv[2], dpi=90)
