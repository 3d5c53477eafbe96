#!/usr/bin/env bash
# SIGINT / SIGTERM / SIGHUP during a long `ila quad` run: exit 128 + signal, one line on stderr,
# and the output folder holds no file afterwards (no partial output, no temporary file).
# The run: a 600 x 600 square at size 1 (about 360 000 quads, ~6 s on the idle machine since the
# grid-search floor and the Gmsh plugin; the 200 x 200 square of before took 0.8 s), signalled
# after 1 s.
set -euo pipefail
: "${ILA:?ILA must name the ila binary}" "${ILA_TMP:?}"
mkdir -p "$ILA_TMP"
fail=0
geom=$ILA_TMP/big-square.json
echo '[[[0,0],[600,0],[600,600],[0,600]]]' >"$geom"

try_signal() {  # try_signal SIG WANT_RC [extra ila options...]
  local sig=$1 want=$2 out rc pid
  shift 2
  out=$ILA_TMP/out-$sig
  rm -rf "$out"
  mkdir -p "$out"
  "$ILA" quad "$geom" -o "$out/mesh.vtu" --size 1 --svg "$out/mesh.svg" \
    --report "$out/report.json" "$@" 2>"$ILA_TMP/$sig.err" >/dev/null &
  pid=$!
  sleep 1
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "FAIL $sig: the run ended before the signal (make the test run longer)"
    cat "$ILA_TMP/$sig.err"
    fail=1
    return
  fi
  kill -"$sig" "$pid"
  set +e
  wait "$pid"
  rc=$?
  set -e
  local left
  left=$(ls -A "$out")
  if [ "$rc" != "$want" ]; then
    echo "FAIL $sig: exit $rc, wanted $want"
    fail=1
  elif [ -n "$left" ]; then
    echo "FAIL $sig: output folder not empty: $left"
    fail=1
  elif [ "$(wc -l <"$ILA_TMP/$sig.err")" != 1 ] || ! grep -q "ila: " "$ILA_TMP/$sig.err"; then
    echo "FAIL $sig: expected one 'ila: ...' line on stderr, got:"
    cat "$ILA_TMP/$sig.err"
    fail=1
  else
    echo "ok   $sig: exit $rc, no file left ($(tr -d '\n' <"$ILA_TMP/$sig.err"))"
  fi
}

try_signal INT 130
try_signal TERM 143
try_signal HUP 129
# With --threads 1 the signal lands on the only worker (the main thread).
try_signal TERM 143 --threads 1

exit $fail
