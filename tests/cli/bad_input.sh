#!/usr/bin/env bash
# The bad-input corpus of tests/bad/cases.txt (format described there): for every case the exit
# code, a one-line message naming the file and the problem, no output file left behind, no
# hang. Also: the corpus folder itself is left untouched.
set -euo pipefail
: "${ILA:?ILA must name the ila binary}" "${ILA_TMP:?}"
src=${ILA_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
bad=$src/tests/bad
mkdir -p "$ILA_TMP"
# Sanitizer builds: leaks still fail a case, but LeakSanitizer's list of the (Gmsh) suppressions
# used must not count as extra stderr lines.
export LSAN_OPTIONS=${LSAN_OPTIONS:-print_suppressions=0}
out=$ILA_TMP/out
fail=0
n=0
before=$(ls -A "$bad" | sort)
cd "$bad"

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; printf '%s' "${s%"${s##*[![:space:]]}"}"; }

while IFS= read -r line || [ -n "$line" ]; do
  case $line in '' | '#'*) continue ;; esac
  cmd=$(trim "${line%%|*}")
  rest=${line#*|}
  want=$(trim "${rest%%|*}")
  msg=$(trim "${rest#*|}")
  n=$((n + 1))
  rm -rf "$out"
  mkdir -p "$out"
  read -ra words <<<"${cmd//\{out\}/$out}"
  input=${words[1]:-}
  msg=${msg//\{in\}/$input}
  set +e
  timeout 60 "$ILA" "${words[@]}" >"$ILA_TMP/stdout" 2>"$ILA_TMP/stderr"
  rc=$?
  set -e
  problems=()
  [ "$rc" = 124 ] && problems+=("timed out after 60 s (hang?)")
  [ "$rc" != "$want" ] && problems+=("exit $rc, wanted $want")
  if [ "$want" = 0 ]; then
    grep -qF -- "$msg" "$ILA_TMP/stdout" || problems+=("stdout lacks: $msg")
    if [ -f "$out/o.vtu" ] && ! "$ILA" check "$out/o.vtu" -q; then
      problems+=("ila check rejects the mesh written")
    fi
  else
    lines=$(wc -l <"$ILA_TMP/stderr")
    [ "$lines" = 1 ] || problems+=("stderr has $lines lines, wanted 1")
    prefix="ila: error: "
    [ "$want" = 1 ] && prefix="ila: meshing failed: "
    [ "$(head -c ${#prefix} "$ILA_TMP/stderr")" = "$prefix" ] || problems+=("stderr does not start with '$prefix'")
    grep -qF -- "$msg" "$ILA_TMP/stderr" || problems+=("stderr lacks: $msg")
    left=$(ls -A "$out")
    [ -z "$left" ] && [ ! -e "$out/no-such-dir" ] || problems+=("files left in the output folder: $left")
  fi
  if ((${#problems[@]})); then
    echo "FAIL $cmd"
    for p in "${problems[@]}"; do echo "     $p"; done
    sed 's/^/     stderr: /' "$ILA_TMP/stderr"
    fail=1
  else
    echo "ok   $cmd  [exit $rc] $(head -n 1 "$ILA_TMP/stderr")"
  fi
done <"$bad/cases.txt"

after=$(ls -A "$bad" | sort)
if [ "$before" != "$after" ]; then
  echo "FAIL the run changed tests/bad: $(diff <(echo "$before") <(echo "$after") | tr '\n' ' ')"
  fail=1
fi
echo "$n cases"
exit $fail
