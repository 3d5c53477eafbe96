#!/usr/bin/env bash
# scripts/render_hex.py on a small hex mesh (a coarse cylinder made with ila quad +
# extrude-surface + hex): exits 0, writes a PNG (signature checked) under 150 kB, and refuses a
# mesh without hexes. Skipped (exit 0, "SKIP") when matplotlib or meshio is missing.
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${ILA_TMP:?}"
PY=${PYTHON:-/usr/bin/python3}
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
d=$ILA_TMP
rm -rf "$d"
mkdir -p "$d"
if ! "$PY" -c "import matplotlib, meshio, numpy" 2>/dev/null; then
  echo "SKIP render_hex: matplotlib / meshio / numpy not available for $PY"
  exit 0
fi
fail=0
"$ILA" quad "$src/examples/disk.geo" --size 2 -o "$d/disk.msh" -q &&
  "$ILA" extrude-surface "$d/disk.msh" -o "$d/surf.vtu" --height 4 --layers 2 -q &&
  "$ILA" hex "$d/surf.vtu" -o "$d/hex.vtu" -q || { echo "FAIL: could not make the hex mesh"; exit 1; }
if "$PY" "$src/scripts/render_hex.py" "$d/hex.vtu" -o "$d/hex.png" --title "test" >"$d/out.txt" 2>&1; then
  sig=$(head -c 8 "$d/hex.png" | od -An -tx1 | tr -d ' \n')
  bytes=$(wc -c <"$d/hex.png")
  [ "$sig" = "89504e470d0a1a0a" ] || { echo "FAIL: $d/hex.png is not a PNG ($sig)"; fail=1; }
  [ "$bytes" -lt 153600 ] || { echo "FAIL: $d/hex.png is $bytes bytes (>= 150 kB)"; fail=1; }
  echo "  render_hex: $(cat "$d/out.txt"), $bytes bytes"
else
  echo "FAIL: render_hex.py exited non-zero"; cat "$d/out.txt"; fail=1
fi
# A surface (no hexes) is refused with a message, not a traceback.
if "$PY" "$src/scripts/render_hex.py" "$d/surf.vtu" -o "$d/none.png" >"$d/none.txt" 2>&1; then
  echo "FAIL: render_hex.py accepted a mesh without hexes"; fail=1
elif ! grep -q "no hexahedra" "$d/none.txt"; then
  echo "FAIL: unexpected message for a mesh without hexes:"; cat "$d/none.txt"; fail=1
fi
[ $fail = 0 ] && echo "render_hex: all passed"
exit $fail
