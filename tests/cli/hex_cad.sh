#!/usr/bin/env bash
# `ila hex` on CAD solids (.geo, STEP) that are extrusions or revolutions (part of a turn or a full
# turn) of a planar face, as a user would give them: the source cap is meshed with 2-D ILA, swept into a closed quad surface (written with
# --write-surface) and filled with hexes.
# Asserted per case: exit 0; meshcheck VALID with every quad of the written surface kept; `ila
# check` agrees (hex count, min/mean scaled Jacobian within 1e-6); the volume equals the CAD
# volume (exactly for straight-sided solids, within TOL relative for curved ones, whose sides are
# chords); the hex mesh's min scaled Jacobian is at least MIN and never below the cap's 2-D mesh
# times the cosine of the sweep's slant (exact for a sheared prism; half a layer's angle for a
# revolution);
# the report's layer count; the physical names of the file reach the output .msh.
# (cylinder-step-coarse: 20 boundary segments on the cap, where 2-D ILA once left quads holding
# two of them at one node, min 0.31, until the flat-corner patches were re-meshed.)
# Then files without one solid exit 2 with a one-line reason; solids that are no sweep take the
# general route (exit 1 where it cannot keep the quads, and to the end with
# --allow-boundary-change).
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}
# The one-line messages are checked line by line: under ASan, LeakSanitizer would add its table
# of suppressed one-time allocations of Gmsh to a run that meshed with it.
export LSAN_OPTIONS=${LSAN_OPTIONS:-print_suppressions=0}
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
rm -rf "$ILA_TMP"
mkdir -p "$ILA_TMP"
cd "$ILA_TMP" || exit 1

# The paper's cylinder (Figure 13 (a)): radius 5, height 8, size 1.0 below z = 4 and 1.5 above.
cat >cylinder.geo <<'GEO'
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 8, 5};
Physical Surface("bottom") = {3};
Physical Surface("top") = {2};
Physical Surface("wall") = {1};
Physical Volume("steel") = {1};
GEO
# An L profile extruded obliquely by the built-in kernel (no CAD volume: checked exactly, 4 x 2).
cat >oblique-l.geo <<'GEO'
lc = 0.3;
Point(1) = {0, 0, 0, lc}; Point(2) = {3, 0, 0, lc}; Point(3) = {3, 1, 0, lc};
Point(4) = {1, 1, 0, lc}; Point(5) = {1, 2, 0, lc}; Point(6) = {0, 2, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
out[] = Extrude {0.5, 0.2, 2} { Surface{1}; };
Physical Volume("bracket") = {out[1]};
GEO
# A plate with two holes standing upright (cap normal along y), made by OpenCASCADE.
cat >upright-plate.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 0.8, 2};
Cylinder(2) = {1, 0, 1, 0, 0.8, 0, 0.4};
Cylinder(3) = {3, 0, 1, 0, 0.8, 0, 0.5};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; }
GEO
# A plate with a hole of radius 0.05 and no sizes (Gmsh's ~1.25 edges): the cap's hole is
# wrapped in graded rings (its 2-D mesh failed before 2026-12-19).
cat >plate-tiny-hole.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 10, 10};
Disk(2) = {3, 3, 0, 0.05};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Extrude {0, 0, 3} { Surface{1}; }
GEO
# A plate with a hole revolved by 60 degrees about the y axis by the built-in kernel (no CAD
# volume: Pappus gives (pi / 3) (9 - 0.36 pi) 3.5; the hole's and the arcs' chords are within 1 %).
cat >sector.geo <<'GEO'
h = 0.4;
Point(1) = {2, 0, 0, h}; Point(2) = {5, 0, 0, h}; Point(3) = {5, 3, 0, h}; Point(4) = {2, 3, 0, h};
Point(5) = {3.5, 1.5, 0, h}; Point(6) = {4.1, 1.5, 0, h}; Point(7) = {3.5, 2.1, 0, h};
Point(8) = {2.9, 1.5, 0, h}; Point(9) = {3.5, 0.9, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
out[] = Extrude{ {0, 1, 0}, {0, 0, 0}, Pi/3 } { Surface{1}; };
GEO
# Three quarters of a turn (OpenCASCADE): more than half a turn, the arcs' sense matters.
cat >revolved-270.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {1, 0, 0, 1, 2};
Disk(2) = {1.5, 1, 0, 0.2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Extrude{ {0, 1, 0}, {0, 0, 0}, 1.5*Pi } { Surface{1}; }
GEO
# Full turns (rings): the profile is no face of the solid; it is rebuilt in the meridian half-plane
# from the seams and the plane annuli, and the ring sweep fills the revolved surface. The flanged
# tube of examples/flange.geo (an L profile, not an extrusion) and OpenCASCADE's torus (both
# seams are circles).
cat >torus.geo <<'GEO'
SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 3, 1};
GEO
# A holed profile turned a full turn (a ring with a ring-shaped cavity: two genus-1 shells,
# refused before 2026-12-20): the ring sweep carries the cross-section with its hole round.
cat >holed-ring.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {2, 0, 0, 2, 1};
Disk(2) = {3, 0.5, 0, 0.25};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Extrude{ {0, 1, 0}, {0, 0, 0}, 2*Pi } { Surface{1}; }
GEO
# Solids of revolution whose profile runs along the axis (refused before 2026-12-20): a core
# about the axis (a disk swept along it) and the ring around it (the rotational sweep), joined on
# the cut's cylinder. A stepped shaft revolved from its profile, OpenCASCADE's sphere and cone
# primitives (their poles are degenerate curves), and a cylinder with a dome.
cat >shaft.geo <<'GEO'
SetFactory("OpenCASCADE");
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0, 2}; Point(4) = {0.6, 0, 2};
Point(5) = {0.6, 0, 3.5}; Point(6) = {0, 0, 3.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1:6}; Plane Surface(1) = {1};
Extrude{ {0, 0, 1}, {0, 0, 0}, 2*Pi } { Surface{1}; }
Physical Volume("shaft") = {1};
GEO
cat >sphere.geo <<'GEO'
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
GEO
cat >cone.geo <<'GEO'
SetFactory("OpenCASCADE");
Cone(1) = {0, 0, 0, 0, 0, 2, 1, 0};
GEO
cat >dome.geo <<'GEO'
SetFactory("OpenCASCADE");
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0, 1}; Point(4) = {0, 0, 2};
Point(5) = {0, 0, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Circle(3) = {3, 5, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Extrude{ {0, 0, 1}, {0, 0, 0}, 2*Pi } { Surface{1}; }
GEO
# Sectors of solids of revolution (a partial turn of a profile on the axis; refused before
# 2026-12-20): a rectangle turned by 90 degrees about its own edge (a quarter cylinder: the
# core's disk is a sector, its radii on the caps) and a 90-degree wedge of OpenCASCADE's sphere.
cat >on-axis.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 2};
Extrude{ {0, 1, 0}, {0, 0, 0}, Pi/2 } { Surface{1}; }
GEO
cat >sphere-wedge.geo <<'GEO'
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1, -Pi/2, Pi/2, Pi/2};
GEO
# Profiles on the axis twice (a core in each; the ring around both): a closed vessel with
# hemispherical heads (a tube of radius 1, wall 0.1), and a hollow sphere.
cat >vessel.geo <<'GEO'
SetFactory("OpenCASCADE");
Point(1) = {0, 0, -1}; Point(2) = {0, 0, -0.9}; Point(3) = {0, 0, 0}; Point(4) = {1, 0, 0};
Point(5) = {0.9, 0, 0}; Point(6) = {1, 0, 3}; Point(7) = {0.9, 0, 3}; Point(8) = {0, 0, 3};
Point(9) = {0, 0, 4}; Point(10) = {0, 0, 3.9};
Circle(1) = {1, 3, 4}; Line(2) = {4, 6}; Circle(3) = {6, 8, 9}; Line(4) = {9, 10};
Circle(5) = {10, 8, 7}; Line(6) = {7, 5}; Circle(7) = {5, 3, 2}; Line(8) = {2, 1};
Curve Loop(1) = {1:8}; Plane Surface(1) = {1};
Extrude{ {0, 0, 1}, {0, 0, 0}, 2*Pi } { Surface{1}; }
GEO
# A sphere with a toroidal cavity: the ring carries the hole round, the core keeps inside it.
cat >sphere-torus-cavity.geo <<'GEO'
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Torus(2) = {0, 0, 0, 0.6, 0.15};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
GEO
cat >hollow-sphere.geo <<'GEO'
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Sphere(2) = {0, 0, 0, 0.5};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
GEO
# (tests/data/cad/flange-revolved.step is that flange, without its sizes, written by Gmsh's
# OpenCASCADE as STEP.)
# Several volumes extruded from one section: examples/composite-plate.geo's four faces (matrix in
# two fragments, inclusion, strip) extruded by 2 (BooleanFragments' faces, OpenCASCADE volumes
# sharing their side faces): the caps are meshed together, each volume swept, the hexes joined
# conformingly (the written surface is the outer boundary; interface quads stay as elements).
grep -v '^Physical' "$src/examples/composite-plate.geo" >composite-block.geo
cat >>composite-block.geo <<'GEO'
Extrude{0, 0, 2} { Surface{:}; }
Physical Volume("block") = {1:4};
GEO
# Volumes stacked along one sweep (a laminate: skins 0.5 and 0.3 on a core 1.0 thick, one section
# with a hole, each layer extruded from the one below): the section is meshed once and every
# layer swept through its own levels; the caps between layers are shared quads.
cat >laminate.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 4, 3};
Disk(2) = {2, 1.5, 0, 0.6};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
a[] = Extrude{0, 0, 0.5} { Surface{1}; };
b[] = Extrude{0, 0, 1} { Surface{a[0]}; };
c[] = Extrude{0, 0, 0.3} { Surface{b[0]}; };
Physical Volume("core") = {b[1]};
Physical Volume("skins") = {a[1], c[1]};
GEO
# Two separate boxes (refused before 2026-12-19: "has 2 volumes"): the same section, one behind
# the other along x, so meshed as a stack with a gap.
cat >two-boxes.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {2, 0, 0, 1, 1, 1};
GEO
# The elbow's pipe at Gmsh's default sizes (no MeshSize): the thin annulus gets 18 and 12
# segments, matched to 18 and mapped (it failed before the interval matching); its chords are
# coarse, hence the volume's tolerance.
grep -v MeshSize "$src/examples/pipe-elbow.geo" >elbow-default-sizes.geo
fail=0
# name | input | ila hex arguments | expected volume | TOL | MIN | layers (- = any)
CASES=(
  "cylinder|cylinder.geo|--size-expr z<4?1.0:1.5 --smooth 20|-|0.01|0.5|7"
  "cylinder-step|$src/tests/data/cad/cylinder-r3-h8.step|--size 0.6 --smooth 20|226.19467105846511|0.01|0.5|13"
  "cylinder-step-coarse|$src/tests/data/cad/cylinder-r3-h8.step|--size 1.0|226.19467105846511|0.02|0.5|8"
  "oblique-l|oblique-l.geo||8|1e-9|0.5|7"
  "upright-plate|upright-plate.geo|--size 0.2 --smooth 10|-|0.01|0.3|4"
  "plate-tiny-hole|plate-tiny-hole.geo||299.97643805510254|0.001|0.75|-"
  "pipe-elbow|$src/examples/pipe-elbow.geo||-|0.005|0.9|37"
  "elbow-default-sizes|elbow-default-sizes.geo||-|0.06|0.9|-"
  "sector|sector.geo||28.841887|0.01|0.5|10"
  "flange|$src/examples/flange.geo||-|0.002|0.9|110"
  "torus|torus.geo|--size 0.25|-|0.02|0.8|75"
  "holed-ring|holed-ring.geo|--size 0.15|-|0.01|0.8|-"
  "shaft|shaft.geo|--size 0.15|-|0.015|0.6|24"
  "shaft-graded|shaft.geo|--size-expr z<2?0.08:0.25|-|0.015|0.75|-"
  "sphere|sphere.geo|--size 0.1|-|0.02|0.6|32"
  "cone|cone.geo|--size 0.15|-|0.02|0.25|24"
  "dome|dome.geo|--size 0.15|-|0.02|0.6|24"
  "vessel|vessel.geo|--size 0.05|-|0.005|0.7|64"
  "on-axis|on-axis.geo|--size 0.15|1.5707963267948966|0.02|0.8|6"
  "sphere-wedge|sphere-wedge.geo|--size 0.1|-|0.02|0.7|8"
  "hollow-sphere|hollow-sphere.geo|--size 0.08|-|0.01|0.6|-"
  "sphere-torus-cavity|sphere-torus-cavity.geo|--size 0.1|-|0.02|0.6|-"
  "flange-step|$src/tests/data/cad/flange-revolved.step|--size 0.2|-|0.005|0.9|-"
  "composite-block|composite-block.geo||120|1e-9|0.7|5"
  "laminate|laminate.geo|--size 0.2|19.564248|0.005|0.75|10"
  "two-boxes|two-boxes.geo|--size 0.25|2|1e-9|0.99|8"
  "revolved-270|revolved-270.geo|--size 0.2|-|0.01|0.5|35"
)
for entry in "${CASES[@]}"; do
  IFS='|' read -r name input args vol tol min layers <<<"$entry"
  # shellcheck disable=SC2086
  if ! "$ILA" hex "$input" -o "$name.msh" --write-surface "$name-surface.msh" \
    --report "$name.json" $args >"$name.txt" 2>&1; then
    echo "FAIL $name: ila hex exited non-zero:"
    cat "$name.txt"
    fail=1
    continue
  fi
  "$PY" "$MESHCHECK" "$name.msh" --boundary "$name-surface.msh" --json "$name-m.json" \
    >/dev/null 2>&1
  rc_m=$?
  "$ILA" check "$name.msh" --json "$name-c.json" >/dev/null 2>&1
  rc_c=$?
  if ! "$PY" - "$name" "$rc_m" "$rc_c" "$vol" "$tol" "$min" "$layers" <<'PYEOF'; then
import json, sys
name, rc_m, rc_c, vol, tol, min_sj, layers = sys.argv[1:]
m = json.load(open(f"{name}-m.json"))
c = json.load(open(f"{name}-c.json"))
r = json.load(open(f"{name}.json"))
errs = []
if rc_m != "0" or not m.get("valid"):
    errs.append(f"meshcheck: exit {rc_m}, problems {m.get('problems')}")
kept = m.get("boundary_quads_kept")
if not isinstance(kept, str) or kept.split("/")[0] != kept.split("/")[1]:
    errs.append(f"boundary quads kept: {kept}")
if rc_c != "0" or c.get("elements") != m.get("elements") or r["hexes"] != m.get("elements"):
    errs.append(f"hexes: report {r['hexes']}, ila check {c.get('elements')}, meshcheck {m.get('elements')}")
for s in ("min", "mean"):
    if abs(c["scaled_jacobian"][s] - m["scaled_jacobian"][s]) > 1e-6:
        errs.append(f"scaled Jacobian {s}: ila check {c['scaled_jacobian'][s]} vs meshcheck {m['scaled_jacobian'][s]}")
cad = r.get("cad") or {}
want = float(vol) if vol != "-" else cad.get("cad_volume")
if want is None:
    errs.append("no volume to compare with (the report has no cad_volume)")
elif abs(m["volume"] - want) > float(tol) * want:
    errs.append(f"volume {m['volume']!r}, CAD volume {want!r} (tolerance {tol})")
sj = m["scaled_jacobian"]["min"]
if sj < float(min_sj):
    errs.append(f"min scaled Jacobian {sj:.4f} < {min_sj}")
# A straight sweep keeps the cap's quality, times the cosine of an oblique sweep's slant.
floor = cad.get("cap_min_scaled_jacobian", 2) * cad.get("sweep_cosine", 1)
if cad.get("axis_core_radius") is None and sj < floor - 1e-6:  # (a core has curved caps)
    errs.append(f"min scaled Jacobian {sj:.4f} below the cap's times the sweep's cosine {floor:.4f}")
if layers != "-" and cad.get("layers") != int(layers):
    errs.append(f"layers {cad.get('layers')}, want {layers}")
print(f"  {name}: {m['elements']} hexes, scaled Jacobian min {sj:.3f} mean "
      f"{m['scaled_jacobian']['mean']:.3f}, volume {m['volume']:.6g}, layers {cad.get('layers')}, "
      f"boundary kept {kept}")
for e in errs:
    print(f"FAIL {name}: {e}")
sys.exit(1 if errs else 0)
PYEOF
    fail=1
  fi
done

# Physical names: the CAD groups name the boundary faces and the volume in the output.
for want in '"steel"' '"wall"' '"bottom"' '"top"'; do
  grep -q "$want" cylinder.msh || { echo "FAIL cylinder: physical name $want missing"; fail=1; }
done
grep -q '"block"' composite-block.msh || { echo "FAIL composite-block: physical name block missing"; fail=1; }
for want in '"core"' '"skins"'; do
  grep -q "$want" laminate.msh || { echo "FAIL laminate: physical name $want missing"; fail=1; }
done
grep -q "4 volumes extruded from one section" composite-block.txt ||
  { echo "FAIL composite-block: not meshed as 4 volumes of one section"; fail=1; }
for want in '"pipe"' '"wall"' '"inlet"' '"outlet"'; do
  grep -q "$want" pipe-elbow.msh || { echo "FAIL pipe-elbow: physical name $want missing"; fail=1; }
done
# The revolution is reported as one, about the file's axis.
if ! "$PY" - <<'PYEOF'; then
import json
c = json.load(open("pipe-elbow.json"))["cad"]
ok = (c["kind"] == "revolution" and abs(c["angle_degrees"] - 90) < 1e-9
      and abs(abs(c["axis"][1]) - 1) < 1e-12 and abs(c["axis_point"][0] + 3) < 1e-9)
print(f"  pipe-elbow: {c['kind']} by {c['angle_degrees']:g} degrees about {c['axis']}")
# Physical groups: "wall" = {out[2], out[3]} (two CAD faces) is one group, written once.
import meshio, numpy as np
m = meshio.read("pipe-elbow.msh")
tags = sorted({int(t) for b, blk in enumerate(m.cells) if blk.type == "quad"
               for t in m.cell_data["gmsh:physical"][b]})
names = {k: int(v[0]) for k, v in m.field_data.items()}
print(f"  pipe-elbow groups: {names}, quad tags {tags}")
ok = ok and sorted(names) == ["inlet", "outlet", "pipe", "wall"] and tags == sorted(
    names[k] for k in ("inlet", "outlet", "wall"))
raise SystemExit(0 if ok else 1)
PYEOF
  echo "FAIL pipe-elbow: not reported as a revolution by 90 degrees about x = -3, or its physical groups are not the file's"
  fail=1
fi
# The graded size: the side's layers are ~1.0 high below z = 4 and ~1.5 above.
if ! "$PY" - <<'PYEOF'; then
import meshio, numpy as np
m = meshio.read("cylinder-surface.msh")
z = np.unique(np.round(m.points[:, 2], 9))  # the levels (every node lies on one)
dz = np.diff(z)
low, high = dz[z[1:] <= 4 + 1e-9], dz[z[:-1] >= 4 - 1e-9]
print(f"  cylinder layers: {np.round(dz, 3).tolist()}")
ok = len(low) and len(high) and abs(low.mean() - 1.0) < 0.2 and abs(high.mean() - 1.5) < 0.25
raise SystemExit(0 if ok else 1)
PYEOF
  echo "FAIL cylinder: the layers do not follow the size expression"
  fail=1
fi

# The core and the ring of a solid of revolution are one volume: the cut is inside.
grep -q "core 2 about the axis" vessel.txt ||
  { echo "FAIL vessel: not meshed with a core in each head"; fail=1; }
grep -q "core about the axis (radius" shaft.txt ||
  { echo "FAIL shaft: not meshed as a core about the axis and a ring"; fail=1; }
grep -q '"shaft"' shaft.msh || { echo "FAIL shaft: physical name shaft missing"; fail=1; }
"$PY" - <<'PYEOF' || { echo "FAIL shaft: not one volume with a closed outer boundary"; fail=1; }
import json
r = json.load(open("shaft.json"))
m = json.load(open("shaft-m.json"))
print(f"  shaft: {r['strategy']}")
raise SystemExit(0 if r["cad"]["volumes"] == 1 and r["boundary_quads"] == m["boundary_quads"] else 1)
PYEOF

# Inputs that are not one extruded solid: exit 2, one line naming the file and the reason.
# A triangle revolved about one of its vertices: the profile touches the axis at a point.
cat >apex.geo <<'GEO'
SetFactory("OpenCASCADE");
Point(1) = {0, 0, 1}; Point(2) = {1, 0, 0}; Point(3) = {1, 0, 2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1:3}; Plane Surface(1) = {1};
Extrude{ {0, 0, 1}, {0, 0, 0}, 2*Pi } { Surface{1}; }
GEO
cat >box-and-cylinder.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Cylinder(2) = {3, 0, 0, 0, 1, 0, 0.5};
GEO
cat >grooved.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 2, 2};
Box(2) = {-0.1, 0.8, 0.8, 0.3, 0.4, 0.4};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
GEO
# A box with a spherical dimple: no sweep, no polycube, no prisms along an axis.
cat >dimpled.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 2, 1};
Sphere(2) = {1, 1, 1.3, 0.5};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
GEO
cat >flat.geo <<'GEO'
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
GEO
# A triangle revolved by 90 degrees about one of its vertices: the cap touches the axis at a
# point, where the sweep would be degenerate.
cat >apex-sector.geo <<'GEO'
SetFactory("OpenCASCADE");
Point(1) = {0, 0, 1}; Point(2) = {1, 0, 0}; Point(3) = {1, 0, 2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1:3}; Plane Surface(1) = {1};
Extrude{ {0, 0, 1}, {0, 0, 0}, Pi/2 } { Surface{1}; }
GEO
# file | exit code | words the message must hold
BAD=(
  "box-and-cylinder.geo|2|ila: error: box-and-cylinder.geo: .*not extruded by one translation from one plane"
  "flat.geo|2|ila: error: flat.geo: has no volume"
  # Solids that are no sweep take the general route (their boundary meshed face by face, then
  # the general front); where no strategy fills it keeping its quads: exit 1 with both reasons.
  # A triangle turned about its vertex: the solid is pinched there (its surface not manifold).
  "apex.geo|2|ila: error: apex.geo: .*its profile meets the axis at 1 point,"
  "apex-sector.geo|1|ila: meshing failed: apex-sector.geo: .*touches the revolution axis at a point.*so its boundary was meshed face by face"
  "dimpled.geo|1|ila: meshing failed: dimpled.geo: the solid is not an extrusion.*so its boundary was meshed face by face (.* quads), and: .*--allow-boundary-change would finish it"
)
for entry in "${BAD[@]}"; do
  IFS='|' read -r file want words <<<"$entry"
  "$ILA" hex "$file" -o bad.msh >bad.txt 2>&1
  rc=$?
  lines=$(wc -l <bad.txt)
  if [ "$rc" != "$want" ] || [ "$lines" != 1 ] || ! grep -q "^$words" bad.txt || [ -e bad.msh ]; then
    echo "FAIL $file: want exit $want and one line with '$words', got exit $rc:"
    cat bad.txt
    fail=1
  else
    echo "  $file: $(cut -c1-200 bad.txt)"
  fi
done

# A size <= 0 where a solid that is no sweep lies: its own message (not the sweep readers'
# refusal), on the layered route (drilled.geo, written below) and the face-by-face one.
cat >drilled.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 2, 2};
Cylinder(2) = {1, 1, 1.2, 0, 0, 1, 0.4};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
GEO
for file in drilled.geo dimpled.geo; do
  "$ILA" hex "$file" -o bad.msh --size-expr "x - 5" >bad.txt 2>&1
  rc=$?
  if [ "$rc" != 2 ] || [ "$(wc -l <bad.txt)" != 1 ] || [ -e bad.msh ] ||
    ! grep -q '^ila: error: --size-expr "x - 5": size field is -5 at' bad.txt; then
    echo "FAIL $file --size-expr 'x - 5': want exit 2 and the size's message, got exit $rc:"
    cat bad.txt
    fail=1
  fi
done

# Size rules name surfaces of a quad mesh: refused for CAD input on either route (a sweep or
# not), exit 2, one line.
echo '{"size": {"base": 1.0, "rules": [{"curve": 1, "value": 0.3, "distance": 1.0}]}}' >rules.json
for file in grooved.geo box-and-cylinder.geo; do
  "$ILA" hex "$file" -o bad.msh --fields rules.json >bad.txt 2>&1
  rc=$?
  if [ "$rc" != 2 ] || [ "$(wc -l <bad.txt)" != 1 ] ||
    ! grep -q "^ila: error: rules.json: size rules refer to surfaces of a quad mesh" bad.txt; then
    echo "FAIL $file --fields rules.json: want exit 2 and the rules refusal, got exit $rc:"
    cat bad.txt
    fail=1
  fi
done

# The general route to the end (--allow-boundary-change): a bracket (an L of two boxes, a hole
# through each leg, across each other) is no sweep. Its boundary is meshed face by face (its 8
# planar faces mapped where they have four sides, else by 2-D ILA; Gmsh's quads on the 2 holes), checked closed and even by
# meshcheck; the last resort fills it (tets split into hexes, each quad into 6), valid, with the
# CAD volume within 1 % (the holes' chords).
cat >bracket.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 2, 1};
Box(2) = {0, 0, 0, 1, 2, 3};
BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Cylinder(3) = {2.5, 1, -1, 0, 0, 3, 0.5};
Cylinder(4) = {-1, 1, 2, 3, 0, 0, 0.4};
BooleanDifference{ Volume{1}; Delete; }{ Volume{3}; Volume{4}; Delete; }
Physical Volume("bracket") = {1};
GEO
if "$ILA" hex bracket.geo -o bracket.msh --size 0.5 --write-surface bracket-s.msh \
  --report bracket.json --allow-boundary-change >bracket.txt 2>&1 &&
  "$MESHCHECK" bracket-s.msh --json bracket-s.check.json >/dev/null &&
  "$MESHCHECK" bracket.msh --json bracket.check.json >/dev/null; then
  "$PY" - <<'PYEOF' || { echo "FAIL bracket: general route"; cat bracket.txt; fail=1; }
import json
r = json.load(open("bracket.json"))
s = json.load(open("bracket-s.check.json"))
h = json.load(open("bracket.check.json"))
c = r["cad"]
print(f"  bracket: surface {c['surface_quads']} quads ({c['planar_faces_ila']} planar faces by "
      f"ILA, {c['planar_faces_mapped']} mapped, {c['curved_faces']} curved), hexes {r['hexes']}, min {h['scaled_jacobian']['min']:.3f}")
ok = (c["kind"] == "general" and c["planar_faces_ila"] + c["planar_faces_mapped"] == 8
      and c["curved_faces"] == 2
      and s["valid"] and s["quads"] == c["surface_quads"] and s["quads"] % 2 == 0
      and abs(s["enclosed_volume"] - c["cad_volume"]) < 0.01 * c["cad_volume"]
      and h["valid"] and h["inverted"] == 0 and h["elements"] == r["hexes"] and r["boundary_changed_quads"] == s["quads"]
      and abs(r["quality"]["volume"] - c["cad_volume"]) < 0.01 * c["cad_volume"])
raise SystemExit(0 if ok else 1)
PYEOF
  grep -q '"bracket"' bracket.msh || { echo "FAIL bracket: physical name missing"; fail=1; }
else
  echo "FAIL bracket: exit $?"
  cat bracket.txt
  fail=1
fi

# Logical cubes that are no sweep (six faces of four curves): the curves' counts are matched
# family by family, the planar faces mapped (transfinite interpolation), the curved ones made
# structured by Gmsh, and the surface is filled as a structured block. A square frustum (volume
# 7/3 exactly, min 0.816: its slanted faces' corners) and a twisted block (a loft of a square
# and the same square turned by 30 degrees: ruled faces), against the CAD volume.
cat >frustum.geo <<'GEO'
Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 2, 0}; Point(4) = {0, 2, 0};
Point(5) = {0.5, 0.5, 1}; Point(6) = {1.5, 0.5, 1}; Point(7) = {1.5, 1.5, 1}; Point(8) = {0.5, 1.5, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Line(9) = {1, 5}; Line(10) = {2, 6}; Line(11) = {3, 7}; Line(12) = {4, 8};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(2) = {2};
Curve Loop(3) = {1, 10, -5, -9}; Plane Surface(3) = {3};
Curve Loop(4) = {2, 11, -6, -10}; Plane Surface(4) = {4};
Curve Loop(5) = {3, 12, -7, -11}; Plane Surface(5) = {5};
Curve Loop(6) = {4, 9, -8, -12}; Plane Surface(6) = {6};
Surface Loop(1) = {1, 2, 3, 4, 5, 6}; Volume(1) = {1};
GEO
cat >twisted-block.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {-1, -1, 0, 2, 2};
Rectangle(2) = {-1, -1, 2, 2, 2};
Rotate{ {0, 0, 1}, {0, 0, 2}, Pi/6 } { Surface{2}; }
Curve Loop(10) = {1, 2, 3, 4};
Curve Loop(11) = {5, 6, 7, 8};
ThruSections(1) = {10, 11};
Delete{ Surface{1, 2}; }
GEO
# Solids of two shells that are no sweep, each shell a logical cube or a whole sphere: the
# cavity's curve counts are matched to the outer cube's family by family (paired by direction),
# a sphere gets the other shell's grid projected from its centre (at the arc step of Gmsh's 1-D
# mesh on it), and the two shells, now one grid, are filled by the two-shell sweep keeping every
# quad (all of them exit 1 before: e.g. 270 quads on the inner shell against 1536 on the outer).
cat >box-turned-cavity.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 4, 4};
Box(2) = {1.25, 1.25, 1.25, 1.5, 1.5, 1.5};
Rotate {{0, 0, 1}, {2, 2, 2}, Pi/9} { Volume{2}; }
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
GEO
cat >box-box-cavity.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 4, 4};
Box(2) = {1, 1, 1, 2, 2, 2};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
GEO
# Polycubes (every face planar and facing along three orthogonal axes): their faces meshed on
# one grid, filled by the grid fill with boxes (scaled Jacobian 1), the CAD volume exactly.
cat >box-box-off-centre.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
Box(2) = {1, 0.8, 0.5, 1.3, 1, 0.7};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
GEO
cat >box-two-cavities.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 5, 4, 3};
Box(2) = {0.5, 0.5, 0.5, 1.5, 1, 1};
Box(3) = {3, 2, 1.2, 1.2, 1.1, 1.3};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
GEO
cat >stepped-block.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 3, 1};
Box(2) = {0, 0, 1, 2, 2, 1};
Box(3) = {0, 0, 2, 1, 1, 1};
Box(4) = {2.5, 0, 0, 0.5, 3, 2.2};
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
GEO
cat >turned-pocketed-block.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
Box(2) = {1, 1, -1, 1, 1, 4};
Box(3) = {2.5, -1, 0.5, 1, 2.5, 1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Rotate {{1, 1, 0}, {0, 0, 0}, 0.4} { Volume{4}; }
GEO
# Several polycube volumes (a chip package: substrate, die, mould; no single sweep takes the
# three): every face on the model's one grid, each volume filled on it, joined conformingly.
cat >chip-package.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 10, 10, 1};
Box(2) = {3, 3, 1, 4, 4, 0.5};
Box(3) = {0, 0, 1, 10, 10, 1.5};
BooleanFragments{ Volume{1, 2, 3}; Delete; }{}
GEO
cat >box-sphere-cavity.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 4, 4};
Sphere(2) = {2, 2, 2, 1};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
GEO
cat >box-sphere-off-centre.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 5, 4, 3};
Sphere(2) = {2, 1.6, 1.4, 0.9};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
GEO
# An extruded hexagon with an off-centre spherical void: its faces by 2-D ILA and mapped, the
# sphere projected from them (the outer shell is star-shaped about its centre).
cat >prism-sphere-void.geo <<'GEO'
SetFactory("OpenCASCADE");
For i In {0:5}
  Point(i + 1) = {2 * Cos(i * Pi / 3), 2 * Sin(i * Pi / 3), 0};
EndFor
For i In {0:5}
  Line(i + 1) = {i + 1, (i + 1) % 6 + 1};
EndFor
Curve Loop(1) = {1:6}; Plane Surface(1) = {1};
e[] = Extrude{0, 0, 3}{ Surface{1}; };
Sphere(10) = {0.2, -0.1, 1.6, 0.8};
BooleanDifference{ Volume{e[1]}; Delete; }{ Volume{10}; Delete; }
GEO
cat >ball-box-cavity.geo <<'GEO'
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 3};
Box(2) = {-1, -1, -1, 2, 2, 2};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
GEO
# name | file | size | mapped planar faces | min scaled Jacobian | volume[:relative tolerance]
# (0: the CAD's, default tolerance 0.2 %) | spheres projected | strategy's first word
CUBES=(
  "frustum|frustum.geo|0.2|6|0.81|2.3333333333333|0|directional"
  "twisted-block|twisted-block.geo|0.25|2|0.93|0|0|-"
  "box-box-cavity|box-box-cavity.geo|0.5|0|0.999999|56|0|grid"
  "box-box-off-centre|box-box-off-centre.geo|0.25|0|0.999999|0:1e-9|0|grid"
  "box-two-cavities|box-two-cavities.geo|0.2|0|0.999999|0:1e-9|0|grid"
  "chip-package|chip-package.geo|0.5|0|0.999999|250|0|-"
  "grooved|grooved.geo|0.25|0|0.999999|7.968|0|grid"
  "stepped-block|stepped-block.geo|0.2|0|0.999999|15.8|0|grid"
  "turned-pocketed-block|turned-pocketed-block.geo|0.2|0|0.999999|20.5|0|grid"
  "box-sphere-cavity|box-sphere-cavity.geo|0.5|6|0.57|0|1|two-shell"
  "box-sphere-off-centre|box-sphere-off-centre.geo|0.4|6|0.48|0|1|two-shell"
  "prism-sphere-void|prism-sphere-void.geo|0.25|6|0.55|0|1|two-shell"
  "ball-box-cavity|ball-box-cavity.geo|0.6|6|0.57|0:0.025|1|two-shell"
)
for entry in "${CUBES[@]}"; do
  IFS='|' read -r name file size mapped min vol spheres strategy <<<"$entry"
  if "$ILA" hex "$file" -o "$name.msh" --size "$size" --write-surface "$name-s.msh" \
    --report "$name.json" >"$name.txt" 2>&1 &&
    "$MESHCHECK" "$name.msh" --boundary "$name-s.msh" --json "$name.check.json" >/dev/null; then
    NAME=$name MAPPED=$mapped MIN=$min VOL=$vol SPHERES=$spheres STRATEGY=$strategy \
      "$PY" - <<'PYEOF' ||
import json, os
name = os.environ["NAME"]
r = json.load(open(f"{name}.json"))
h = json.load(open(f"{name}.check.json"))
c = r["cad"]
vol, _, vol_tol = os.environ["VOL"].partition(":")
want = float(vol) or c["cad_volume"]
tol = float(vol_tol) if vol_tol else 1e-9 if float(vol) else 2e-3
print(f"  {name}: {r['strategy']}; {r['hexes']} hexes, min {h['scaled_jacobian']['min']:.3f}, "
      f"volume {h['volume']:.6g} (want {want:.6g}), {c['planar_faces_mapped']} faces mapped, "
      f"{c['spheres_projected']} spheres projected")
if name == "chip-package":  # three volumes, 17 faces on one grid, hexes of each volume's tag
  if c["volumes"] != 3 or c["grid_faces"] != 17:
    raise SystemExit(f"volumes {c['volumes']}, grid faces {c['grid_faces']}")
ok = (c["kind"] == "general" and c["planar_faces_mapped"] == int(os.environ["MAPPED"])
      and c["spheres_projected"] == int(os.environ["SPHERES"])
      and os.environ["STRATEGY"] in ("-", r["strategy"].split()[0])
      and h["valid"] and h["elements"] == r["hexes"] and r["boundary_changed_quads"] == 0
      and h["scaled_jacobian"]["min"] >= float(os.environ["MIN"])
      and abs(h["volume"] - want) <= tol * want)
raise SystemExit(0 if ok else 1)
PYEOF
      { echo "FAIL $name: logical cube, two shells or polycube"; cat "$name.txt"; fail=1; }
  else
    echo "FAIL $name: exit $? or invalid"
    cat "$name.txt"
    fail=1
  fi
done
# Solids made of prisms along one axis (no sweep, no polycube): a box with a blind drilled hole,
# a plate with a boss, two through holes and a blind hole in the boss, a block with a
# counterbored hole and a step; and random blocks with 1-3 blind or through holes from either
# side, bosses and pockets. Their plan (the overlay of the level faces' outlines) is meshed by
# 2-D ILA, each plan face swept between the levels where it is inside the solid, the prisms
# joined with their shared quads dropped: every quad of the written surface kept, valid, the CAD
# volume up to the circles' chords. (drilled.geo is written above.)
cat >boss-plate.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 0.6};
Cylinder(2) = {2, 1.5, 0.6, 0, 0, 0.8, 0.7};
Cylinder(3) = {0.6, 0.6, -1, 0, 0, 3, 0.25};
Cylinder(4) = {3.4, 2.4, -1, 0, 0, 3, 0.25};
Cylinder(5) = {2, 1.5, 0.3, 0, 0, 2, 0.35};
BooleanUnion(10) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
BooleanDifference(11) = { Volume{10}; Delete; }{ Volume{3, 4, 5}; Delete; };
GEO
cat >counterbore.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 3, 3, 1.5};
Cylinder(2) = {1.5, 1.5, -1, 0, 0, 3, 0.3};
Cylinder(3) = {1.5, 1.5, 1.0, 0, 0, 1, 0.6};
Box(4) = {-0.5, 2.2, 1.1, 4, 1, 1};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
GEO
"$PY" - <<'PYEOF'
import random
random.seed(20261222)
for t in range(4):
    lx, ly, lz = 3 + random.random(), 2 + random.random(), 1 + random.random()
    geo = ['SetFactory("OpenCASCADE");', f"Box(1) = {{0, 0, 0, {lx}, {ly}, {lz}}};"]
    tools, adds = [], []
    for k in range(1 + t % 3):
        r = 0.2 + 0.15 * random.random()
        x, y = r + 0.2 + (lx - 2 * r - 0.4) * (k + 0.5) / 3, r + 0.2 + (ly - 2 * r - 0.4) * random.random()
        depth = lz * (0.3 + 0.5 * random.random())
        z0 = lz - depth if random.random() < 0.5 else -1
        geo.append(f"Cylinder({k + 2}) = {{{x}, {y}, {z0}, 0, 0, {depth + 1 if z0 < 0 else lz}, {r}}};")
        tools.append(k + 2)
    geo.append(f"Box(8) = {{0.3, 0.3, {lz}, 0.8, 0.6, {0.3 + 0.4 * random.random()}}};")
    geo.append("BooleanUnion(9) = { Volume{1}; Delete; }{ Volume{8}; Delete; };")
    geo.append("BooleanDifference(10) = { Volume{9}; Delete; }{ Volume{%s}; Delete; };"
               % ", ".join(map(str, tools)))
    open(f"layered-{t}.geo", "w").write("\n".join(geo) + "\n")
PYEOF
# name | size | min scaled Jacobian
# (The box with a box cavity turned by 20 degrees about z is prisms along z too: 0.757, where its
# two-shell sweep gave 0.299.)
LAYERED=("drilled|0.2|0.6" "boss-plate|0.15|0.7" "counterbore|0.15|0.7"
  "box-turned-cavity|0.4|0.7" "layered-0|0.2|0.45" "layered-1|0.2|0.45" "layered-2|0.2|0.45"
  "layered-3|0.2|0.45")
for entry in "${LAYERED[@]}"; do
  IFS='|' read -r name size min <<<"$entry"
  if "$ILA" hex "$name.geo" -o "$name.msh" --size "$size" --write-surface "$name-s.msh" \
    --report "$name.json" >"$name.txt" 2>&1 &&
    "$MESHCHECK" "$name.msh" --boundary "$name-s.msh" --json "$name.check.json" >/dev/null; then
    NAME=$name MIN=$min "$PY" - <<'PYEOF' ||
import json, os
name = os.environ["NAME"]
r = json.load(open(f"{name}.json"))
h = json.load(open(f"{name}.check.json"))
c = r["cad"]
print(f"  {name}: {r['strategy']}; {r['hexes']} hexes, min {h['scaled_jacobian']['min']:.3f}, "
      f"volume {h['volume']:.6g} (CAD {c['cad_volume']:.6g})")
ok = (c["kind"] == "layered" and h["valid"] and h["elements"] == r["hexes"]
      and r["boundary_changed_quads"] == 0
      and h["scaled_jacobian"]["min"] >= float(os.environ["MIN"])
      and abs(h["volume"] - c["cad_volume"]) <= 0.005 * c["cad_volume"])
raise SystemExit(0 if ok else 1)
PYEOF
      { echo "FAIL $name: layered"; cat "$name.txt"; fail=1; }
  else
    echo "FAIL $name: exit $? or invalid"
    cat "$name.txt"
    fail=1
  fi
done
exit $fail
