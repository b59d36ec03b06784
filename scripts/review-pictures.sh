#!/usr/bin/env bash
# The review-workspace pictures of README.md and docs/USER_GUIDE.md, made by phasecast itself
# from real ACDC MR (patient001) with ultrasound simulated at known planes:
#   acdc-layout-2x2.png           3D + axial, coronal, sagittal with the planes' intersection lines
#   acdc-plane-checkerboard.png   3D + the plane view: MR resliced on the plane, US in a checkerboard
#   acdc-plane-checkerboard-5mm.png  the same with the plane registered 5 mm off
#   acdc-layout-cardiac.png       the cardiac workspace: 3D + the acquired short-axis slice, as a
#                                 thick-slice cine MR opens in the viewer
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
def write(name, workspace, shift=None, axialCamera=False):
    s = json.loads(json.dumps(base))
    s["workspace"] = workspace
    if axialCamera:
        # What `render FILE --layout 2x2` gives: the layout's own camera (the 3D view seen from
        # the feet, anterior up, as the axial slice), here at the distance simulate-us framed the
        # MR at (fitted to the planes too it would be far smaller), and the short-axis cut at the
        # middle slice made for it (keeping the far side: along its view, +z).
        c = s["camera"]
        c["eye"][2] = 2 * c["target"][2] - c["eye"][2]
        c["up"] = [0.0, -1.0, 0.0]
        s["modalities"][0]["clipping"]["clipPlanes"][0]["normal"] = [0.0, 0.0, 1.0]
    if shift:
        s["modalities"][1]["registration"] = {"matrix": [[1, 0, 0, shift], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}
    json.dump(s, open(f"{out}/sim/{name}.json", "w"), indent=1)
# The cursor in the left ventricle, off the planes so that the crosshair shows beside them.
cursor = [-6.0, -2.0, 0.0]
write("layout-2x2", {"layout": "2x2", "cursor": cursor}, axialCamera=True)
check = {"layout": "plane", "views": [{"view": "3d"}, {"view": "plane:0", "zoom": 1.3}],
         "planeStyles": [{"overlay": "checkerboard", "checkerMm": 10}]}
write("plane-checkerboard", check)
write("plane-checkerboard-5mm", check, shift=5.0)
write("layout-cardiac", {"layout": "cardiac", "cursor": cursor})
PY
for name in layout-2x2:960x720 plane-checkerboard:960x480 plane-checkerboard-5mm:960x480 layout-cardiac:960x480; do
    scene=${name%%:*}
    size=${name##*:}
    "$build/apps/phasecast" render "$work/sim/$scene.json" --out "$work/$scene" --size "$size" --phases 0 --quiet
    cp "$work/$scene/phase_000.png" "docs/images/acdc-$scene.png"
    echo "docs/images/acdc-$scene.png"
done
