#!/usr/bin/python3
"""Render a clipped view of a hex mesh to PNG (pictures of the `ila hex` examples).

    /usr/bin/python3 scripts/render_hex.py MESH.vtu -o out.png [--normal x,y,z] [--offset 0]
        [--view AZIMUTH,ELEVATION] [--up x,y,z] [--title TEXT] [--size W,H] [--dpi 110]

The hexes whose centroid lies on the negative side of the clipping plane (normal `--normal`,
through the bounding-box centre shifted by `--offset` times the half-extent along the normal)
are kept and drawn as the boundary faces of the kept set: the faces on the outer surface in
light blue-grey, the faces cut open by the plane in light orange, both with Lambert shading and
thin edges, back faces culled, painter's order. Depends only on numpy, matplotlib and meshio
(Debian packages for /usr/bin/python3). The PNG is written as a palette image to keep it small.
"""
import argparse
import io
import sys

import numpy as np

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
except ImportError:  # the CLI test skips on exit code 77
    sys.stderr.write("render_hex: matplotlib is not available\n")
    sys.exit(77)
import meshio

# Faces of a VTK hexahedron with outward normals (right-hand rule).
HEX_FACES = np.array(
    [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
)


def read_hexes(path):
    """Points (n x 3) and hexes (m x 8, VTK order) of a mesh file."""
    m = meshio.read(path)
    hexes = [c.data for c in m.cells if c.type == "hexahedron"]
    if not hexes:
        raise SystemExit(f"render_hex: {path}: no hexahedra")
    pts = np.asarray(m.points, dtype=float)
    if pts.shape[1] == 2:
        pts = np.hstack([pts, np.zeros((len(pts), 1))])
    return pts, np.vstack(hexes).astype(np.int64)


def vector(text):
    """Parse 'x,y,z' into a float array."""
    return np.array([float(t) for t in text.split(",")])


def clipped_faces(pts, hexes, normal, offset):
    """Boundary faces (k x 4 node ids, outward) of the hexes kept by the clip, and per face
    whether it was cut open by the plane (not on the mesh's own boundary)."""
    n = normal / np.linalg.norm(normal)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = 0.5 * (lo + hi)
    half = 0.5 * np.abs(hi - lo) @ np.abs(n)
    d = centre @ n + offset * half
    cent = pts[hexes].mean(axis=1)
    keep = cent @ n <= d + 1e-12 * (1 + abs(d))

    def boundary(hx):
        faces = hx[:, HEX_FACES].reshape(-1, 4)
        key = np.sort(faces, axis=1)
        _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
        once = cnt[inv.ravel()] == 1
        return faces[once], key[once]

    all_faces, all_keys = boundary(hexes)
    faces, keys = boundary(hexes[keep])
    outer = {tuple(k) for k in all_keys}
    cut = np.array([tuple(k) not in outer for k in keys], dtype=bool)
    return faces, cut


def camera(azimuth, elevation, up):
    """Orthonormal view basis (right, up, towards the viewer) for angles in degrees about the
    model's vertical `up` (azimuth 0 looks from the first horizontal axis: x for up = z, z for
    up = y, y for up = x)."""
    up = up / np.linalg.norm(up)
    axes = np.eye(3)
    h1 = axes[(int(np.argmax(np.abs(up))) + 1) % 3]
    h1 = h1 - (h1 @ up) * up
    h1 /= np.linalg.norm(h1)
    h2 = np.cross(up, h1)
    a, e = np.radians(azimuth), np.radians(elevation)
    eye = np.cos(e) * (np.cos(a) * h1 + np.sin(a) * h2) + np.sin(e) * up
    right = np.cross(up, eye)
    if np.linalg.norm(right) < 1e-9:
        right = h2
    right /= np.linalg.norm(right)
    return right, np.cross(eye, right), eye


def render(pts, faces, cut, view, up, title, size, dpi):
    """Figure with the faces drawn in painter's order, back faces culled."""
    right, up, eye = camera(view[0], view[1], up)
    p = pts[faces]  # k x 4 x 3
    nrm = np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 1])
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1), 1e-300)[:, None]
    front = nrm @ eye > 1e-9
    p, nrm, cut = p[front], nrm[front], cut[front]
    depth = p.mean(axis=1) @ eye
    order = np.argsort(depth, kind="stable")
    p, nrm, cut = p[order], nrm[order], cut[order]
    light = eye + 0.6 * up + 0.3 * right
    light /= np.linalg.norm(light)
    shade = 0.55 + 0.45 * np.clip(nrm @ light, 0, 1)
    base = np.where(cut[:, None], [[1.0, 0.78, 0.55]], [[0.72, 0.80, 0.90]])
    colours = np.clip(base * shade[:, None], 0, 1)
    xy = np.stack([p @ right, p @ up], axis=-1)
    fig = plt.figure(figsize=size, dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 0.93 if title else 1])
    ax.add_collection(
        PolyCollection(xy, facecolors=colours, edgecolors=(0.15, 0.15, 0.2), linewidths=0.25)
    )
    lo, hi = xy.reshape(-1, 2).min(axis=0), xy.reshape(-1, 2).max(axis=0)
    pad = 0.03 * (hi - lo).max()
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        fig.text(0.5, 0.965, title, ha="center", va="center", fontsize=9)
    return fig


def save_png(fig, path, dpi):
    """Write the figure as an optimised palette PNG (small files for the README)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    try:
        from PIL import Image

        buf.seek(0)
        img = Image.open(buf).convert("RGB").quantize(colors=128, method=Image.Quantize.MEDIANCUT)
        img.save(path, optimize=True)
    except ImportError:
        with open(path, "wb") as f:
            f.write(buf.getvalue())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh", help="hex mesh (.vtu, .msh, .vtk)")
    ap.add_argument("-o", "--output", required=True, help="PNG file")
    ap.add_argument("--normal", default="0,-1,0", help="clipping plane normal (default 0,-1,0)")
    ap.add_argument("--offset", type=float, default=0.0,
                    help="plane shift along the normal in half-extents (default 0: the centre)")
    ap.add_argument("--view", default="-60,25", help="azimuth,elevation in degrees")
    ap.add_argument("--up", default="0,0,1", help="the model's vertical (default 0,0,1)")
    ap.add_argument("--title", default="", help="caption above the picture")
    ap.add_argument("--size", default="5,3.6", help="figure size in inches (default 5,3.6)")
    ap.add_argument("--dpi", type=int, default=110, help="resolution (default 110)")
    a = ap.parse_args()
    pts, hexes = read_hexes(a.mesh)
    faces, cut = clipped_faces(pts, hexes, vector(a.normal), a.offset)
    if len(faces) == 0:
        raise SystemExit("render_hex: the clipping plane keeps no hex")
    fig = render(pts, faces, cut, tuple(vector(a.view)), vector(a.up), a.title,
                 tuple(vector(a.size)), a.dpi)
    save_png(fig, a.output, a.dpi)
    print(f"render_hex: {len(hexes)} hexes, {len(faces)} faces drawn -> {a.output}")


if __name__ == "__main__":
    main()
