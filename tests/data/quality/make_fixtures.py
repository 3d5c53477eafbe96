#!/usr/bin/python3
"""Regenerate the quality fixtures: gmsh meshes of the .geo files here, and broken variants made
from them by editing the ASCII msh 4.1 text (no meshio round trip: same structure as gmsh writes).

  cd tests/data/quality && ./make_fixtures.py      # needs the gmsh CLI
"""
import subprocess


def gmsh(geo, dim, out):
    subprocess.run(["gmsh", f"-{dim}", geo, "-o", out, "-format", "msh41"], check=True,
                   stdout=subprocess.DEVNULL)


class Msh:
    """The $Nodes and $Elements sections of an ASCII msh 4.1 file, the rest kept verbatim."""

    def __init__(self, path):
        lines = open(path).read().split("\n")
        a, b = lines.index("$Nodes"), lines.index("$EndNodes")
        c, d = lines.index("$Elements"), lines.index("$EndElements")
        self.head, self.middle, self.tail = lines[:a], lines[b + 1:c], lines[d + 1:]
        it = iter(lines[a + 2:b])
        self.node_blocks = []  # [header ints, tags, coordinate lines]
        for hdr in it:
            h = list(map(int, hdr.split()))
            tags = [int(next(it)) for _ in range(h[3])]
            xyz = [list(map(float, next(it).split())) for _ in range(h[3])]
            self.node_blocks.append([h, tags, xyz])
        it = iter(lines[c + 2:d])
        self.elem_blocks = []  # [header ints, [[tag, n1, ...], ...]]
        for hdr in it:
            h = list(map(int, hdr.split()))
            self.elem_blocks.append([h, [list(map(int, next(it).split())) for _ in range(h[3])]])

    def block(self, dim, etype):
        return next(b for b in self.elem_blocks if b[0][0] == dim and b[0][2] == etype)

    def coords(self, tag):
        for _, tags, xyz in self.node_blocks:
            if tag in tags:
                return xyz[tags.index(tag)]
        raise KeyError(tag)

    def add_node(self, xyz):
        tag = max(max(t) for _, t, _ in self.node_blocks if t) + 1
        blk = next(b for b in self.node_blocks if b[0][0] == 2 and b[0][2] == 0)
        blk[0][3] += 1
        blk[1].append(tag)
        blk[2].append(list(xyz))
        return tag

    def new_elem_tag(self):
        return max(e[0] for _, es in self.elem_blocks for e in es) + 1

    def write(self, path):
        out = list(self.head) + ["$Nodes"]
        tags = [t for _, ts, _ in self.node_blocks for t in ts]
        out.append(f"{len(self.node_blocks)} {len(tags)} {min(tags)} {max(tags)}")
        for h, ts, xyz in self.node_blocks:
            out.append(" ".join(map(str, h)))
            out += [str(t) for t in ts]
            out += [" ".join(repr(v) for v in p) for p in xyz]
        out += ["$EndNodes"] + self.middle + ["$Elements"]
        etags = [e[0] for _, es in self.elem_blocks for e in es]
        out.append(f"{len(self.elem_blocks)} {len(etags)} {min(etags)} {max(etags)}")
        for h, es in self.elem_blocks:
            h[3] = len(es)
            out.append(" ".join(map(str, h)))
            out += [" ".join(map(str, e)) for e in es]
        out += ["$EndElements"] + self.tail
        open(path, "w").write("\n".join(out))


def main():
    gmsh("quad2d.geo", 2, "quad2d.msh")
    gmsh("hex3d.geo", 3, "hex3d.msh")
    gmsh("surf3d.geo", 3, "surf3d.msh")

    m = Msh("quad2d.msh")  # one quad listed clockwise
    q = m.block(2, 3)[1][0]
    q[1:] = q[1:][::-1]
    m.write("quad2d_flipped.msh")

    m = Msh("quad2d.msh")  # every quad clockwise: valid, measured with -z (meshcheck's rule)
    for e in m.block(2, 3)[1]:
        e[1:] = e[1:][::-1]
    m.write("quad2d_clockwise.msh")

    m = Msh("quad2d.msh")  # a crack: one quad uses a copy of an interior node
    es = m.block(2, 3)[1]
    uses = {}
    for e in es:
        for n in e[1:]:
            uses[n] = uses.get(n, 0) + 1
    victim = next(n for n, u in sorted(uses.items()) if u == 4)
    e = next(e for e in es if victim in e[1:])
    e[e.index(victim)] = m.add_node(m.coords(victim))
    m.write("quad2d_duplicate_node.msh")

    m = Msh("quad2d.msh")  # a quad listed twice: its edges are shared by three quads
    es = m.block(2, 3)[1]
    es.append([m.new_elem_tag()] + es[len(es) // 2][1:])
    m.write("quad2d_shared_edge.msh")

    m = Msh("hex3d.msh")  # one hex upside down (top and bottom swapped): negative Jacobian
    h = m.block(3, 5)[1][7]
    h[1:] = h[5:9] + h[1:5]
    m.write("hex3d_flipped.msh")

    m = Msh("surf3d.msh")  # one quad removed: open (and odd)
    m.elem_blocks[2][1].pop(3)
    m.write("surf3d_open.msh")

    m = Msh("surf3d.msh")  # one quad split in two by a doublet vertex: closed but odd
    blk = m.elem_blocks[2][1]
    t, a, b, c, d = blk[0]
    pa, pc = m.coords(a), m.coords(c)
    pb, pd = m.coords(b), m.coords(d)
    # the new vertex sits between the diagonal midpoint and b: one half is a dart (a reflex
    # corner), which meshcheck does not judge on surfaces; the problem to find is the odd count
    p = [0.75 * (x + z) / 2 + 0.25 * y for x, y, z in zip(pa, pb, pc)]
    n = m.add_node(p)
    blk[0] = [t, a, b, c, n]
    blk.append([m.new_elem_tag(), a, n, c, d])
    m.write("surf3d_odd.msh")

    m = Msh("surf3d.msh")  # every quad reversed: normals point inwards
    for _, es in m.elem_blocks:
        for e in es:
            if len(e) == 5:
                e[1:] = e[1:][::-1]
    m.write("surf3d_inward.msh")

    m = Msh("surf3d.msh")  # one quad reversed: orientation not consistent
    e = m.elem_blocks[3][1][2]
    e[1:] = e[1:][::-1]
    m.write("surf3d_misoriented.msh")


if __name__ == "__main__":
    main()
