#!/usr/bin/env python3
"""DICOM geometry and frame order from `phasecast info --json --voxel` against pydicom's reading
of the same tags: for files written here with pydicom (a series folder of single-frame slices with
trigger times, an enhanced MR cine with per-frame functional groups, an enhanced volume, a classic
multi-frame with a Grid Frame Offset Vector) and for the real DICOM files in ../shared/data.
Positions, orientation and spacing must agree within 1e-4 mm; frame order is checked through the
pixel values of chosen voxels and through the trigger times.

Usage: pydicom_crosscheck.py PHASECAST_BINARY DATA_DIR. Exits 77 (ctest: skipped) without pydicom."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

try:
    import numpy as np
    import pydicom
    from pydicom.dataset import Dataset, FileMetaDataset
    from pydicom.sequence import Sequence
    from pydicom.uid import ExplicitVRLittleEndian, generate_uid
except ImportError as e:
    print(f"SKIP: pydicom cross-check needs python3-pydicom and python3-numpy ({e})")
    sys.exit(77)

failures = []


def info(path, voxel=None):
    args = [PHASECAST, "info", "--json", str(path)]
    if voxel is not None:
        args[3:3] = ["--voxel", *map(str, voxel)]
    out = subprocess.run(args, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"phasecast exited {out.returncode}: {out.stderr.strip()}")
    return json.loads(out.stdout)[0]


# ---- what pydicom says, computed here from the tags -------------------------------------------

def frame_geometry(ds):
    """(positions per frame, row, column, pixel spacing x/y) from pydicom's reading of the tags."""
    frames = int(ds.get("NumberOfFrames", 1))
    shared = ds.SharedFunctionalGroupsSequence[0] if "SharedFunctionalGroupsSequence" in ds else None
    per_frame = ds.PerFrameFunctionalGroupsSequence if "PerFrameFunctionalGroupsSequence" in ds else None

    def macro(name, k):
        for groups in ([per_frame[k]] if per_frame else []) + ([shared] if shared else []):
            if name in groups:
                return groups[name][0]
        return None

    if per_frame:
        positions = [np.array(macro("PlanePositionSequence", k).ImagePositionPatient, float) for k in range(frames)]
        o = np.array(macro("PlaneOrientationSequence", 0).ImageOrientationPatient, float)
        ps = macro("PixelMeasuresSequence", 0).PixelSpacing
    else:
        p = np.array(ds.get("ImagePositionPatient", [0, 0, 0]), float)
        o = np.array(ds.get("ImageOrientationPatient", [1, 0, 0, 0, 1, 0]), float)
        ps = ds.get("PixelSpacing", [1.0, 1.0])
        normal = np.cross(o[:3], o[3:])
        offsets = [float(v) for v in ds.get("GridFrameOffsetVector", [])] or [0.0] * frames
        base = 0.0 if offsets[0] == 0.0 else float(np.dot(p, normal))
        positions = [p + normal * (d - base) for d in offsets]
    return positions, o[:3], o[3:], (float(ps[1]), float(ps[0]))


def triggers(ds, k):
    if "PerFrameFunctionalGroupsSequence" in ds:
        g = ds.PerFrameFunctionalGroupsSequence[k]
        if "CardiacSynchronizationSequence" in g:
            return float(g.CardiacSynchronizationSequence[0].NominalCardiacTriggerDelayTime)
        return None
    return float(ds.TriggerTime) if "TriggerTime" in ds else None


def expected_stack(slices):
    """slices: list of (position, trigger or None, pixels 2D, row, column, spacing). Returns the
    grid as DICOM defines it: sorted along the normal, phases by trigger within each position."""
    row, column, spacing = slices[0][3], slices[0][4], slices[0][5]
    normal = np.cross(row, column)
    normal /= np.linalg.norm(normal)
    along = sorted({round(float(np.dot(s[0], normal)), 3) for s in slices})
    groups = [[s for s in slices if abs(float(np.dot(s[0], normal)) - a) < 0.01] for a in along]
    for g in groups:
        g.sort(key=lambda s: s[1] if s[1] is not None else 0.0)
    pitch = (along[-1] - along[0]) / (len(along) - 1) if len(along) > 1 else None
    return {"origin": groups[0][0][0], "direction": np.column_stack([row, column, normal]),
            "spacing": (spacing[0], spacing[1], pitch), "groups": groups}


def compare(name, path, expected, phases_from_triggers):
    errors = []
    j = info(path)
    if not np.allclose(j["origin"], expected["origin"], atol=1e-4):
        errors.append(f"origin {j['origin']} != pydicom's {list(expected['origin'])}")
    if not np.allclose(np.array(j["direction"]), expected["direction"], atol=1e-5):
        errors.append(f"direction {j['direction']} != pydicom's {expected['direction'].tolist()}")
    for c, s in enumerate(expected["spacing"]):
        if s is not None and abs(j["spacing"][c] - s) > 1e-4:
            errors.append(f"spacing[{c}] {j['spacing'][c]} != pydicom's {s}")
    groups = expected["groups"]
    if j["dims"][2] != len(groups) or j["frames"] != len(groups[0]):
        errors.append(f"dims {j['dims']} x {j['frames']} frames != {len(groups)} slices x {len(groups[0])} phases")
    else:
        # Frame order: the pixel at (1, 2) of slice z, phase p is pydicom's for that frame.
        for z in (0, len(groups) - 1):
            for p in (0, len(groups[0]) - 1):
                v = info(path, (1, 2, z, p))["voxel"]["values"][0]
                want = float(groups[z][p][2][2, 1])
                if abs(v - want) > 1e-6:
                    errors.append(f"voxel (1,2,{z}) phase {p}: {v} != pydicom's {want}")
        if phases_from_triggers:
            mean = [np.mean([g[p][1] for g in groups]) for p in range(len(groups[0]))]
            if j["phaseSource"] != "DICOM trigger time":
                errors.append(f"phaseSource {j['phaseSource']}")
            elif abs(j["frameTimeMs"] - (mean[-1] - mean[0]) / (len(mean) - 1)) > 1e-6:
                errors.append(f"frameTimeMs {j['frameTimeMs']} from trigger times {mean}")
    if errors:
        failures.append(f"{name}: " + "; ".join(errors))
    print(f"{'FAIL' if errors else 'ok  '} {name}: {j.get('readingPath', '')}")


def slices_of(paths):
    out = []
    for p in paths:
        ds = pydicom.dcmread(p)
        positions, row, column, spacing = frame_geometry(ds)
        pixels = ds.pixel_array.reshape((len(positions), ds.Rows, ds.Columns))
        for k, pos in enumerate(positions):
            out.append((pos, triggers(ds, k), pixels[k], row, column, spacing))
    return out


# ---- files written here with pydicom ------------------------------------------------------------

ROW = np.array([0.9, 0.3, 0.0]) / np.linalg.norm([0.9, 0.3, 0.0])
COLUMN = np.cross([0.2, 0.0, 1.0], ROW)
COLUMN /= np.linalg.norm(COLUMN)
NORMAL = np.cross(ROW, COLUMN)


def base_dataset(sop_class, frames, pixels):
    ds = Dataset()
    ds.file_meta = FileMetaDataset()
    ds.file_meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds.file_meta.MediaStorageSOPClassUID = sop_class
    ds.file_meta.MediaStorageSOPInstanceUID = generate_uid()
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = sop_class, ds.file_meta.MediaStorageSOPInstanceUID
    ds.Modality = "MR"
    ds.StudyInstanceUID, ds.SeriesInstanceUID = "1.2.826.0.1.3680043.2.1125.97", "1.2.826.0.1.3680043.2.1125.97.1"
    ds.Rows, ds.Columns = pixels.shape[-2], pixels.shape[-1]
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
    if frames > 1:
        ds.NumberOfFrames = frames
    ds.PixelData = pixels.astype("<i2").tobytes()
    return ds


def pixels_for(slice_index, phase, rows=5, columns=6):
    return (np.arange(rows * columns).reshape(rows, columns) + 1000 * slice_index + 100 * phase).astype(np.int16)


def write_series(d):
    folder = d / "series"
    folder.mkdir()
    n = 0
    for s in (2, 0, 1):  # files in no particular order
        for p in range(3):
            ds = base_dataset("1.2.840.10008.5.1.4.1.1.4", 1, pixels_for(s, p))
            ds.ImagePositionPatient = list(np.array([4.0, -7.0, 11.0]) + NORMAL * 6.5 * s)
            ds.ImageOrientationPatient = list(ROW) + list(COLUMN)
            ds.PixelSpacing = [1.25, 0.75]
            ds.TriggerTime = 250.0 * p + 2.0 * s
            ds.NominalInterval = 900
            ds.InstanceNumber = n = n + 1
            ds.save_as(folder / f"im{n}.dcm", write_like_original=False)
    return folder


def write_enhanced(d, name, slices, phases, with_triggers):
    frames = [(s, p) for p in range(phases) for s in reversed(range(slices))]
    ds = base_dataset("1.2.840.10008.5.1.4.1.1.4.1", len(frames), np.stack([pixels_for(s, p) for s, p in frames]))
    shared = Dataset()
    shared.PlaneOrientationSequence = Sequence([Dataset()])
    shared.PlaneOrientationSequence[0].ImageOrientationPatient = list(ROW) + list(COLUMN)
    shared.PixelMeasuresSequence = Sequence([Dataset()])
    shared.PixelMeasuresSequence[0].PixelSpacing = [1.6, 1.4]
    shared.PixelMeasuresSequence[0].SliceThickness = 8.0
    ds.SharedFunctionalGroupsSequence = Sequence([shared])
    per_frame = []
    for s, p in frames:
        g = Dataset()
        g.PlanePositionSequence = Sequence([Dataset()])
        g.PlanePositionSequence[0].ImagePositionPatient = list(np.array([-30.0, 12.0, 5.0]) + NORMAL * 7.5 * s)
        if with_triggers:
            g.CardiacSynchronizationSequence = Sequence([Dataset()])
            g.CardiacSynchronizationSequence[0].NominalCardiacTriggerDelayTime = 160.0 * p + 3.0 * s
            g.CardiacSynchronizationSequence[0].RRIntervalTimeNominal = 800.0
        g.FrameContentSequence = Sequence([Dataset()])
        g.FrameContentSequence[0].TemporalPositionIndex = p + 1
        g.FrameContentSequence[0].DimensionIndexValues = [s + 1, p + 1]
        per_frame.append(g)
    ds.PerFrameFunctionalGroupsSequence = Sequence(per_frame)
    ds.save_as(d / name, write_like_original=False)
    return d / name


def write_grid_offsets(d):
    ds = base_dataset("1.2.840.10008.5.1.4.1.1.4", 3, np.stack([pixels_for(2 - f, 0) for f in range(3)]))
    ds.ImagePositionPatient = [10.0, -20.0, 30.0]
    ds.ImageOrientationPatient = list(ROW) + list(COLUMN)
    ds.PixelSpacing = [0.9, 1.1]
    ds.GridFrameOffsetVector = [0.0, -4.0, -8.0]
    ds.save_as(d / "grid.dcm", write_like_original=False)
    return d / "grid.dcm"


def check_real_cine(path):
    """A real multi-frame cine of one plane: geometry as its tags say (or DICOM's defaults),
    frames in file order, the frame time as stored."""
    ds = pydicom.dcmread(path)
    j = info(path)
    errors = []
    frames = int(ds.get("NumberOfFrames", 1))
    if j["dims"] != [int(ds.Columns), int(ds.Rows), 1] or j["frames"] != frames:
        errors.append(f"dims {j['dims']} x {j['frames']}")
    origin = [float(v) for v in ds.get("ImagePositionPatient", [0, 0, 0])]
    if not np.allclose(j["origin"], origin, atol=1e-4):
        errors.append(f"origin {j['origin']} != {origin}")
    o = np.array(ds.get("ImageOrientationPatient", [1, 0, 0, 0, 1, 0]), float)
    if not np.allclose(np.array(j["direction"])[:, :2], np.column_stack([o[:3], o[3:]]), atol=1e-5):
        errors.append(f"direction {j['direction']}")
    if "PixelSpacing" in ds and not np.allclose(j["spacing"][:2], [float(ds.PixelSpacing[1]), float(ds.PixelSpacing[0])], atol=1e-6):
        errors.append(f"spacing {j['spacing']}")
    if "FrameTime" in ds and abs(j["frameTimeMs"] - float(ds.FrameTime)) > 1e-6:
        errors.append(f"frameTimeMs {j['frameTimeMs']} != Frame Time {ds.FrameTime}")
    if ds.PhotometricInterpretation.startswith("MONOCHROME"):
        pixels = ds.pixel_array.reshape((frames, ds.Rows, ds.Columns))
        for k in (0, frames // 2, frames - 1):
            x, y = int(ds.Columns) // 2, int(ds.Rows) // 3
            v = info(path, (x, y, 0, k))["voxel"]["values"][0]
            want = float(pixels[k, y, x]) * float(ds.get("RescaleSlope", 1)) + float(ds.get("RescaleIntercept", 0))
            if abs(v - want) > 1e-6:
                errors.append(f"frame {k} pixel ({x},{y}): {v} != pydicom's {want}")
    if errors:
        failures.append(f"{path.name}: " + "; ".join(errors))
    print(f"{'FAIL' if errors else 'ok  '} {path.name} (real): {j.get('readingPath', '')}")


def main(data_dir):
    with tempfile.TemporaryDirectory(prefix="phasecast-pydicom-") as tmp:
        d = Path(tmp)
        series = write_series(d)
        compare("series folder, 3 slices x 3 phases", series, expected_stack(slices_of(sorted(series.iterdir()))), True)
        cine = write_enhanced(d, "enhanced-cine.dcm", 2, 5, True)
        compare("enhanced MR cine, 2 slices x 5 phases", cine, expected_stack(slices_of([cine])), True)
        volume = write_enhanced(d, "enhanced-volume.dcm", 4, 1, False)
        compare("enhanced MR volume, 4 slices", volume, expected_stack(slices_of([volume])), False)
        grid = write_grid_offsets(d)
        compare("classic multi-frame with Grid Frame Offset Vector", grid, expected_stack(slices_of([grid])), False)
    real = sorted(Path(data_dir).glob("*/*.dcm")) if Path(data_dir).is_dir() else []
    if not real:
        print(f"note: no real DICOM files under {data_dir}; only the written ones were checked")
    for path in real:
        check_real_cine(path)
    if failures:
        print("\n".join(failures))
        print(f"{len(failures)} pydicom cross-check(s) failed")
        return 1
    print("every DICOM file reads as pydicom's tags say")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    PHASECAST = sys.argv[1]
    sys.exit(main(sys.argv[2]))
