#!/usr/bin/env bash
# leak_check.sh CANARY leak|clean: runs the leak canary with an empty HOME and no cache settings
# from outside (what a new machine has), and checks LeakSanitizer's verdict:
#   leak   the deliberate 4242-byte leak in our code is reported, its function in the stack, and
#          the run fails;
#   clean  nothing is reported and the run succeeds.
set -uo pipefail
canary=$1 mode=$2
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
out=$(env -u MESA_SHADER_CACHE_DIR -u XDG_CACHE_HOME -u MESA_SHADER_CACHE_DISABLE HOME="$home" \
      "$canary" "$mode" 2>&1)
rc=$?
echo "$out"
if [ "$mode" = leak ]; then
  [ $rc -ne 0 ] || { echo "FAIL: the canary leaked and exited 0"; exit 1; }
  grep -q "Direct leak of 4242 byte" <<<"$out" || { echo "FAIL: no report of the 4242-byte leak"; exit 1; }
  grep -q "deliberateLeakOfCanary" <<<"$out" || { echo "FAIL: the report does not name our function"; exit 1; }
  if grep "Direct leak of" <<<"$out" | grep -vq "4242 byte"; then
    echo "FAIL: other leaks were reported besides the deliberate one"; exit 1
  fi
else
  [ $rc -eq 0 ] || { echo "FAIL: exit $rc from a clean GL run"; exit 1; }
  if grep -q "LeakSanitizer\|AddressSanitizer\|runtime error" <<<"$out"; then
    echo "FAIL: a sanitizer report from a clean GL run"; exit 1
  fi
fi
echo "ok"
