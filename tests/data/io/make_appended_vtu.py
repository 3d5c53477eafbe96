#!/usr/bin/python3
"""Write box.vtu-like fixtures with VTK "appended" data (ParaView's layout), from a mesh meshio reads.

  make_appended_vtu.py IN OUT_RAW OUT_ZLIB

OUT_RAW: raw appended, UInt32 size headers. OUT_ZLIB: raw appended, zlib blocks, UInt64 headers.
"""
import struct
import sys
import zlib

import meshio
import numpy as np

VTK_TYPE = {"line": 3, "quad": 9, "hexahedron": 12}


def arrays(m):
    conn, offs, types, tags = [], [], [], []
    key = "tag" if "tag" in m.cell_data else "gmsh:physical"
    n = 0
    for b, block in enumerate(m.cells):
        for c, t in zip(block.data, np.asarray(m.cell_data[key][b]).ravel()):
            conn.extend(int(v) for v in c)
            n += len(c)
            offs.append(n)
            types.append(VTK_TYPE[block.type])
            tags.append(int(t))
    return [("Points", None, "Float64", 3, np.asarray(m.points, "<f8")),
            ("Cells", "connectivity", "Int64", 1, np.asarray(conn, "<i8")),
            ("Cells", "offsets", "Int64", 1, np.asarray(offs, "<i8")),
            ("Cells", "types", "UInt8", 1, np.asarray(types, "u1")),
            ("CellData", "tag", "Int32", 1, np.asarray(tags, "<i4"))], len(m.points), len(offs)


def block(data, compress, head):
    raw = data.tobytes()
    if not compress:
        return struct.pack(head, len(raw)) + raw
    size = 64  # small blocks, to exercise several of them
    parts = [zlib.compress(raw[i:i + size]) for i in range(0, len(raw), size)]
    last = len(raw) % size
    return struct.pack(head * (3 + len(parts)), len(parts), size, last, *map(len, parts)) + b"".join(parts)


def write(path, m, compress):
    head = "<Q" if compress else "<I"
    items, npts, ncells = arrays(m)
    blobs, xml, offset = [], {"Points": [], "Cells": [], "CellData": []}, 0
    for section, name, vtype, ncomp, data in items:
        b = block(data, compress, head[-1])
        attrs = f'type="{vtype}" NumberOfComponents="{ncomp}" format="appended" offset="{offset}"'
        if name:
            attrs += f' Name="{name}"'
        xml[section].append(f"<DataArray {attrs}/>")
        blobs.append(b)
        offset += len(b)
    comp = ' compressor="vtkZLibDataCompressor"' if compress else ""
    htype = "UInt64" if compress else "UInt32"
    text = (f'<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" '
            f'byte_order="LittleEndian" header_type="{htype}"{comp}>\n<UnstructuredGrid>\n'
            f'<Piece NumberOfPoints="{npts}" NumberOfCells="{ncells}">\n'
            + "".join(f"<{s}>\n" + "\n".join(xml[s]) + f"\n</{s}>\n" for s in xml)
            + '</Piece>\n</UnstructuredGrid>\n<AppendedData encoding="raw">\n_')
    with open(path, "wb") as f:
        f.write(text.encode() + b"".join(blobs) + b"\n</AppendedData>\n</VTKFile>\n")


m = meshio.read(sys.argv[1])
write(sys.argv[2], m, False)
write(sys.argv[3], m, True)
