#!/usr/bin/env bash
# Pictures of the `ila hex` examples for the README: clipped views rendered by
# scripts/render_hex.py into docs/img/hex-NAME.png from the meshes tests/cli/hex_examples.sh
# leaves in its work folder, of the CAD examples from tests/cli/hex_cad.sh's, and of the last
# resort from tests/cli/hex_bad_input.sh's (run `ctest --test-dir build -R
# 'hex_examples|hex_cad|hex_bad_input'` first).
#   scripts/hex_pictures.sh [WORK_DIR [CAD_DIR [BAD_DIR]]]   (default
#   build/tests/cli_tmp/hex_examples, build/tests/cli_tmp/hex_cad, build/tests/cli_tmp/hex_bad_input)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$src/build/tests/cli_tmp/hex_examples}
cad=${2:-$src/build/tests/cli_tmp/hex_cad}
bad=${3:-$src/build/tests/cli_tmp/hex_bad_input}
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
  "pipe-elbow|@cad/pipe-elbow.msh|--normal 0,-1,0 --view=-60,35"
  "flange|@cad/flange.msh|--normal 0,0,1 --view=-60,35"
  "holed-ring|@cad/holed-ring.msh|--normal 0,0,1 --view=-60,35"
  "sphere|@cad/sphere.msh|--normal 0,-1,0 --view=-60,20"
  "vessel|@cad/vessel.msh|--normal 0,-1,0 --view=-60,20"
  "box-sphere-cavity|@cad/box-sphere-cavity.msh|--normal 0,-1,0 --view=-60,25"
  "box-two-cavities|@cad/box-two-cavities.msh|--normal 0,-1,0 --offset 0.45 --view=-60,30"
  "stepped-block|@cad/stepped-block.msh|--normal 0,-1,0 --offset 0.3 --view=-50,30"
  "boss-plate|@cad/boss-plate.msh|--normal 0,-1,0 --view=-60,35"
  "counterbore|@cad/counterbore.msh|--normal 0,-1,0 --view=-60,35"
  "last-resort-pyramid|@bad/schneiders-pyramid-bc.vtu|--normal 0,-1,0 --view=-60,30"
)
for entry in "${VIEWS[@]}"; do
  IFS='|' read -r name mesh opts <<<"$entry"
  case $mesh in
    @cad/*) file=$cad/${mesh#@cad/} ;;
    @bad/*) file=$bad/${mesh#@bad/} ;;
    *) file=$work/$mesh ;;
  esac
  [ -f "$file" ] || {
    echo "hex_pictures: $file missing (run hex_examples, hex_cad and hex_bad_input)"
    exit 1
  }
  # shellcheck disable=SC2086
  "$PY" "$src/scripts/render_hex.py" "$file" -o "$out/hex-$name.png" $opts
done
