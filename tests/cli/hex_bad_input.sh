#!/usr/bin/env bash
# `ila hex` on bad and unsupported surfaces, generated here as tiny OBJ files:
#   - invalid input (open, non-manifold edge / vertex, degenerate
#     quad, odd quad count, self-intersection, a hex mesh, a bad output name): exit 2, one line
#     "ila: error: FILE: problem" naming the file, no output file;
#   - an inward surface and one with a quad reversed: exit 0 with a one-line warning each, and
#     the mesh is valid;
#   - `ila extrude-surface --revolve-axis` with bad arguments: exit 2, one line;
#   - a rhombic dodecahedron (no sweep, no logical cube): exit 0, filled by the element-by-element
#     front, refereed by meshcheck --boundary;
#   - surfaces no strategy handles (Schneiders' pyramid, three shells, rings whose meridians
#     differ in edge count or are odd) and a prism whose target cap does not match its source cap:
#     exit 1, one line "ila: meshing failed: ...", no output file,
#     --dump-on-failure writes the front.
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${MESHCHECK:?}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}
rm -rf "$ILA_TMP"
mkdir -p "$ILA_TMP"
cd "$ILA_TMP" || exit 1

"$PY" - <<'PYEOF'
import math

def box(lo, hi, n, inward=False, nodes=None, quads=None):
    """Quads of the box [lo, hi] with n x n quads per face, nodes shared (appended to nodes)."""
    index = {}
    def node(c):
        if c not in index:
            index[c] = len(nodes)
            nodes.append(tuple(lo[a] + (hi[a] - lo[a]) * c[a] / n for a in range(3)))
        return index[c]
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, n):
            for a in range(n):
                for b in range(n):
                    def p(da, db):
                        c = [0, 0, 0]
                        c[axis], c[u], c[v] = side, a + da, b + db
                        return node(tuple(c))
                    q = [p(0, 0), p(1, 0), p(1, 1), p(0, 1)]
                    if (side == 0) != inward:
                        q.reverse()
                    quads.append(q)

def write(name, nodes, quads):
    with open(name, "w") as f:
        for x in nodes:
            f.write("v %.17g %.17g %.17g\n" % x)
        for q in quads:
            f.write("f %s\n" % " ".join(str(k + 1) for k in q))

def merged(*boxes):
    nodes, quads, at = [], [], {}
    for b in boxes:
        bn, bq = [], []
        box(*b, nodes=bn, quads=bq)
        ren = []
        for x in bn:
            key = tuple(round(c, 12) for c in x)
            if key not in at:
                at[key] = len(nodes)
                nodes.append(x)
            ren.append(at[key])
        quads += [[ren[k] for k in q] for q in bq]
    return nodes, quads

n, q = merged(((0, 0, 0), (2, 2, 2), 2))
write("good.obj", n, q)
write("open.obj", n, q[:-2])
write("flipped-one.obj", n, q[:3] + [q[3][::-1]] + q[4:])
write("inward.obj", n, [x[::-1] for x in q])
dn = list(n); dn[q[0][1]] = dn[q[0][0]]
write("degenerate.obj", dn, q)
write("nonmanifold-edge.obj", *merged(((0, 0, 0), (1, 1, 1), 1), ((1, 1, 0), (2, 2, 1), 1)))
write("nonmanifold-vertex.obj", *merged(((0, 0, 0), (1, 1, 1), 1), ((1, 1, 1), (2, 2, 2), 1)))
write("self-intersecting.obj", *merged(((0, 0, 0), (2, 2, 2), 2), ((1.1, 1.1, 0.7), (3.1, 3.1, 2.7), 2)))
# Odd: a unit cube whose top face is split in two by a node near its diagonal (7 quads).
n1, q1 = merged(((0, 0, 0), (1, 1, 1), 1))
top = [k for k in q1 if all(n1[v][2] == 1 for v in k)][0]
q1.remove(top)
a, b, c, d = top
n1.append((0.5, 0.45, 1)) if n1[b][0] == 1 and n1[b][1] == 0 else n1.append((0.45, 0.5, 1))
p = len(n1) - 1
q1 += [[a, b, c, p], [a, p, c, d]]
write("odd.obj", n1, q1)
# A rhombic dodecahedron (12 rhombi; no sweep, not a logical cube, no inward layer): the
# element-by-element front fills it (four rhombohedra).
ax = [(2, 0, 0), (-2, 0, 0), (0, 2, 0), (0, -2, 0), (0, 0, 2), (0, 0, -2)]
cu = [(x, y, z) for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)]
nr, qr = [tuple(map(float, p)) for p in ax + cu], []
for a in range(6):
    for b in range(a + 1, 6):
        if a // 2 == b // 2:
            continue
        m = [(ax[a][i] + ax[b][i]) / 2 for i in range(3)]
        t = 3 - a // 2 - b // 2
        c1 = tuple(m[i] + (1 if i == t else 0) for i in range(3))
        c2 = tuple(m[i] - (1 if i == t else 0) for i in range(3))
        f = [a, 6 + cu.index(c1), b, 6 + cu.index(c2)]
        P = [nr[k] for k in f]
        d1 = [P[2][i] - P[0][i] for i in range(3)]
        d2 = [P[3][i] - P[1][i] for i in range(3)]
        nf = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]]
        if sum(nf[i] * m[i] for i in range(3)) < 0:
            f = [f[0], f[3], f[2], f[1]]
        qr.append(f)
write("rhombic-dodecahedron.obj", nr, qr)
# Unsupported: Schneiders' pyramid (the paper's Figure 12: a 2 x 2 base, 3 quads per side; its
# smallest known fill has 36 hexes) and three shells.
pn = [(i - 1.0, j - 1.0, 0.0) for i in range(3) for j in range(3)] + [(0.0, 0.0, 1.0)]
b = lambda i, j: 3 * i + j
apex = 9
cs = [(0, 0), (2, 0), (2, 2), (0, 2)]
corner = [b(*c) for c in cs]
mid = [b((cs[k][0] + cs[(k + 1) % 4][0]) // 2, (cs[k][1] + cs[(k + 1) % 4][1]) // 2) for k in range(4)]
slant, cen = [], []
for k in range(4):
    pn.append(tuple((pn[corner[k]][i] + pn[apex][i]) / 2 for i in range(3)))
    slant.append(len(pn) - 1)
for k in range(4):
    pn.append(tuple((pn[corner[k]][i] + pn[corner[(k + 1) % 4]][i] + pn[apex][i]) / 3 for i in range(3)))
    cen.append(len(pn) - 1)
pq = [[b(i, j), b(i + 1, j), b(i + 1, j + 1), b(i, j + 1)] for i in range(2) for j in range(2)]
for k in range(4):
    l = (k + 1) % 4
    pq += [[corner[k], mid[k], cen[k], slant[k]], [mid[k], corner[l], slant[l], cen[k]],
           [cen[k], slant[l], apex, slant[k]]]
for i, f in enumerate(pq):
    p = [pn[v] for v in f]
    d1 = [p[2][a] - p[0][a] for a in range(3)]
    d2 = [p[3][a] - p[1][a] for a in range(3)]
    nf = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]]
    c = [sum(q[a] for q in p) / 4 for a in range(3)]
    if nf[0] * c[0] + nf[1] * c[1] + nf[2] * (c[2] - 0.25) < 0:
        pq[i] = [f[0], f[3], f[2], f[1]]
write("schneiders-pyramid.obj", pn, pq)
n3, q3 = [], []
box((0, 0, 0), (6, 6, 6), 2, nodes=n3, quads=q3)
box((1, 1, 1), (2, 2, 2), 2, inward=True, nodes=n3, quads=q3)
box((3, 3, 3), (5, 5, 5), 2, inward=True, nodes=n3, quads=q3)
write("three-shells.obj", n3, q3)
n4, q4 = [], []
box((0, 0, 0), (6, 6, 6), 2, nodes=n4, quads=q4)
box((2, 2, 2), (4, 4, 4), 1, inward=True, nodes=n4, quads=q4)
write("cavity-other-topology.obj", n4, q4)
# Octagonal prism whose top cap (a trapezoid + 3 quads) does not match the bottom (4 kites).
oc = [(math.cos(k * math.pi / 4), math.sin(k * math.pi / 4)) for k in range(8)]
no = [(x, y, 0.0) for x, y in oc] + [(x, y, 1.0) for x, y in oc] + [(0.0, 0.0, 0.0)]
hexa = [no[8 + k] for k in (3, 4, 5, 6, 7, 0)]
no.append(tuple(sum(p[i] for p in hexa) / 6 for i in range(3)))
B, T, C, U = list(range(8)), list(range(8, 16)), 16, 17
qo = [[C, B[(i + 2) % 8], B[i + 1], B[i]] for i in range(0, 8, 2)]
qo += [[T[0], T[1], T[2], T[3]], [U, T[3], T[4], T[5]], [U, T[5], T[6], T[7]], [U, T[7], T[0], T[3]]]
qo += [[B[i], B[(i + 1) % 8], T[(i + 1) % 8], T[i]] for i in range(8)]
write("mismatched-caps.obj", no, qo)
# Rings (torus-like, genus 1) the rotational sweep refuses: meridian loops of 4, 6, 6, 6, 6, 4,
# 4, 4 edges (the 4 -> 6 slices need a fan quad: no ring of structured slices), and a torus of
# 6 slices with 5-edge meridians (an odd cross-section boundary cannot be all-quad).
def ring(counts):
    nodes, loops, quads = [], [], []
    for i, c in enumerate(counts):
        t = 2 * math.pi * i / len(counts)
        deg = [0, 90, 180, 270] if c == 4 else [0, 90, 180, 240, 270, 300] if c == 6 else \
            [360 * j / c for j in range(c)]
        loops.append([])
        for a in deg:
            ph = math.radians(a)
            rho = 3 + math.cos(ph)
            loops[-1].append(len(nodes))
            nodes.append((rho * math.cos(t), rho * math.sin(t), math.sin(ph)))
    for i in range(len(counts)):
        a, b = loops[i], loops[(i + 1) % len(counts)]
        if len(a) == len(b):
            quads += [[a[j], b[j], b[(j + 1) % len(a)], a[(j + 1) % len(a)]] for j in range(len(a))]
            continue
        lo, hi, rev = (a, b, False) if len(a) == 4 else (b, a, True)
        tq = [[lo[0], hi[0], hi[1], lo[1]], [lo[1], hi[1], hi[2], lo[2]], [lo[2], hi[2], hi[3], lo[3]],
              [lo[3], hi[3], hi[4], hi[5]], [lo[3], hi[5], hi[0], lo[0]]]
        quads += [[x[0], x[3], x[2], x[1]] if rev else x for x in tq]
    return nodes, quads
write("ring-mixed-meridians.obj", *ring([4, 6, 6, 6, 6, 4, 4, 4]))
write("ring-odd-meridians.obj", *ring([5] * 6))
PYEOF
# Mixed elements: a closed surface of 4 triangles (a tetrahedron's boundary) and one stray quad.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 5 5 5\nv 6 5 5\nv 6 6 5\nv 5 6 5\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\nf 5 6 7 8\n' >mixed.obj
"$ILA" hex good.obj -o good-hex.vtu -q || { echo "FAIL: good.obj does not mesh"; exit 1; }

fail=0
# file | wanted exit | message part | extra arguments
CASES=(
  "open.obj|2|surface is not closed: 6 edges are used by one quad only|"
  "nonmanifold-edge.obj|2|edges are used by more than two quads|"
  "nonmanifold-vertex.obj|2|vertices where separate sheets touch|"
  "degenerate.obj|2|is degenerate|"
  "odd.obj|2|odd number of quads (7)|"
  "mixed.obj|2|contains 4 faces with 3 vertices|"
  "self-intersecting.obj|2|intersects itself|"
  "good-hex.vtu|2|is a hex mesh|"
  "good.obj|2|unknown hex mesh extension|-o out.obj"
  "schneiders-pyramid.obj|1|element-by-element front: no front face can make a valid hex|--dump-on-failure dump-pyr"
  "three-shells.obj|1|handles bodies of one shell only|"
  "cavity-other-topology.obj|1|inner shell has 6 quads, outer shell 24|"
  "mismatched-caps.obj|1|does not match the source cap|--dump-on-failure dump-caps"
  "ring-mixed-meridians.obj|1|no sweep direction found|"
  "ring-odd-meridians.obj|1|meridians have 5 edges|"
)
for entry in "${CASES[@]}"; do
  IFS='|' read -r file want msg extra <<<"$entry"
  rm -f out.vtu out.obj
  # shellcheck disable=SC2086
  set -- $extra
  [ "${1:-}" = -o ] || set -- -o out.vtu "$@"
  timeout 60 "$ILA" hex "$file" "$@" >stdout.txt 2>stderr.txt
  rc=$?
  problems=()
  [ "$rc" = "$want" ] || problems+=("exit $rc, wanted $want")
  lines=$(grep -vc "^ila: state written" stderr.txt)
  [ "$lines" = 1 ] || problems+=("stderr has $lines lines, wanted 1")
  prefix="ila: error: "
  [ "$want" = 1 ] && prefix="ila: meshing failed: "
  grep -q "^$prefix" stderr.txt || problems+=("stderr does not start with '$prefix'")
  grep -qF -- "$msg" stderr.txt || problems+=("stderr lacks: $msg")
  [ "${extra:0:2}" != "-o" ] && ! grep -qF "$file: " stderr.txt && problems+=("message does not name $file")
  [ -e out.vtu ] || [ -e out.obj ] && problems+=("output file written")
  case $extra in *dump-on-failure*)
    d=${extra##* }
    [ -f "$d/front.vtu" ] || problems+=("no $d/front.vtu") ;;
  esac
  if ((${#problems[@]})); then
    echo "FAIL $file"
    for p in "${problems[@]}"; do echo "     $p"; done
    sed 's/^/     stderr: /' stderr.txt
    fail=1
  else
    echo "ok   $file -> $rc: $(grep -v "^ila: state written" stderr.txt)"
  fi
done

# ila extrude-surface --revolve-axis on bad arguments: exit 2 with one line each, no output.
printf 'v 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nf 1 2 3 4\n' >square.obj
REVOLVE=(
  "--revolve-axis 1.5|the mesh touches or crosses the axis"
  "--revolve-axis 0 --angle 400|--angle: must be in (0, 360] degrees, got 400"
  "--revolve-axis 0 --slices 2|--slices: must be >= 3 for this angle, got 2"
  "--revolve-axis 0 --height 2|--height excludes --revolve-axis"
  "--angle 90|--angle requires --revolve-axis"
)
for entry in "${REVOLVE[@]}"; do
  IFS='|' read -r args msg <<<"$entry"
  rm -f rev.obj
  # shellcheck disable=SC2086
  "$ILA" extrude-surface square.obj -o rev.obj $args >stdout.txt 2>stderr.txt
  rc=$?
  if [ $rc != 2 ] || ! grep -qF -- "$msg" stderr.txt || [ -e rev.obj ]; then
    echo "FAIL extrude-surface $args: exit $rc"; cat stderr.txt; fail=1
  else
    echo "ok   extrude-surface $args -> 2: $(head -1 stderr.txt)"
  fi
done
# ... and on good ones: a closed ring (16 quads, no caps) and a quarter with caps (6 quads).
"$ILA" extrude-surface square.obj -o ring.obj --revolve-axis 0 --slices 4 -q &&
  "$ILA" extrude-surface square.obj -o quarter.obj --revolve-axis 0 --angle 90 --slices 1 -q &&
  [ "$(grep -c '^f ' ring.obj)" = 16 ] && [ "$(grep -c '^f ' quarter.obj)" = 6 ] &&
  "$PY" "$MESHCHECK" ring.obj >/dev/null 2>&1 && "$PY" "$MESHCHECK" quarter.obj >/dev/null 2>&1 ||
  { echo "FAIL extrude-surface --revolve-axis on a square"; fail=1; }

# --allow-boundary-change: every surface above that no strategy can fill keeping its quads
# finishes (exit 0) by the last resort, tets split into hexes. The referee must find the mesh
# valid, of the volume the input encloses (to 0.5 %: a warped quad is replaced on its two
# triangles, the coarse rings' by 0.1 %; planar quads give it exactly, HexLastResort unit
# tests), with six boundary quads per input quad - and must
# refuse it as keeping the input quads (`--boundary`): the change is real, and said on stderr
# (one warning line) and in the report. `ila check` agrees with the referee.
for file in schneiders-pyramid.obj three-shells.obj cavity-other-topology.obj mismatched-caps.obj \
  ring-mixed-meridians.obj ring-odd-meridians.obj; do
  rm -f bc.vtu bc.json
  timeout 120 "$ILA" hex "$file" -o bc.vtu --allow-boundary-change --report bc.json -q \
    2>stderr.txt
  rc=$?
  problems=()
  [ $rc = 0 ] || problems+=("exit $rc, wanted 0")
  [ "$(wc -l <stderr.txt)" = 1 ] && grep -q "^ila: warning: $file: the input quads were changed" \
    stderr.txt || problems+=("no one-line warning of the change")
  if [ $rc = 0 ]; then
    vol=$("$PY" "$MESHCHECK" "$file" | sed -n 's/^enclosed_volume: //p')
    quads=$(grep -c '^f ' "$file")
    "$PY" "$MESHCHECK" bc.vtu --json bc-check.json >bc-check.txt 2>&1 ||
      problems+=("meshcheck: $(grep -v '^ ' bc-check.txt | tail -1)")
    "$PY" - "$quads" bc.json bc-check.json "$vol" <<'PYX2' ||
import json, sys
n, vol = int(sys.argv[1]), float(sys.argv[4])
rep, chk = json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
ok = (rep["boundary_changed_quads"] == n and rep["boundary_quads"] == 6 * n and
      abs(chk["volume"] - vol) <= 5e-3 * vol and
      chk["boundary_quads"] == 6 * n and "boundary changed" in rep["strategy"] and
      rep["quality"]["valid"] and chk["scaled_jacobian"]["min"] > 0)
sys.exit(0 if ok else 1)
PYX2
      problems+=("report, volume or boundary count wrong")
    "$PY" "$MESHCHECK" bc.vtu --boundary "$file" >/dev/null 2>&1 &&
      problems+=("meshcheck --boundary accepts it: the quads were not changed")
    "$ILA" check bc.vtu >/dev/null 2>&1 || problems+=("ila check disagrees")
    cp bc.vtu "${file%.obj}-bc.vtu"  # kept for scripts/hex_pictures.sh
  fi
  if ((${#problems[@]})); then
    echo "FAIL $file --allow-boundary-change"
    for p in "${problems[@]}"; do echo "     $p"; done
    sed 's/^/     stderr: /' stderr.txt
    fail=1
  else
    echo "ok   $file --allow-boundary-change -> 0: $(grep -o '"min": [0-9.]*' bc-check.json | head -1)"
  fi
done

# The rhombic dodecahedron: filled by the element-by-element front, the input quads kept.
"$ILA" hex rhombic-dodecahedron.obj -o rd.vtu --report rd.json -q 2>stderr.txt
rc=$?
if [ $rc != 0 ] || ! grep -q "element-by-element front" rd.json ||
  ! "$PY" "$MESHCHECK" rd.vtu --boundary rhombic-dodecahedron.obj >/dev/null 2>&1; then
  echo "FAIL rhombic-dodecahedron.obj: exit $rc"; cat stderr.txt; fail=1
else
  echo "ok   rhombic-dodecahedron.obj -> 0: $(grep -o '"strategy": *"[^"]*"' rd.json)"
fi
# Inward surface: flipped with a one-line warning, then meshed.
"$ILA" hex inward.obj -o inward.vtu -q 2>stderr.txt
rc=$?
if [ $rc != 0 ] || [ "$(wc -l <stderr.txt)" != 1 ] || ! grep -q "flipped" stderr.txt ||
  ! "$PY" "$MESHCHECK" inward.vtu --boundary inward.obj >/dev/null 2>&1; then
  echo "FAIL inward.obj: exit $rc"; cat stderr.txt; fail=1
else
  echo "ok   inward.obj -> 0: $(cat stderr.txt)"
fi
# One quad reversed: made consistent with its sheet, with a one-line warning, then meshed.
"$ILA" hex flipped-one.obj -o flipped.vtu -q 2>stderr.txt
rc=$?
if [ $rc != 0 ] || [ "$(wc -l <stderr.txt)" != 1 ] ||
  ! grep -q "orientation made consistent: 1 of" stderr.txt ||
  ! "$PY" "$MESHCHECK" flipped.vtu --boundary flipped-one.obj >/dev/null 2>&1; then
  echo "FAIL flipped-one.obj: exit $rc"; cat stderr.txt; fail=1
else
  echo "ok   flipped-one.obj -> 0: $(cat stderr.txt)"
fi
exit $fail
