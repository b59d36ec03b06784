#!/usr/bin/env bash
# Loopback throughput of `phasecast replay` (820x616 uint8 PLUS frames, as fast as the peer takes
# them) against a peer: Debian's OpenIGTLink example ReceiveClient (CRC-checked by the library,
# printing each message), and phasecast's own receiver (`phasecast receive`, decoding into its
# rings). Usage: scripts/live-throughput.sh BUILD_DIR [FRAMES]. Prints the replay's summaries.
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [FRAMES]}
frames=${2:-400}
data=${PHASECAST_DATA_DIR:-$(dirname "$0")/../../shared/data}
source="$data/us-tracked-plus/NwirePhantomFreehand.igs.mha"
phasecast="$build/apps/phasecast"
client="$build/tests/io/igtl/igtl_example_ReceiveClient"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # run PEER_NAME COMMAND_PREFIX: one replay, one peer
    local name=$1 port
    shift
    port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
    "$phasecast" replay "$source" --igtl-listen "$port" --rate 0 --loop --frames "$frames" --quiet --wait 60 >"$work/replay.txt" 2>&1 &
    local replay=$!
    until grep -q "waiting for a peer" "$work/replay.txt"; do sleep 0.1; done
    "$@" "$port" >/dev/null 2>&1 || true
    wait "$replay"
    printf '%-14s %s\n' "$name" "$(tail -1 "$work/replay.txt")"
}
run ReceiveClient "$client" 127.0.0.1
run "phasecast receive" sh -c 'exec "$0" receive igtl://127.0.0.1:"$1" --until-closed --quiet' "$phasecast"
