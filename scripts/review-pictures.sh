#!/usr/bin/env bash
# The review-workspace pictures of README.md and docs/USER_GUIDE.md, made by phasecast itself
# from real ACDC MR (patient001) with ultrasound simulated at known planes:
#   acdc-layout-2x2.png           3D + axial, coronal, sagittal with the planes' intersection lines
#   acdc-plane-checkerboard.png   3D + the plane view: MR resliced on the plane, US in a checkerboard
#   acdc-plane-checkerboard-5mm.png  the same with the plane registered 5 mm off
#   acdc-layout-1x2-acquired.png  3D + the acquired short-axis slice (thick-slice cine MR)
# Usage: scripts/review-pictures.sh [BUILD_DIR] (default build); needs python3 for the scene edits.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
data=../shared/data/mr-4d-acdc/patient001/patient001_4d.nii.gz
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/apps/phasecast" simulate-us "$data" --out "$work/sim" --overwrite > /dev/null
# Scene variants: the simulated scene with a workspace (docs/SCENE_FORMAT.md, "workspace").
python3 - "$work/sim/scene.json" "$work" <<'PY'
import json, sys
scene, out = sys.argv[1], sys.argv[2]
base = json.load(open(scene))
def write(name, workspace, shift=None):
    s = json.loads(json.dumps(base))
    s["workspace"] = workspace
    if shift:
        s["modalities"][1]["registration"] = {"matrix": [[1, 0, 0, shift], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}
    json.dump(s, open(f"{out}/sim/{name}.json", "w"), indent=1)
# The cursor in the left ventricle, off the planes so that the crosshair shows beside them.
cursor = [-6.0, -2.0, 0.0]
write("layout-2x2", {"layout": "2x2", "cursor": cursor})
check = {"layout": "plane", "views": [{"view": "3d"}, {"view": "plane:0", "zoom": 1.3}],
         "planeStyles": [{"overlay": "checkerboard", "checkerMm": 10}]}
write("plane-checkerboard", check)
write("plane-checkerboard-5mm", check, shift=5.0)
write("layout-1x2-acquired", {"layout": "1x2", "cursor": cursor})
PY
for name in layout-2x2:960x720 plane-checkerboard:960x480 plane-checkerboard-5mm:960x480 layout-1x2-acquired:960x480; do
    scene=${name%%:*}
    size=${name##*:}
    "$build/apps/phasecast" render "$work/sim/$scene.json" --out "$work/$scene" --size "$size" --phases 0 --quiet
    cp "$work/$scene/phase_000.png" "docs/images/acdc-$scene.png"
    echo "docs/images/acdc-$scene.png"
done
