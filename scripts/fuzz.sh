#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (-fsanitize=fuzzer,address,undefined)
# in build-fuzz/ and runs each for a bounded time on its seeds (tests/fuzz/seeds/<Target>).
# Crashes, leaks, UB, over-allocation (> 1 GiB per malloc) and hangs (> 10 s) fail the script;
# the reproducer is left in build-fuzz/findings/.
#   FUZZ_SECONDS  time per target (default 20)     JOBS  parallel compile jobs (default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-20}
jobs=${JOBS:-2}
targets=(MetaHeader NrrdHeader ItkTransform MatrixText AcdcInfo NiftiHeader LandmarkFile MniTagFile DicomPreflight WfdbRecord WfdbAnnotations
         SlicerMarkups MeasurementMarkups DicomDir Cohort)

if ! command -v clang++ >/dev/null; then
  echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-dev)" >&2
  exit 2
fi
mkdir -p "$build"
extra=()
# Until tests/CMakeLists.txt adds the fuzz folder itself, add it at the end of the top level.
if ! grep -q 'add_subdirectory(fuzz)' "$root/tests/CMakeLists.txt"; then
  echo "cmake_language(DEFER DIRECTORY \"$root\" CALL include \"$root/tests/fuzz/CMakeLists.txt\")" \
    > "$build/fuzz-include.cmake"
  extra+=("-DCMAKE_PROJECT_phasecast_INCLUDE=$build/fuzz-include.cmake")
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPHASECAST_FUZZ=ON -DPHASECAST_BUILD_TESTS=ON \
  -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" "${extra[@]}" >"$build/configure.log"
ninja -C "$build" -j"$jobs" "${targets[@]/#/fuzz_}"

# NIfTI seeds are binary: a minimal valid header + 8 voxels, plain and gzip.
seeds="$build/seeds"
mkdir -p "$seeds/NiftiHeader"
python3 - "$seeds/NiftiHeader" <<'PY'
import gzip, struct, sys
h = bytearray(352)
struct.pack_into('<i', h, 0, 348)
struct.pack_into('<8h', h, 40, 3, 2, 2, 2, 1, 1, 1, 1)
struct.pack_into('<hh', h, 70, 2, 8)          # uint8
struct.pack_into('<8f', h, 76, 1, 1.5, 1, 2, 1, 1, 1, 1)
struct.pack_into('<f', h, 108, 352.0)
struct.pack_into('<f', h, 112, 1.0)
struct.pack_into('<hh', h, 252, 0, 1)         # qform 0, sform 1
struct.pack_into('<4f', h, 280, -1.5, 0, 0, 10)
struct.pack_into('<4f', h, 296, 0, 1, 0, 20)
struct.pack_into('<4f', h, 312, 0, 0, 2, 30)
h[344:348] = b'n+1\0'
data = bytes(h) + bytes(range(8))
open(sys.argv[1] + '/plain.nii', 'wb').write(data)
open(sys.argv[1] + '/packed.nii.gz', 'wb').write(gzip.compress(data))
# qfac -1 through the qform (no sform): the reflected grid kept as stored.
q = bytearray(h)
struct.pack_into('<f', q, 76, -1.0)
struct.pack_into('<hh', q, 252, 1, 0)
struct.pack_into('<6f', q, 256, 0, 0, 1, 10, 20, 30)
open(sys.argv[1] + '/qfac.nii', 'wb').write(bytes(q) + bytes(range(8)))
# NIfTI-2: the 540-byte header (int64 dims, double fields), in two gzip members.
n2 = bytearray(544)
struct.pack_into('<i', n2, 0, 540)
n2[4:12] = b'n+2\0\r\n\032\n'
struct.pack_into('<hh', n2, 12, 2, 8)
struct.pack_into('<8q', n2, 16, 3, 2, 2, 2, 1, 1, 1, 1)
struct.pack_into('<8d', n2, 104, 1, 1.5, 1, 2, 1, 1, 1, 1)
struct.pack_into('<q', n2, 168, 544)
struct.pack_into('<d', n2, 176, 1.0)
struct.pack_into('<ii', n2, 344, 0, 1)
struct.pack_into('<12d', n2, 400, -1.5, 0, 0, 10, 0, 1, 0, 20, 0, 0, 2, 30)
two = bytes(n2) + bytes(range(8))
open(sys.argv[1] + '/nifti2.nii', 'wb').write(two)
open(sys.argv[1] + '/nifti2-members.nii.gz', 'wb').write(gzip.compress(two[:300]) + gzip.compress(two[300:]))
PY

# A minimal DICOM seed: preamble, DICM, file meta (explicit VR little endian), a sequence with
# one item of undefined length, and a short pixel data element.
mkdir -p "$seeds/DicomPreflight"
python3 - "$seeds/DicomPreflight" <<'PY'
import struct, sys
def el(g, e, vr, value):
    if vr in (b'OB', b'OW', b'SQ', b'UN', b'UT'):
        return struct.pack('<HH', g, e) + vr + b'\0\0' + struct.pack('<I', len(value)) + value
    return struct.pack('<HH', g, e) + vr + struct.pack('<H', len(value)) + value
ts = b'1.2.840.10008.1.2.1\0'
meta = el(0x0002, 0x0010, b'UI', ts)
body = el(0x0002, 0x0000, b'UL', struct.pack('<I', len(meta))) + meta
body += el(0x0008, 0x0060, b'CS', b'US')
item = struct.pack('<HHI', 0xFFFE, 0xE000, 0xFFFFFFFF) + el(0x0008, 0x0100, b'SH', b'CODE') + struct.pack('<HHI', 0xFFFE, 0xE00D, 0)
body += struct.pack('<HH', 0x0008, 0x1140) + b'SQ\0\0' + struct.pack('<I', 0xFFFFFFFF) + item + struct.pack('<HHI', 0xFFFE, 0xE0DD, 0)
body += el(0x0028, 0x0010, b'US', struct.pack('<H', 2)) + el(0x0028, 0x0011, b'US', struct.pack('<H', 2))
body += el(0x7FE0, 0x0010, b'OW', bytes(8))
open(sys.argv[1] + '/minimal.dcm', 'wb').write(b'\0' * 128 + b'DICM' + body)
PY

# A DICOMDIR seed: PATIENT, SERIES and two IMAGE records (explicit VR little endian), one
# Referenced File ID nested two folders down.
mkdir -p "$seeds/DicomDir"
python3 - "$seeds/DicomDir" <<'PY'
import struct, sys
def el(g, e, vr, value):
    if len(value) % 2: value += b' '
    if vr in (b'OB', b'SQ', b'UN'):
        return struct.pack('<HH', g, e) + vr + b'\0\0' + struct.pack('<I', len(value)) + value
    return struct.pack('<HH', g, e) + vr + struct.pack('<H', len(value)) + value
meta = el(0x0002, 0x0002, b'UI', b'1.2.840.10008.1.3.10\0') + el(0x0002, 0x0010, b'UI', b'1.2.840.10008.1.2.1\0')
body = el(0x0002, 0x0000, b'UL', struct.pack('<I', len(meta))) + meta
def record(*elements):
    data = b''.join(elements)
    return struct.pack('<HHI', 0xFFFE, 0xE000, len(data)) + data
records = record(el(0x0004, 0x1430, b'CS', b'PATIENT'))
records += record(el(0x0004, 0x1430, b'CS', b'SERIES'), el(0x0020, 0x000E, b'UI', b'1.2.3\0'))
records += record(el(0x0004, 0x1430, b'CS', b'IMAGE'), el(0x0004, 0x1500, b'CS', b'IMAGES\\S1\\IM0'))
records += record(el(0x0004, 0x1430, b'CS', b'IMAGE'), el(0x0004, 0x1500, b'CS', b'IM1'))
body += el(0x0004, 0x1220, b'SQ', records)
open(sys.argv[1] + '/DICOMDIR', 'wb').write(b'\0' * 128 + b'DICM' + body)
PY

status=0
mkdir -p "$build/findings"
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  seedDirs=()
  [ -d "$root/tests/fuzz/seeds/$t" ] && seedDirs+=("$root/tests/fuzz/seeds/$t")
  [ -d "$seeds/$t" ] && seedDirs+=("$seeds/$t")
  echo "== fuzz_$t for ${seconds}s"
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
       -max_len=65536 -artifact_prefix="$build/findings/$t-" -print_final_stats=1 "$corpus" "${seedDirs[@]}" \
       >"$build/fuzz_$t.log" 2>&1; then
    echo "fuzz_$t FAILED: see $build/fuzz_$t.log and $build/findings/" >&2
    tail -30 "$build/fuzz_$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz_$t.log" | tr '\n' ' '; echo
  fi
done
exit $status
