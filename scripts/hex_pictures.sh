#!/usr/bin/env bash
# Pictures of the `ila hex` examples for the README: clipped views rendered by
# scripts/render_hex.py into docs/img/hex-NAME.png from the meshes tests/cli/hex_examples.sh
# leaves in its work folder (run `ctest --test-dir build -R hex_examples` first).
#   scripts/hex_pictures.sh [WORK_DIR]   (default build/tests/cli_tmp/hex_examples)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$src/build/tests/cli_tmp/hex_examples}
PY=${PYTHON:-/usr/bin/python3}
out=$src/docs/img
# name | mesh file in the work folder | render_hex.py options
VIEWS=(
  "cylinder|cylinder/hex.vtu|--normal 0,-1,0 --view=-60,30"
  "bearing|bearing/hex.vtu|--normal 0,-1,0 --view=-60,35"
  "plate-with-hole|plate-with-hole/hex.vtu|--normal 0,-1,0 --view=-60,35"
  "spur-gear|spur-gear/hex.vtu|--normal 0,-1,0 --view=-60,40"
  "httr-block|httr-block/hex.vtu|--normal 0,-1,0 --offset 0.1 --view=-60,35"
  "box-cavity|box-cavity/hex.msh|--normal 0,-1,0 --view=-55,25"
  "torus|torus/hex.vtu|--normal 0,-1,0 --view=-60,35"
  "perturbed-ring|perturbed-ring/hex.vtu|--normal 0,-1,0 --view=-60,35"
  "subway-station|subway-station/hex.vtu|--up 0,1,0 --normal 0,0,1 --view=25,12"
  "subway-concourse|subway-concourse/hex.vtu|--normal 0,0,1 --offset 0.2 --view=-75,50"
  "subway-station-fine|subway-station/fine.vtu|--up 0,1,0 --normal 0,0,1 --view=25,12"
)
for entry in "${VIEWS[@]}"; do
  IFS='|' read -r name mesh opts <<<"$entry"
  [ -f "$work/$mesh" ] || { echo "hex_pictures: $work/$mesh missing (run hex_examples)"; exit 1; }
  # shellcheck disable=SC2086
  "$PY" "$src/scripts/render_hex.py" "$work/$mesh" -o "$out/hex-$name.png" $opts
done
