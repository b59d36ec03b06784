#!/usr/bin/env python3
"""NIfTI files written by nibabel, read by `phasecast info --json --voxel`, and NIfTI files written
by phasecast (the phantom scene), read by nibabel: the grid must be
nibabel's (its affine converted to LPS, within 1e-4 mm), the dims as stored, and a chosen voxel
must hold nibabel's (scaled) value. Covers qform-only, sform, qfac -1, big-endian, NIfTI-2
(.nii, .nii.gz, several gzip members), 4D and scaled data; and NIfTI-1 and NIfTI-2 written by
phasecast (`phantom`, and `simulate-us` with --nifti-version 2) as nibabel reads them, their frame
time included (xyzt units mm and sec, pixdim[4] in seconds).

Usage: nibabel_crosscheck.py PHASECAST_BINARY. Exits 77 (ctest: skipped) without nibabel."""
import gzip
import json
import subprocess
import sys
import tempfile
from pathlib import Path

try:
    import numpy as np
    import nibabel as nib
except ImportError as e:
    print(f"SKIP: nibabel cross-check needs python3-nibabel ({e})")
    sys.exit(77)

LPS_FROM_RAS = np.diag([-1.0, -1.0, 1.0, 1.0])
failures = []


def rotation(ax, ay, az):
    cx, sx, cy, sy, cz, sz = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay), np.cos(az), np.sin(az)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def affine(r, spacing, origin, flip_k=False):
    a = np.eye(4)
    a[:3, :3] = r @ np.diag(spacing)
    if flip_k:
        a[:3, 2] *= -1.0
    a[:3, 3] = origin
    return a


def marked(shape):
    """int16 voxels i + 10 j + 100 k + 1000 t: any voxel is recognisable."""
    idx = np.indices(shape)
    v = idx[0] + 10 * idx[1] + 100 * idx[2]
    if len(shape) > 3:
        v = v + 1000 * idx[3]
    return v.astype(np.int16)


def check(name, path, index, frame=0, reference=None):
    """phasecast's reading of `path` against nibabel's reading of `reference` (default: the same file)."""
    img = nib.load(str(reference or path))  # nibabel's own reading of the file
    out = subprocess.run([PHASECAST, "info", "--json", "--voxel", *map(str, index), str(frame), str(path)],
                         capture_output=True, text=True)
    if out.returncode != 0:
        failures.append(f"{name}: phasecast exited {out.returncode}: {out.stderr.strip()}")
        return
    info = json.loads(out.stdout)[0]
    expected = LPS_FROM_RAS @ img.affine
    direction = np.array(info["direction"])
    got = np.eye(4)
    got[:3, :3] = direction @ np.diag(info["spacing"])
    got[:3, 3] = info["origin"]
    errors = []
    if not np.allclose(got, expected, atol=1e-4, rtol=0):
        errors.append(f"affine (LPS)\n{got}\nnibabel\n{expected}")
    shape = img.shape
    if info["dims"] != list(shape[:3]):
        errors.append(f"dims {info['dims']} != nibabel's {list(shape[:3])}")
    frames = shape[3] if len(shape) > 3 else 1
    if info["frames"] != frames:
        errors.append(f"frames {info['frames']} != {frames}")
    data = np.asanyarray(img.dataobj)
    value = float(data[tuple(index) + ((frame,) if len(shape) > 3 else ())])
    got_value = info["voxel"]["values"][0]
    if not np.isclose(got_value, value, rtol=1e-5, atol=1e-4):
        errors.append(f"voxel {index} frame {frame}: {got_value} != nibabel's {value}")
    if errors:
        failures.append(f"{name}: " + "; ".join(errors))
    print(f"{'FAIL' if errors else 'ok  '} {name}: {info.get('readingPath', '')}")


def check_frame_time(name, img, frame_ms):
    """A 4D file phasecast wrote: nibabel's units ('mm', 'sec') and pixdim[4] the frame time in
    seconds (float32 in NIfTI-1), which `info --json` reports back, with its phase source."""
    errors = []
    units = img.header.get_xyzt_units()
    if units != ("mm", "sec"):
        errors.append(f"xyzt units {units}, expected ('mm', 'sec')")
    seconds = float(img.header["pixdim"][4])
    if len(img.shape) < 4 or not np.isclose(seconds, frame_ms / 1000.0, rtol=1e-6, atol=0):
        errors.append(f"shape {img.shape}, pixdim[4] {seconds} s, expected 4D with {frame_ms / 1000.0} s")
    if errors:
        failures.append(f"{name}: " + "; ".join(errors))
        return
    info = json.loads(subprocess.run([PHASECAST, "info", "--json", img.get_filename()], capture_output=True, text=True).stdout)[0]
    if info.get("frameTimeMs") is None or not np.isclose(info["frameTimeMs"], seconds * 1000.0, rtol=1e-9, atol=0) \
            or info.get("phaseSource") != "frame time in the file":
        failures.append(f"{name}: info reports frameTimeMs {info.get('frameTimeMs')} ({info.get('phaseSource')}), "
                        f"nibabel's pixdim[4] {seconds} s")


def check_nifti2_header(name, img):
    """The header nibabel found: NIfTI-2's 540 bytes, its magic and the four bytes after it (\\r\\n\\032\\n)."""
    header = img.header
    if not isinstance(img, nib.Nifti2Image):
        failures.append(f"{name}: nibabel reads a {type(img).__name__}, not a Nifti2Image")
        return False
    magic, eol = header["magic"].item(), list(header["eol_check"])
    if int(header["sizeof_hdr"]) != 540 or magic != b"n+2" or eol != [13, 10, 26, 10]:
        failures.append(f"{name}: sizeof_hdr {int(header['sizeof_hdr'])}, magic {magic!r}, eol_check {eol}; "
                        "expected 540, b'n+2', [13, 10, 26, 10]")
        return False
    # nibabel's own quaternion reading of the qform (the sform gives img.affine) must agree too.
    qform, code = img.get_qform(coded=True)
    if code != 1 or not np.allclose(qform, img.affine, atol=1e-4, rtol=0):
        failures.append(f"{name}: qform (code {code})\n{qform}\nis not the sform\n{img.affine}")
        return False
    return True


def check_nifti2_written_by_phasecast(d):
    """NIfTI-2 files phasecast writes (--nifti-version 2), as nibabel reads them: the header is
    NIfTI-2's, and the affine, shape, frame time and voxels are those of the same files written
    as NIfTI-1 (the phantom is seeded); phasecast reads them back as nibabel does."""
    for version in ("1", "2"):
        out = subprocess.run([PHASECAST, "phantom", "--out", str(d / f"phantom-v{version}"), "--size", "16", "--phases", "3",
                              "--nifti-version", version], capture_output=True, text=True)
        if out.returncode != 0:
            failures.append(f"phasecast phantom --nifti-version {version} exited {out.returncode}: {out.stderr.strip()}")
            return
    written = sorted((d / "phantom-v2").glob("*.nii.gz"))
    if len(written) != 4:
        failures.append(f"phantom --nifti-version 2 wrote {len(written)} .nii.gz files, expected 4")
    for two_path in written:
        name = f"NIfTI-2 written by phasecast: {two_path.name}"
        two, one = nib.load(str(two_path)), nib.load(str(d / "phantom-v1" / two_path.name))
        if not check_nifti2_header(name, two) or not isinstance(one, nib.Nifti1Image):
            continue
        errors = []
        if not np.allclose(two.affine, one.affine, atol=1e-4, rtol=0):
            errors.append(f"affine\n{two.affine}\nNIfTI-1's\n{one.affine}")
        if two.shape != one.shape:
            errors.append(f"shape {two.shape} != NIfTI-1's {one.shape}")
        elif not np.array_equal(np.asanyarray(two.dataobj), np.asanyarray(one.dataobj)):
            errors.append("voxels differ from the NIfTI-1 file's")
        if len(two.shape) > 3 and not np.isclose(two.header["pixdim"][4], one.header["pixdim"][4]):
            errors.append(f"pixdim[4] {two.header['pixdim'][4]} != NIfTI-1's {one.header['pixdim'][4]}")
        if two.header.get_xyzt_units() != one.header.get_xyzt_units():
            errors.append(f"units {two.header.get_xyzt_units()} != NIfTI-1's {one.header.get_xyzt_units()}")
        if errors:
            failures.append(f"{name}: " + "; ".join(errors))
        # The phantom beats once a second: each of its frames lasts 1000 / frames ms.
        check_frame_time(name, two, 1000.0 / two.shape[3])
        shape = two.shape
        check(name, two_path, (shape[0] // 2, shape[1] // 3, shape[2] - 1 if len(shape) > 2 else 0),
              frame=(shape[3] - 1 if len(shape) > 3 else 0))

    # simulate-us from nibabel's left-handed 4D NIfTI-2, its planes written as NIfTI-2.
    out = subprocess.run([PHASECAST, "simulate-us", str(d / "nifti2.nii.gz"), "--out", str(d / "simulated-v2"),
                          "--no-speckle", "--nifti-version", "2"], capture_output=True, text=True)
    if out.returncode != 0:
        failures.append(f"phasecast simulate-us --nifti-version 2 exited {out.returncode}: {out.stderr.strip()}")
        return
    planes = sorted((d / "simulated-v2").glob("us-*.nii.gz"))
    if not planes:
        failures.append("simulate-us --nifti-version 2 wrote no planes")
    for plane in planes:
        img = nib.load(str(plane))
        name = f"NIfTI-2 plane written by simulate-us: {plane.name}"
        if check_nifti2_header(name, img):
            check(name, plane, (img.shape[0] // 2, img.shape[1] // 2, 0), frame=img.shape[3] - 1 if len(img.shape) > 3 else 0)
            # nibabel's 4D source has no time unit: no frame time to carry over, none invented.
            if img.header.get_xyzt_units()[1] != "unknown":
                failures.append(f"{name}: time unit {img.header.get_xyzt_units()[1]} for a source without a frame time")


def main():
    with tempfile.TemporaryDirectory(prefix="phasecast-nibabel-") as tmp:
        d = Path(tmp)
        shape = (7, 5, 4)
        oblique = affine(rotation(0.3, -0.2, 0.5), [0.7, 1.3, 2.5], [-12.5, 30.25, 7.0])
        left = affine(rotation(0.1, 0.25, -0.4), [1.1, 0.9, 3.0], [20.0, -5.0, -40.0], flip_k=True)

        img = nib.Nifti1Image(marked(shape), None)
        img.set_qform(oblique, code=1)
        img.set_sform(None, code=0)
        img.to_filename(d / "qform-only.nii")
        check("qform only", d / "qform-only.nii", (3, 2, 1))

        img = nib.Nifti1Image(marked(shape), None)
        img.set_sform(oblique, code=2)
        img.set_qform(affine(np.eye(3), [1, 1, 1], [0, 0, 0]), code=1)  # the sform wins, as in nibabel
        img.to_filename(d / "sform.nii.gz")
        check("sform (with a different qform)", d / "sform.nii.gz", (6, 4, 3))

        img = nib.Nifti1Image(marked(shape), None)
        img.set_qform(left, code=1)
        img.set_sform(None, code=0)
        img.to_filename(d / "qfac-minus-1.nii")
        assert img.header["pixdim"][0] == -1.0, "nibabel did not write qfac = -1"
        check("qfac -1 (qform)", d / "qfac-minus-1.nii", (1, 3, 0))
        img.set_sform(left, code=1)
        img.to_filename(d / "qfac-minus-1-sform.nii.gz")
        check("qfac -1 with a left-handed sform", d / "qfac-minus-1-sform.nii.gz", (6, 0, 3))

        big = nib.Nifti1Image(marked(shape), left, header=nib.Nifti1Header(endianness=">"))
        big.to_filename(d / "big-endian.nii")
        assert (d / "big-endian.nii").read_bytes()[:4] == (348).to_bytes(4, "big"), "not big-endian"
        check("big-endian", d / "big-endian.nii", (4, 1, 2))

        for suffix in (".nii", ".nii.gz"):
            two = nib.Nifti2Image(marked(shape + (3,)), left)
            two.to_filename(d / ("nifti2" + suffix))
            check("NIfTI-2 " + suffix, d / ("nifti2" + suffix), (5, 4, 1), frame=2)
        two = nib.Nifti2Image(marked(shape), oblique, header=nib.Nifti2Header(endianness=">"))
        two.to_filename(d / "nifti2-big.nii")
        check("NIfTI-2 big-endian", d / "nifti2-big.nii", (2, 2, 2))

        # NIfTI-2 round trip: read by phasecast, exported (a Slicer sequence), read again; the
        # grid and the voxels must still be nibabel's reading of the original.
        (d / "scene.json").write_text(json.dumps({"format": "phasecast-scene", "version": 1,
                                                  "modalities": [{"kind": "volume", "source": "nifti2.nii.gz"}]}))
        out = subprocess.run([PHASECAST, "export", str(d / "scene.json"), "--out", str(d / "export")], capture_output=True, text=True)
        if out.returncode != 0:
            failures.append(f"phasecast export exited {out.returncode}: {out.stderr.strip()}")
        for exported in sorted((d / "export").glob("*.seq.nrrd")):
            check("NIfTI-2 through phasecast export", exported, (5, 4, 1), frame=2, reference=d / "nifti2.nii.gz")

        raw = (d / "nifti2.nii").read_bytes()
        third = len(raw) // 3 + 1
        (d / "members.nii.gz").write_bytes(b"".join(gzip.compress(raw[i:i + third]) for i in range(0, len(raw), third)))
        check("NIfTI-2 in three gzip members", d / "members.nii.gz", (5, 4, 1), frame=1)

        four = nib.Nifti1Image(marked(shape + (6,)), oblique)
        four.header.set_xyzt_units("mm", "msec")
        four.header["pixdim"][4] = 40.0
        four.to_filename(d / "4d.nii.gz")
        check("4D", d / "4d.nii.gz", (6, 4, 3), frame=5)

        # Float data stored as int16 with the slope and intercept nibabel chooses.
        values = np.linspace(-3000.5, 90000.25, np.prod(shape)).reshape(shape)
        header = nib.Nifti1Header()
        header.set_data_dtype(np.int16)
        nib.Nifti1Image(values, oblique, header).to_filename(d / "scaled.nii")
        # nibabel moves scl_slope/scl_inter into the array proxy when it loads a file.
        assert nib.load(str(d / "scaled.nii")).dataobj.slope != 1.0, "nibabel wrote no scaling"
        check("scaled int16", d / "scaled.nii", (6, 4, 3))
        check("scaled int16, another voxel", d / "scaled.nii", (0, 1, 2))

        # The other way round: NIfTI files phasecast writes (the phantom scene), as nibabel reads them.
        out = subprocess.run([PHASECAST, "phantom", "--out", str(d / "phantom"), "--size", "16", "--phases", "3"],
                             capture_output=True, text=True)
        if out.returncode != 0:
            failures.append(f"phasecast phantom exited {out.returncode}: {out.stderr.strip()}")
        for written in sorted((d / "phantom").glob("*.nii.gz")):
            img = nib.load(str(written))
            shape = img.shape
            check(f"written by phasecast: {written.name}", written, (shape[0] // 2, shape[1] // 3, shape[2] - 1 if len(shape) > 2 else 0),
                  frame=(shape[3] - 1 if len(shape) > 3 else 0))
            check_frame_time(f"written by phasecast: {written.name}", img, 1000.0 / shape[3])

        check_nifti2_written_by_phasecast(d)

    if failures:
        print("\n".join(failures))
        print(f"{len(failures)} nibabel cross-check(s) failed")
        return 1
    print("every NIfTI file reads as nibabel reads it")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    PHASECAST = sys.argv[1]
    sys.exit(main())
