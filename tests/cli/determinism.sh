#!/usr/bin/env bash
# Same input, same output: `ila quad` must write byte-identical files (.msh and .vtu, and the SVG)
# with --threads 1 and --threads 2, and on a repeated run, for two examples (one with an aspect
# field given by rules).
set -uo pipefail
: "${ILA:?ILA must name the ila binary}" "${ILA_TMP:?}"
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
ex=$src/examples
mkdir -p "$ILA_TMP"
fail=0

CASES=(
  "plate-with-hole|$ex/plate-with-hole.geo|-"
  "boundary-layer|$ex/boundary-layer.json|$ex/boundary-layer.fields.json"
)
for entry in "${CASES[@]}"; do
  IFS='|' read -r name geo fields <<<"$entry"
  extra=()
  [ "$fields" != "-" ] && extra=(--fields "$fields")
  for ext in msh vtu; do
    for run in t1a t1b t2a t2b; do
      threads=${run:1:1}
      out=$ILA_TMP/$name.$run.$ext
      rm -f "$out" "$ILA_TMP/$name.$run.$ext.svg"
      if ! "$ILA" --threads "$threads" quad "$geo" -o "$out" --svg "$out.svg" "${extra[@]}" -q \
          >"$ILA_TMP/$name.$run.$ext.txt" 2>&1; then
        echo "FAIL $name: ila --threads $threads quad $geo -o $out ${extra[*]} failed:"
        sed 's/^/     /' "$ILA_TMP/$name.$run.$ext.txt" | tail -5
        fail=1
        continue 2
      fi
    done
    for pair in "t1a t1b repeated run, 1 thread" "t2a t2b repeated run, 2 threads" \
                "t1a t2a 1 vs 2 threads"; do
      read -r a b what <<<"$pair"
      for suffix in "" ".svg"; do
        fa=$ILA_TMP/$name.$a.$ext$suffix
        fb=$ILA_TMP/$name.$b.$ext$suffix
        if cmp -s "$fa" "$fb"; then
          echo "ok   $name .$ext$suffix: $what identical"
        else
          echo "FAIL $name .$ext$suffix: $what differ: $(cmp "$fa" "$fb" 2>&1 | head -1)"
          fail=1
        fi
      done
    done
  done
done
exit $fail
