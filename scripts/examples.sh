#!/usr/bin/env bash
# Regenerate the meshes and pictures of the 2-D examples (docs/examples.md, README) and print
# their quality table in markdown.
#
#   scripts/examples.sh                 # uses ./build/ila; SVGs to docs/img/, meshes to out/examples/
#   ILA=path/to/ila scripts/examples.sh
#   scripts/examples.sh --update-docs   # also rewrite the table in docs/examples.md
#
# A failing example is reported in the table (and the exit status is 1); the others still run.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2
ILA=${ILA:-./build/ila}
PY=${PYTHON:-/usr/bin/python3}
update_docs=0
[ "${1:-}" = "--update-docs" ] && update_docs=1
img=docs/img
out=out/examples
polys=../shared/data/polygons
mkdir -p "$img" "$out"

# name | geometry | fields ("-" = none) | extra arguments
EXAMPLES=(
  "plate-with-hole|examples/plate-with-hole.geo|-|"
  "plate-several-holes|examples/plate-several-holes.geo|examples/plate-several-holes.fields.json|"
  "spur-gear|examples/spur-gear.json|-|"
  "l-shape-slots|examples/l-shape-slots.json|-|"
  "boundary-layer|examples/boundary-layer.json|examples/boundary-layer.fields.json|"
  "httr-block|examples/httr-block.geo|-|"
  "dude|$polys/dude.json|-|--size 6"
  "hilbert|$polys/hilbert.json|-|--size 0.5"
  "hilbert-0.25|$polys/hilbert.json|-|--size 0.25"
)

rows=$out/table.md
{
  echo "| example | nodes | quads | min SJ | mean SJ | irregular % | size within 0.7–1.4 % | time (s) | notes |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---|"
} >"$rows"
status=0
for entry in "${EXAMPLES[@]}"; do
  IFS='|' read -r name geo fields extra <<<"$entry"
  args=("$geo" -o "$out/$name.msh" --report "$out/$name.report.json" --svg "$img/$name.svg" -q)
  [ "$fields" != "-" ] && args+=(--fields "$fields")
  # shellcheck disable=SC2206
  [ -n "$extra" ] && args+=($extra)
  rm -rf "$out/$name.report.json" "$out/$name.dump" "$img/$name.svg" "$img/$name.failed.svg"
  mkdir -p "$out/$name.dump"
  args+=(--dump-on-failure "$out/$name.dump")
  if "$ILA" quad "${args[@]}" 2>"$out/$name.err"; then
    "$PY" - "$name" "$out/$name.report.json" "$img/$name.svg" >>"$rows" <<'PYEOF'
import json, os, sys
name, report, svg = sys.argv[1:]
r = json.load(open(report))
q = r["quality"]
size = q.get("size_within_0.7_1.4")
kb = os.path.getsize(svg) / 1024
print(f"| [{name}](img/{name}.svg) | {r['nodes']} | {r['elements']} | "
      f"{q['scaled_jacobian']['min']:.3f} | {q['scaled_jacobian']['mean']:.3f} | "
      f"{100 * q['irregular_interior_vertices']:.1f} | "
      f"{'-' if size is None else f'{100 * size:.1f}'} | {r['seconds']:.2f} | |")
if kb > 1536:
    print(f"warning: {svg} is {kb:.0f} KB (> 1.5 MB)", file=sys.stderr)
PYEOF
  else
    rc=$?
    msg=$(grep -v 'state written' "$out/$name.err" | tr '\n' ' ' | sed 's/|/\\|/g' | cut -c1-200)
    # The state at the failure (quads made so far) as a picture, when it was written.
    pic=$name
    [ -f "$out/$name.dump/partial.vtu" ] &&
      "$ILA" check "$out/$name.dump/partial.vtu" --svg "$img/$name.failed.svg" -q >/dev/null 2>&1
    if [ -f "$img/$name.failed.svg" ]; then
      pic="[$name](img/$name.failed.svg)"
    fi
    echo "| $pic | FAILED (exit $rc) | | | | | | | $msg |" >>"$rows"
    echo "$name: ila quad ${args[*]} exited $rc:" >&2
    cat "$out/$name.err" >&2
    status=1
  fi
done
cat "$rows"

if [ $update_docs = 1 ]; then
  "$PY" - docs/examples.md "$rows" <<'PYEOF'
import sys
doc, rows = sys.argv[1:]
text = open(doc).read()
begin, end = "<!-- table:begin -->", "<!-- table:end -->"
i, j = text.index(begin) + len(begin), text.index(end)
open(doc, "w").write(text[:i] + "\n" + open(rows).read() + text[j:])
PYEOF
  echo "docs/examples.md: table updated"
fi
exit $status
