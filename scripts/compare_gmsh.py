#!/usr/bin/python3
"""Side-by-side benchmark of `ila quad` against Gmsh all-quad meshing (issue 5).

Same geometry, same target size, runs interleaved in one session:

  ila      ila quad GEO --size H -o out.msh
  blossom  gmsh -2 GEO -algo front2d -setnumber Mesh.RecombineAll 1
                -setnumber Mesh.RecombinationAlgorithm 3 -clscale H/H0
           (Gmsh 4.8 "Blossom full-quad": triangles at 2H, Blossom matching, every element split
           into quads once. This already gives 0 triangles; Mesh.SubdivisionAlgorithm 1 would split
           the quads once MORE, 4x the elements, so it is not used.)
  pack     gmsh -2 GEO -algo pack -setnumber Mesh.RecombineAll 1 -clscale H/H0
           (packing of parallelograms, default Blossom recombination: all quads in practice; any
           triangle left is reported in the "other" column and makes the mesh invalid.)

H0 is the `h = ...;` of the .geo file (or --base-size). For each target quad count N the size is
H = sqrt(A / N), A the domain area (measured once from a coarse Gmsh triangle mesh). Wall time and
peak resident memory come from wait4() of each child; quality from the referee meshcheck (min /
mean scaled Jacobian, irregular interior vertices, share of elements with size ratio in
[0.7, 1.4] for --size H). Prints a table per run, a ratio table ila / gmsh, and writes a log-log
PNG of time against elements, plus all numbers as JSON.

  scripts/compare_gmsh.py --ila build/ila                       # 1k, 10k, 100k, 500k
  scripts/compare_gmsh.py --ila build/ila --max-quads 100000    # stop at 100k
  scripts/compare_gmsh.py --ila build/ila --sizes 2k,20k --repeat 3
  scripts/compare_gmsh.py --ila build/ila --quick               # one tiny case (CTest)
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
TOOLS = ("ila", "blossom", "pack")


def parse_count(text: str) -> int:
    """'1k' -> 1000, '2.5M' -> 2500000, '300' -> 300."""
    m = re.fullmatch(r"\s*([0-9]*\.?[0-9]+)\s*([kKmM]?)\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"not an element count: {text!r}")
    mult = {"": 1, "k": 1_000, "m": 1_000_000}[m.group(2).lower()]
    return int(round(float(m.group(1)) * mult))


def base_size(geo: Path) -> float | None:
    """The `h = VALUE;` assignment of a .geo file, if any."""
    m = re.search(r"^\s*h\s*=\s*([-+0-9.eE]+)\s*;", geo.read_text(), re.M)
    return float(m.group(1)) if m else None


def run_child(cmd: list[str], log: Path, timeout: float) -> dict:
    """Run cmd; wall time (s), peak RSS (MB) from wait4, exit status; stdout+stderr to log."""
    with open(log, "wb") as out:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        deadline = t0 + timeout
        status, usage, timed_out = None, None, False
        while True:
            pid, st, ru = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                status, usage = st, ru
                break
            if time.perf_counter() > deadline:
                timed_out = True
                os.killpg(proc.pid, signal.SIGKILL)
                _, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.01)
        wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    return {"wall_s": wall, "peak_mb": usage.ru_maxrss / 1024.0,
            "user_s": usage.ru_utime, "sys_s": usage.ru_stime,
            "rc": proc.returncode, "timed_out": timed_out}


def domain_area(gmsh: str, geo: Path, work: Path) -> float:
    """Area of the .geo's surfaces from a coarse Gmsh triangle mesh (sum of triangle areas)."""
    import meshio
    import numpy as np
    out = work / "area.msh"
    subprocess.run([gmsh, "-2", str(geo), "-o", str(out), "-format", "msh41"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    m = meshio.read(out)
    total = 0.0
    for block in m.cells:
        if block.type not in ("triangle", "quad"):
            continue
        p = m.points[block.data][:, :, :2]
        # Shoelace over the polygon's corners (triangles and quads alike).
        x, y = p[:, :, 0], p[:, :, 1]
        total += float(np.abs(0.5 * np.sum(x * np.roll(y, -1, 1) - np.roll(x, -1, 1) * y, 1)).sum())
    return total


def command(tool: str, args, h: float, out: Path) -> list[str]:
    if tool == "ila":
        cmd = [str(args.ila), "--quiet"]
        if args.threads is not None:
            cmd += ["--threads", str(args.threads)]
        return cmd + ["quad", str(args.geo), "--size", repr(h), "-o", str(out),
                      "--report", str(out.with_suffix(".report.json"))] + args.ila_arg
    common = [args.gmsh, "-2", str(args.geo), "-clscale", repr(h / args.base_size),
              "-o", str(out), "-format", "msh41"]
    if args.gmsh_threads is not None:
        common += ["-nt", str(args.gmsh_threads)]
    if tool == "blossom":
        return common + ["-algo", "front2d", "-setnumber", "Mesh.RecombineAll", "1",
                         "-setnumber", "Mesh.RecombinationAlgorithm", "3"]
    if tool == "pack":
        return common + ["-algo", "pack", "-setnumber", "Mesh.RecombineAll", "1"]
    raise ValueError(tool)


def inner_seconds(tool: str, out: Path, log: Path) -> float | None:
    """The tool's own meshing time, without process start-up: ila's --report "seconds" (reading,
    meshing and its quality check, not the writing), Gmsh's "Done meshing 2D (Wall ...)"."""
    try:
        if tool == "ila":
            return float(json.loads(out.with_suffix(".report.json").read_text())["seconds"])
        m = re.findall(r"Done meshing 2D \(Wall ([0-9.eE+-]+)s", log.read_text(errors="replace"))
        return float(m[-1]) if m else None
    except (OSError, ValueError, KeyError):
        return None


def quality(args, mesh: Path, h: float, work: Path) -> dict:
    """meshcheck figures of a mesh (empty dict when it could not be read)."""
    js = mesh.with_suffix(".check.json")
    r = subprocess.run([args.python, str(args.meshcheck), str(mesh), "--size", repr(h),
                        "--json", str(js)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       text=True)
    if not js.exists():
        return {"valid": False, "error": r.stderr.strip()[-300:]}
    j = json.loads(js.read_text())
    sj = j.get("scaled_jacobian") or {}
    other = j.get("other_elements") or {}
    return {"valid": bool(j.get("valid")), "quads": j.get("elements"),
            "other": sum(other.values()) if isinstance(other, dict) else other,
            "sj_min": sj.get("min"), "sj_mean": sj.get("mean"),
            "irregular": j.get("irregular_interior_vertices"),
            "size_ok": j.get("size_within_0.7_1.4"), "problems": j.get("problems", [])[:3]}


def fmt(v, spec: str, dash: str = "-") -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return dash
    return format(v, spec)


def print_runs(rows: list[dict]) -> None:
    head = (f"{'target':>8} {'h':>9} {'tool':<8} {'quads':>8} {'other':>5} {'wall s':>8} "
            f"{'cpu s':>8} {'inner s':>8} {'peak MB':>8} {'us/quad':>8} {'SJ min':>7} {'SJ mean':>7} {'irreg%':>6} "
            f"{'size%':>6} {'ok':>3}")
    print(head)
    print("-" * len(head))
    for r in rows:
        q = r.get("quality", {})
        n = q.get("quads")
        usq = 1e6 * r["wall_s"] / n if n else None
        # "-": the run succeeded but was not refereed (--no-quality); "NO": failed or invalid.
        ok = ("T/O" if r["timed_out"] else "NO" if r["rc"] != 0 else
              "yes" if q.get("valid") else "-" if not q else "NO")
        print(f"{r['target']:>8} {r['h']:>9.5f} {r['tool']:<8} {fmt(n, 'd'):>8} "
              f"{fmt(q.get('other'), 'd'):>5} {r['wall_s']:>8.3f} {r['user_s'] + r['sys_s']:>8.3f} "
              f"{fmt(r.get('inner_s'), '8.3f'):>8} "
              f"{r['peak_mb']:>8.1f} "
              f"{fmt(usq, '.2f'):>8} {fmt(q.get('sj_min'), '.3f'):>7} "
              f"{fmt(q.get('sj_mean'), '.3f'):>7} "
              f"{fmt(None if q.get('irregular') is None else 100 * q['irregular'], '.1f'):>6} "
              f"{fmt(None if q.get('size_ok') is None else 100 * q['size_ok'], '.1f'):>6} {ok:>3}")


def best_of(rows: list[dict]) -> dict[tuple[int, str], dict]:
    """Per (target, tool): the run with the smallest wall time among the successful ones."""
    best: dict[tuple[int, str], dict] = {}
    for r in rows:
        if r["rc"] != 0:
            continue
        k = (r["target"], r["tool"])
        if k not in best or r["wall_s"] < best[k]["wall_s"]:
            best[k] = r
    return best


def print_ratios(rows: list[dict], targets: list[int], tools: list[str]) -> None:
    best = best_of(rows)
    gm = [t for t in tools if t != "ila"]
    if "ila" not in tools or not gm:
        return
    print("\nRatios ila / gmsh (best run of each; < 1 means ila is faster / smaller / lower)")
    head = (f"{'target':>8} {'vs':<8} {'time':>7} {'cpu':>7} {'us/quad':>8} {'peak MB':>8} "
            f"{'quads':>7} {'SJ mean':>8}")
    print(head)
    print("-" * len(head))
    for n in targets:
        a = best.get((n, "ila"))
        for g in gm:
            b = best.get((n, g))
            if not a or not b:
                who = " and ".join(t for t, x in (("ila", a), (g, b)) if not x)
                print(f"{n:>8} {g:<8} ({who} failed: no ratio)")
                continue
            qa, qb = a.get("quality", {}), b.get("quality", {})
            na, nb = qa.get("quads"), qb.get("quads")
            per = (a["wall_s"] / na) / (b["wall_s"] / nb) if na and nb else None
            sjr = qa["sj_mean"] / qb["sj_mean"] if qa.get("sj_mean") and qb.get("sj_mean") else None
            cpu = (a["user_s"] + a["sys_s"]) / max(1e-9, b["user_s"] + b["sys_s"])
            print(f"{n:>8} {g:<8} {a['wall_s'] / b['wall_s']:>7.2f} {cpu:>7.2f} {fmt(per, '.2f'):>8} "
                  f"{a['peak_mb'] / b['peak_mb']:>8.2f} {fmt(na / nb if na and nb else None, '.2f'):>7} "
                  f"{fmt(sjr, '.3f'):>8}")


def plot(rows: list[dict], tools: list[str], png: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    best = best_of(rows)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    marks = {"ila": "o-", "blossom": "s--", "pack": "^:"}
    labels = {"ila": "ila quad", "blossom": "Gmsh 4.8 Blossom full-quad",
              "pack": "Gmsh 4.8 packing of parallelograms"}
    for t in tools:
        pts = sorted((r["quality"]["quads"], r["wall_s"]) for (n, tt), r in best.items()
                     if tt == t and r.get("quality", {}).get("quads"))
        if pts:
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marks.get(t, "x-"),
                      label=labels.get(t, t))
    # Runs that did not finish (killed, timed out): their time is a lower bound, at the target.
    for t in tools:
        cut = [(r["target"], r["wall_s"]) for r in rows
               if r["tool"] == t and (r["rc"] < 0 or r["timed_out"])]
        if cut:
            ax.loglog([c[0] for c in cut], [c[1] for c in cut], "^", mfc="none", ms=10,
                      color="C%d" % tools.index(t) if t in tools else None,
                      label=f"{labels.get(t, t)}: stopped unfinished (time >)")
    ax.set_xlabel("quads")
    ax.set_ylabel("wall time (s)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("All-quad meshing time, plate with hole")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--ila", type=Path, default=REPO / "build" / "ila", help="the ila binary")
    ap.add_argument("--gmsh", default=shutil.which("gmsh") or "gmsh", help="the gmsh binary")
    ap.add_argument("--meshcheck", type=Path, default=REPO.parent / "shared" / "tools" / "meshcheck")
    ap.add_argument("--python", default="/usr/bin/python3", help="python for meshcheck")
    ap.add_argument("--geo", type=Path, default=REPO / "examples" / "plate-with-hole.geo")
    ap.add_argument("--base-size", type=float, help="mesh size of the .geo at -clscale 1 "
                    "(default: its `h = ...;`)")
    ap.add_argument("--sizes", default="1k,10k,100k,500k",
                    help="target quad counts, comma separated (k, M suffixes)")
    ap.add_argument("--max-quads", type=parse_count, help="drop targets above this")
    ap.add_argument("--quick", action="store_true", help="one tiny case (~300 quads)")
    ap.add_argument("--tools", default=",".join(TOOLS), help="subset of " + ",".join(TOOLS))
    ap.add_argument("--repeat", type=int, default=1, help="runs per tool and size (best kept)")
    ap.add_argument("--threads", type=int, help="ila --threads (default: ila's own, all cores)")
    ap.add_argument("--gmsh-threads", type=int, help="gmsh -nt (default: gmsh's own)")
    ap.add_argument("--ila-arg", action="append", default=[], help="extra argument for ila quad")
    ap.add_argument("--timeout", type=float, default=3600, help="seconds per run")
    ap.add_argument("--work", type=Path, help="folder for meshes and logs (default: a temp dir)")
    ap.add_argument("--keep", action="store_true", help="keep the meshes")
    ap.add_argument("--json", type=Path, help="write every run as JSON here")
    ap.add_argument("--png", type=Path, help="log-log plot of time vs elements "
                    "(default WORK/time_vs_quads.png)")
    ap.add_argument("--no-quality", action="store_true", help="skip meshcheck")
    ap.add_argument("--from-json", type=Path, nargs="+", metavar="JSON",
                    help="run nothing: print the tables and plot the runs saved by --json")
    args = ap.parse_args()
    if args.from_json:
        rows = [r for f in args.from_json for r in json.loads(f.read_text())["runs"]]
        targets = sorted({r["target"] for r in rows})
        tools = [t for t in TOOLS if any(r["tool"] == t for r in rows)]
        print_runs(sorted(rows, key=lambda r: (r["target"], TOOLS.index(r["tool"]))))
        print_ratios(rows, targets, tools)
        if args.png:
            plot(rows, tools, args.png)
            print(f"\nplot: {args.png}")
        return 0

    tools = [t.strip() for t in args.tools.split(",") if t.strip()]
    for t in tools:
        if t not in TOOLS:
            ap.error(f"unknown tool {t!r} (choose from {', '.join(TOOLS)})")
    targets = [300] if args.quick else [parse_count(s) for s in args.sizes.split(",") if s.strip()]
    if args.max_quads:
        targets = [n for n in targets if n <= args.max_quads]
    if not targets:
        ap.error("no target size left (check --sizes / --max-quads)")
    if "ila" in tools and not os.access(args.ila, os.X_OK):
        ap.error(f"--ila {args.ila}: not an executable")
    if not shutil.which(args.gmsh) and not os.access(args.gmsh, os.X_OK):
        ap.error(f"--gmsh {args.gmsh}: not found (needed for the domain area too)")
    if args.base_size is None:
        args.base_size = base_size(args.geo)
        if args.base_size is None:
            ap.error(f"{args.geo}: no `h = ...;` line: give --base-size")

    work = args.work or Path(tempfile.mkdtemp(prefix="ila-vs-gmsh-"))
    work.mkdir(parents=True, exist_ok=True)
    area = domain_area(args.gmsh, args.geo, work)
    gv = subprocess.run([args.gmsh, "--version"], capture_output=True, text=True)
    print(f"geometry {args.geo} (area {area:.6g}, base size {args.base_size}), "
          f"gmsh {(gv.stdout + gv.stderr).strip()}, ila {args.ila}")
    print(f"targets {targets}, tools {tools}, repeat {args.repeat}, work {work}\n")

    rows: list[dict] = []
    for n in targets:
        h = math.sqrt(area / n)
        for rep in range(args.repeat):
            # Interleave the tools and rotate their order so that no tool always runs first.
            order = tools[rep % len(tools):] + tools[:rep % len(tools)]
            for tool in order:
                out = work / f"{tool}-{n}-{rep}.msh"
                log = out.with_suffix(".log")
                out.unlink(missing_ok=True)
                cmd = command(tool, args, h, out)
                r = run_child(cmd, log, args.timeout)
                r.update({"target": n, "h": h, "tool": tool, "rep": rep, "cmd": cmd,
                          "inner_s": inner_seconds(tool, out, log) if r["rc"] == 0 else None})
                if r["rc"] == 0 and out.exists() and not args.no_quality:
                    r["quality"] = quality(args, out, h, work)
                else:
                    r["quality"] = {}
                    if r["rc"] != 0:
                        tail = log.read_text(errors="replace").strip().splitlines()[-3:]
                        why = ("timed out after %g s" % args.timeout if r["timed_out"] else
                               "killed by signal %d" % -r["rc"] if r["rc"] < 0 else "")
                        r["error"] = " | ".join([w for w in [why] if w] + tail)
                if not args.keep:
                    out.unlink(missing_ok=True)
                rows.append(r)
                q = r["quality"]
                print(f"  [{tool:<7} n={n:<7} rep {rep}] rc {r['rc']} {r['wall_s']:.2f} s "
                      f"{r['peak_mb']:.0f} MB quads {q.get('quads', '-')}"
                      + (f"  ERROR {r.get('error')}" if r["rc"] else ""), flush=True)

    print()
    print_runs(rows)
    print_ratios(rows, targets, tools)
    png = args.png or work / "time_vs_quads.png"
    try:
        plot(rows, tools, png)
        print(f"\nplot: {png}")
    except Exception as e:  # noqa: BLE001 - the plot is a by-product
        print(f"\nplot failed: {e}")
    if args.json:
        args.json.write_text(json.dumps({"geometry": str(args.geo), "area": area,
                                         "base_size": args.base_size, "runs": rows}, indent=1))
        print(f"json: {args.json}")
    failed = [r for r in rows if r["rc"] != 0 or (r["quality"] and not r["quality"].get("valid"))]
    if failed:
        print(f"\n{len(failed)} run(s) failed or gave an invalid mesh:")
        for r in failed:
            print(f"  {r['tool']} n={r['target']}: rc {r['rc']} "
                  f"{r.get('error') or r['quality'].get('problems') or r['quality'].get('error')}")
    # Exit status: 0 when every run produced a valid mesh, 1 otherwise (timings never matter).
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
