#!/usr/bin/env python3
"""All-hex meshing time and quality: `ila hex` against Gmsh 4.8, side by side in one run.

The prismatic model is the plate with a hole (examples/plate-with-hole.geo) extruded by a height
H (default 2) in L = round(H / h) layers, at a target size h chosen for about N hexes:

  ila      ila quad GEO --size h  ->  ila extrude-surface --height H --layers L  ->  ila hex
           (times: the 3-D step `ila hex` alone, and the whole pipeline)
  extrude  gmsh -3: the 2-D Blossom recombined plate extruded with Layers{L}; Recombine
           (Gmsh's only all-hex route that keeps a structured sweep)
  tetsplit gmsh -3 on the extruded solid with Mesh.SubdivisionAlgorithm 2 (tets split in 4 hexes)

Extrusion gets the same size h; tet splitting gets TET_SIZE_FACTOR x h, which gives about the
same number of hexes (at the same h it makes ~23x more: each tet becomes 4 hexes). Counts still
differ, so the ratio table compares time per hex too. Each hex mesh is refereed by
meshcheck (valid, min / mean scaled Jacobian; for ila also `--boundary` = the input quads kept).
Results are printed, never asserted; a log-log plot of time against hexes is written.

  scripts/compare_gmsh_3d.py --ila build/ila --sizes 10k,100k,1M
  scripts/compare_gmsh_3d.py --ila build/ila --quick          # one tiny case (the CI test)
"""
from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from compare_gmsh import fmt, parse_count, run_child  # noqa: E402

TOOLS = ("ila", "extrude", "tetsplit")
# Size factor for tet splitting: at h it made 34 108 hexes where ila made 1 496 (23x = 2.83^3).
TET_SIZE_FACTOR = 2.8
LABELS = {"ila": "ila hex (3-D step)", "ila-total": "ila quad + extrude-surface + hex",
          "extrude": "Gmsh 4.8 extrusion of Blossom quads", "tetsplit": "Gmsh 4.8 tets split in 4"}


def hex_quality(args, mesh: Path, boundary: Path | None) -> dict:
    """meshcheck figures of a hex mesh (boundary: the surface whose quads must be kept)."""
    js = mesh.with_suffix(".check.json")
    cmd = [args.python, str(args.meshcheck), str(mesh), "--json", str(js)]
    if boundary:
        cmd += ["--boundary", str(boundary)]
    r = run_child(cmd, mesh.with_suffix(".check.log"), args.timeout)
    if not js.exists():
        return {"valid": False, "error": f"meshcheck exit {r['rc']}"}
    j = json.loads(js.read_text())
    sj = j.get("scaled_jacobian") or {}
    other = j.get("other_elements") or {}
    return {"valid": bool(j.get("valid")), "hexes": j.get("elements"),
            "other": sum(other.values()) if isinstance(other, dict) else other,
            "sj_min": sj.get("min"), "sj_mean": sj.get("mean"),
            "kept": j.get("boundary_quads_kept"), "problems": j.get("problems", [])[:3]}


def gmsh_geo(work: Path, geo: Path, height: float, layers: int, tool: str) -> Path:
    """The .geo Gmsh meshes: the plate extruded (structured layers, recombined) or as a solid."""
    out = work / f"{tool}.geo"
    if tool == "extrude":
        body = (f'Mesh.RecombineAll = 1;\nMesh.RecombinationAlgorithm = 1;\n'
                f'out[] = Extrude {{0, 0, {height!r}}} {{ Surface{{1}}; Layers{{{layers}}}; '
                f'Recombine; }};\n')
    else:
        body = (f'out[] = Extrude {{0, 0, {height!r}}} {{ Surface{{1}}; }};\n'
                f'Mesh.SubdivisionAlgorithm = 2;\n')
    out.write_text(f'Include "{geo.resolve()}";\n{body}Physical Volume("solid") = {{out[1]}};\n')
    return out


def gmsh_seconds(log: Path) -> float | None:
    m = re.findall(r"Done meshing 3D \(Wall ([0-9.eE+-]+)s", log.read_text(errors="replace"))
    return float(m[-1]) if m else None


def run_ila(args, n: int, h: float, layers: int, rep: int, work: Path) -> dict:
    """The ila pipeline; wall/peak of the `ila hex` step, plus the pipeline total."""
    base = work / f"ila-{n}-{rep}-2d.msh"
    surf = work / f"ila-{n}-{rep}-surface.vtu"
    out = work / f"ila-{n}-{rep}.vtu"
    steps = [
        [str(args.ila), "--quiet", "quad", str(args.geo), "--size", repr(h), "-o", str(base)]
        + args.quad_arg,
        [str(args.ila), "--quiet", "extrude-surface", str(base), "--height", repr(args.height),
         "--layers", str(layers), "-o", str(surf)],
        [str(args.ila), "--quiet", "hex", str(surf), "-o", str(out), "--report",
         str(out.with_suffix(".report.json"))],
    ]
    total, last = 0.0, None
    for k, cmd in enumerate(steps):
        last = run_child(cmd, work / f"ila-{n}-{rep}-step{k}.log", args.timeout)
        total += last["wall_s"]
        if last["rc"] != 0:
            break
    last.update({"total_s": total, "cmd": steps[-1], "mesh": str(out), "surface": str(surf)})
    try:
        last["inner_s"] = float(json.loads(out.with_suffix(".report.json").read_text())["seconds"])
    except (OSError, ValueError, KeyError):
        last["inner_s"] = None
    return last


def run_gmsh(args, tool: str, n: int, h: float, layers: int, rep: int, work: Path) -> dict:
    geo = gmsh_geo(work, args.geo, args.height, layers, tool)
    out = work / f"{tool}-{n}-{rep}.msh"
    size = h * (TET_SIZE_FACTOR if tool == "tetsplit" else 1.0)
    cmd = [args.gmsh, "-3", str(geo), "-clscale", repr(size / args.base_size), "-o", str(out),
           "-format", "msh41"]
    if tool == "extrude":
        cmd += ["-algo", "front2d"]
    r = run_child(cmd, out.with_suffix(".log"), args.timeout)
    r.update({"total_s": r["wall_s"], "cmd": cmd, "mesh": str(out),
              "inner_s": gmsh_seconds(out.with_suffix(".log")) if r["rc"] == 0 else None})
    return r


def print_tables(rows: list[dict], targets: list[int]) -> None:
    head = (f"{'target':>8} {'h':>8} {'L':>3} {'tool':<9} {'hexes':>9} {'wall s':>8} "
            f"{'total s':>8} {'peak MB':>8} {'us/hex':>7} {'SJ min':>7} {'SJ mean':>7} "
            f"{'kept':>13} {'ok':>3}")
    print(head)
    print("-" * len(head))
    for r in rows:
        q = r.get("quality", {})
        n = q.get("hexes")
        ok = "yes" if q.get("valid") and r["rc"] == 0 and not q.get("other") else (
            "T/O" if r["timed_out"] else "NO")
        print(f"{r['target']:>8} {r['h']:>8.4f} {r['layers']:>3} {r['tool']:<9} "
              f"{fmt(n, 'd'):>9} {r['wall_s']:>8.2f} {r['total_s']:>8.2f} {r['peak_mb']:>8.1f} "
              f"{fmt(1e6 * r['wall_s'] / n if n else None, '.2f'):>7} "
              f"{fmt(q.get('sj_min'), '.3f'):>7} {fmt(q.get('sj_mean'), '.3f'):>7} "
              f"{str(q.get('kept') or '-'):>13} {ok:>3}")
    best = {}
    for r in rows:
        if r["rc"] == 0 and r.get("quality", {}).get("hexes"):
            k = (r["target"], r["tool"])
            if k not in best or r["wall_s"] < best[k]["wall_s"]:
                best[k] = r
    print("\nRatios ila / gmsh (ila: the `ila hex` step; total: the whole ila pipeline against "
          "the Gmsh run; < 1 means ila is faster / smaller)")
    head = (f"{'target':>8} {'vs':<9} {'time':>7} {'total':>7} {'us/hex':>7} {'peak MB':>8} "
            f"{'hexes':>7} {'SJ min':>7} {'SJ mean':>8}")
    print(head)
    print("-" * len(head))
    for n in targets:
        a = best.get((n, "ila"))
        for g in ("extrude", "tetsplit"):
            b = best.get((n, g))
            if not b:
                continue
            if not a:
                print(f"{n:>8} {g:<9} (ila failed: no ratio)")
                continue
            qa, qb = a["quality"], b["quality"]
            per = (a["wall_s"] / qa["hexes"]) / (b["wall_s"] / qb["hexes"])

            def ratio(key):
                return qa[key] / qb[key] if qa.get(key) and qb.get(key) else None
            print(f"{n:>8} {g:<9} {a['wall_s'] / b['wall_s']:>7.2f} "
                  f"{a['total_s'] / b['total_s']:>7.2f} {per:>7.2f} "
                  f"{a['peak_mb'] / b['peak_mb']:>8.2f} {qa['hexes'] / qb['hexes']:>7.2f} "
                  f"{fmt(ratio('sj_min'), '.2f'):>7} {fmt(ratio('sj_mean'), '.3f'):>8}")


def plot(rows: list[dict], png: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    series = {"ila": ("o-", "wall_s"), "ila-total": ("o:", "total_s"),
              "extrude": ("s--", "wall_s"), "tetsplit": ("^-.", "wall_s")}
    for name, (mark, key) in series.items():
        tool = "ila" if name.startswith("ila") else name
        pts = sorted((r["quality"]["hexes"], r[key]) for r in rows
                     if r["tool"] == tool and r["rc"] == 0 and r.get("quality", {}).get("hexes"))
        if pts:
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], mark, label=LABELS[name])
    ax.set_xlabel("hexes")
    ax.set_ylabel("wall time (s)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("All-hex meshing time, plate with hole extruded")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--ila", type=Path, default=REPO / "build" / "ila", help="the ila binary")
    ap.add_argument("--gmsh", default=shutil.which("gmsh") or "gmsh", help="the gmsh binary")
    ap.add_argument("--meshcheck", type=Path,
                    default=REPO.parent / "shared" / "tools" / "meshcheck")
    ap.add_argument("--python", default="/usr/bin/python3", help="python for meshcheck")
    ap.add_argument("--geo", type=Path, default=REPO / "examples" / "plate-with-hole.geo")
    ap.add_argument("--base-size", type=float, default=0.5, help="the .geo's mesh size")
    ap.add_argument("--height", type=float, default=2.0, help="extrusion height")
    ap.add_argument("--sizes", default="10k,100k,1M", help="target ila hex counts (k, M)")
    ap.add_argument("--quick", action="store_true", help="one tiny case (~1500 hexes)")
    ap.add_argument("--tools", default=",".join(TOOLS), help="subset of " + ",".join(TOOLS))
    ap.add_argument("--quad-arg", action="append", default=[],
                    help="extra argument for the 2-D step ila quad (e.g. --quad-arg=--smooth=10)")
    ap.add_argument("--repeat", type=int, default=1, help="runs per tool and size (best kept)")
    ap.add_argument("--timeout", type=float, default=3600, help="seconds per run")
    ap.add_argument("--work", type=Path, help="folder for meshes and logs (default: temp dir)")
    ap.add_argument("--json", type=Path, help="write every run as JSON here")
    ap.add_argument("--png", type=Path, help="plot (default WORK/time_vs_hexes.png)")
    args = ap.parse_args()
    tools = [t.strip() for t in args.tools.split(",") if t.strip()]
    for t in tools:
        if t not in TOOLS:
            ap.error(f"unknown tool {t!r} (choose from {', '.join(TOOLS)})")
    if not args.meshcheck.exists():
        ap.error(f"--meshcheck {args.meshcheck}: not found")
    targets = [1500] if args.quick else [parse_count(s) for s in args.sizes.split(",") if s]
    area = 100 - 4 * math.pi  # the plate with a hole (10 x 10, r = 2)
    if args.geo.name != "plate-with-hole.geo":
        ap.error("--geo: only the plate with a hole (its area sets the size) is supported")
    work = args.work or Path(tempfile.mkdtemp(prefix="ila-vs-gmsh-3d-"))
    work.mkdir(parents=True, exist_ok=True)
    print(f"plate with a hole extruded by {args.height}, targets {targets}, tools {tools}, "
          f"work {work}\n")
    rows = []
    for n in targets:
        # ila's hexes ~ (area / h^2) quads x (height / h) layers.
        h = (area * args.height / n) ** (1 / 3)
        layers = max(1, round(args.height / h))
        for rep in range(args.repeat):
            order = tools[rep % len(tools):] + tools[:rep % len(tools)]
            for tool in order:
                if tool == "ila":
                    r = run_ila(args, n, h, layers, rep, work)
                else:
                    r = run_gmsh(args, tool, n, h, layers, rep, work)
                r.update({"target": n, "h": h, "layers": layers, "tool": tool, "rep": rep})
                if r["rc"] == 0:
                    r["quality"] = hex_quality(args, Path(r["mesh"]),
                                               Path(r["surface"]) if tool == "ila" else None)
                else:
                    r["quality"] = {}
                rows.append(r)
                print(f"  {tool} {n}: exit {r['rc']}, {r['wall_s']:.2f} s", file=sys.stderr)
    print_tables(rows, targets)
    png = args.png or work / "time_vs_hexes.png"
    plot(rows, png)
    print(f"\nplot: {png}")
    if args.json:
        args.json.write_text(json.dumps({"runs": rows}, indent=1) + "\n")
    return 0 if all(r["rc"] == 0 and r["quality"].get("valid") for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
