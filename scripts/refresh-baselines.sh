#!/usr/bin/env bash
# Renders the stored end-to-end baselines again (tests/baselines/baselines.txt) with this
# build's phasecast and replaces tests/baselines/NAME.png: run it when a picture changes on
# purpose, look at every picture it writes, and commit them with the change that made them.
#   scripts/refresh-baselines.sh [BUILD_DIR]     (default: build)
# A baseline whose data folder is absent is left as it is.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
phasecast="$build/apps/phasecast"
data="${PHASECAST_DATA_DIR:-../shared/data}"
[[ -x "$phasecast" ]] || { echo "refresh-baselines: no $phasecast (build it first)" >&2; exit 2; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
trim() {
    local s="$1"
    s="${s#"${s%%[![:space:]]*}"}"
    echo "${s%"${s##*[![:space:]]}"}"
}
while IFS='|' read -r name needs args; do
    [[ -z "$name" || "$name" == \#* ]] && continue
    name="$(trim "$name")"; needs="$(trim "$needs")"; args="$(trim "$args")"
    if [[ "$needs" != "-" && ! -e "$data/$needs" ]]; then
        echo "refresh-baselines: $name: $data/$needs absent, kept" >&2
        continue
    fi
    out="$scratch/$name"
    mkdir -p "$out"
    args="${args//\{data\}/$data}"
    args="${args//\{out\}/$out}"
    # shellcheck disable=SC2086  # the arguments are words of the table
    env -u DISPLAY -u WAYLAND_DISPLAY "$phasecast" --quiet $args > /dev/null
    mapfile -t pictures < <(find "$out" -name '*.png')
    [[ ${#pictures[@]} -eq 1 ]] || { echo "refresh-baselines: $name: expected one picture, got ${#pictures[@]}" >&2; exit 1; }
    cp "${pictures[0]}" "tests/baselines/$name.png"
    echo "tests/baselines/$name.png ($(stat -c %s "tests/baselines/$name.png") bytes)"
done < tests/baselines/baselines.txt
