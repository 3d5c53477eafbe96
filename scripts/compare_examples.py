#!/usr/bin/env python3
"""Quality of `ila quad` and Gmsh 4.8 Blossom full-quad on the 2-D examples, side by side.

Each example is meshed by both tools at the same target size and refereed by the same
`meshcheck` (valid, min / mean scaled Jacobian, irregular interior vertices, share of quads whose
size is within [0.7, 1.4] of the target):

  ila      ila quad GEOMETRY [--size H] -o out.msh            (default options: no smoothing)
  blossom  gmsh -2 F.geo -algo front2d -setnumber Mesh.RecombineAll 1
                 -setnumber Mesh.RecombinationAlgorithm 3    (the issue's reference command)

JSON polygons are given to Gmsh as an equivalent .geo (one line per polygon edge, every point
with the target size). The boundary-layer example is left out (Gmsh has no aspect-ratio field);
plate-several-holes is meshed by Gmsh with the sizes of its .geo (ila with its fields file), so
its size column is not comparable and is not printed. Times are not compared here (see
compare_gmsh.py for speed).

  scripts/compare_examples.py --ila build/ila                 # markdown table on stdout
  scripts/compare_examples.py --ila build/ila --only plate-with-hole,dude --json out.json
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from compare_gmsh import fmt, quality, run_child  # noqa: E402

# name, geometry (relative to the repository or to the shared folder), ila arguments, target size
# for Gmsh and for meshcheck's size column (None: graded, not comparable).
EXAMPLES = [
    ("plate-with-hole", "examples/plate-with-hole.geo", [], 0.5),
    ("plate-several-holes", "examples/plate-several-holes.geo",
     ["--fields", "examples/plate-several-holes.fields.json"], None),
    ("spur-gear", "examples/spur-gear.json", [], 0.5),
    ("l-shape-slots", "examples/l-shape-slots.json", [], 0.4),
    ("httr-block", "examples/httr-block.geo", [], 0.45),
    ("dude", "@shared/data/polygons/dude.json", ["--size", "6"], 6.0),
    ("hilbert", "@shared/data/polygons/hilbert.json", ["--size", "0.5"], 0.5),
    ("hilbert-0.25", "@shared/data/polygons/hilbert.json", ["--size", "0.25"], 0.25),
]


def json_to_geo(src: Path, h: float, dst: Path) -> None:
    """The JSON polygon (array or object form) as a Gmsh .geo: a line per edge, size h at every
    point, one plane surface with the holes."""
    data = json.loads(src.read_text())
    if isinstance(data, dict):
        rings = [data["outer"]] + list(data.get("holes", []))
    else:
        rings = data
    lines, loops, p, c = [], [], 0, 0
    for k, ring in enumerate(rings):
        pts = [tuple(map(float, q)) for q in ring]
        # Drop consecutive repeats and a closing point equal to the first (as ila's reader does).
        clean = [q for i, q in enumerate(pts) if i == 0 or q != pts[i - 1]]
        if len(clean) > 1 and clean[0] == clean[-1]:
            clean.pop()
        first = p + 1
        for x, y in clean:
            p += 1
            lines.append(f"Point({p}) = {{{x!r}, {y!r}, 0, {h!r}}};")
        ids = []
        for i in range(len(clean)):
            c += 1
            a, b = first + i, first + (i + 1) % len(clean)
            lines.append(f"Line({c}) = {{{a}, {b}}};")
            ids.append(str(c))
        lines.append(f"Curve Loop({k + 1}) = {{{', '.join(ids)}}};")
        loops.append(str(k + 1))
    lines.append(f"Plane Surface(1) = {{{', '.join(loops)}}};")
    dst.write_text("\n".join(lines) + "\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ila", type=Path, default=REPO / "build" / "ila")
    ap.add_argument("--gmsh", default=shutil.which("gmsh") or "gmsh")
    ap.add_argument("--python", default="/usr/bin/python3",
                    help="python with numpy and meshio (Debian's)")
    ap.add_argument("--shared", type=Path, default=None,
                    help="the workplace's shared folder (default: ../shared, else /work/shared)")
    ap.add_argument("--only", default="", help="comma-separated example names")
    ap.add_argument("--json", type=Path, help="also write the figures as JSON")
    ap.add_argument("--timeout", type=float, default=600)
    args = ap.parse_args()
    shared = args.shared
    if shared is None:
        shared = REPO.parent / "shared"
        if not shared.is_dir():
            shared = Path("/work/shared")
    args.meshcheck = shared / "tools" / "meshcheck"
    if not args.meshcheck.exists():
        ap.error(f"{args.meshcheck}: meshcheck not found (give --shared)")
    if not Path(args.ila).exists():
        ap.error(f"{args.ila}: no such ila binary (build first, or give --ila)")
    wanted = {s for s in args.only.split(",") if s}
    unknown = wanted - {e[0] for e in EXAMPLES}
    if unknown:
        ap.error(f"unknown example(s): {', '.join(sorted(unknown))}")

    rows = []
    with tempfile.TemporaryDirectory(prefix="ila-examples-") as tmp:
        work = Path(tmp)
        for name, rel, ila_args, h in EXAMPLES:
            if wanted and name not in wanted:
                continue
            geom = shared / rel[len("@shared/"):] if rel.startswith("@shared/") else REPO / rel
            ila_args = [str(REPO / a) if a.startswith("examples/") else a for a in ila_args]
            if geom.suffix == ".json":
                geo = work / f"{name}.geo"
                json_to_geo(geom, h, geo)
            else:
                geo = geom
            row = {"example": name, "size": h}
            for tool in ("ila", "blossom"):
                out = work / f"{name}-{tool}.msh"
                if tool == "ila":
                    cmd = [str(args.ila), "--quiet", "quad", str(geom), "-o", str(out)] + ila_args
                else:
                    cmd = [args.gmsh, "-2", str(geo), "-o", str(out), "-format", "msh41",
                           "-algo", "front2d", "-setnumber", "Mesh.RecombineAll", "1",
                           "-setnumber", "Mesh.RecombinationAlgorithm", "3"]
                r = run_child(cmd, work / f"{name}-{tool}.log", args.timeout)
                q = quality(args, out, h if h else 1.0, work) if r["rc"] == 0 else {"valid": False}
                if not h:
                    q["size_ok"] = None
                q["rc"] = r["rc"]
                row[tool] = q
            rows.append(row)
            print(f"{name}: done", file=sys.stderr)

    def cell(q: dict, key: str, spec: str, scale: float = 1.0) -> str:
        v = q.get(key)
        return fmt(None if v is None else scale * v, spec)

    print("| example | tool | quads | valid | min SJ | mean SJ | irregular % | size in 0.7-1.4 h % |")
    print("|---|---|---|---|---|---|---|---|")
    for row in rows:
        for tool in ("ila", "blossom"):
            q = row[tool]
            label = "ila quad" if tool == "ila" else "Gmsh Blossom"
            if q.get("other"):
                valid = f"no ({q['other']} non-quads)"
            else:
                valid = "yes" if q.get("valid") else f"no (exit {q['rc']})"
            print(f"| {row['example']} | {label} | {q.get('quads', '-')} | {valid} | "
                  f"{cell(q, 'sj_min', '.3f')} | {cell(q, 'sj_mean', '.3f')} | "
                  f"{cell(q, 'irregular', '.1f', 100)} | {cell(q, 'size_ok', '.1f', 100)} |")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1) + "\n")
    return 0 if all(r["ila"].get("valid") for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
