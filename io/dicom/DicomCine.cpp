// One DICOM file as a sequence of one plane: a single image, or a multi-frame cine (ultrasound,
// MR cine); a multi-frame object whose frames are slices goes to io/dicom/DicomMultiFrame.h. Geometry from Image Position/Orientation (Patient), timing from Frame Time or the
// Frame Time Vector with the rule of io/CardiacTiming.h.
#include "io/dicom/DicomReader.h"

#include "io/CardiacTiming.h"
#include "io/FramePhases.h"
#include "io/dicom/DicomMultiFrame.h"
#include "io/dicom/DicomObject.h"
#include "io/dicom/DicomUltrasoundRegions.h"
#include "io/InputError.h"
#include "io/dicom/SliceStack.h"

#include <numeric>

namespace phasecast::io {

using namespace fusion;

namespace {

void placePlane(const DicomHeader& h, VolumeSequence& seq) {
    SlicePlane plane;
    plane.columns = h.columns;
    plane.rows = h.rows;
    seq.spatiallyCalibrated = h.pixelSpacing.has_value();
    if (h.pixelSpacing) plane.pixelSpacing = *h.pixelSpacing;
    if (h.rowDirection && h.columnDirection) {
        plane.rowDirection = *h.rowDirection;
        plane.columnDirection = *h.columnDirection;
    }
    const double thickness = h.sliceThickness > 0.0 ? h.sliceThickness : h.spacingBetweenSlices;
    const SliceStack stack = stackSlices({h.position.value_or(dvec3(0.0))}, plane, thickness, h.file);
    seq.geometry = stack.geometry;
}

void timeFrames(const DicomHeader& h, VolumeSequence& seq) {
    const int n = int(seq.frames.size());
    std::vector<double> starts;
    if (n > 1 && int(h.frameTimeVectorMs.size()) == n) {
        starts = frameStartsFromVector(h.frameTimeVectorMs);
        seq.frameTimeMs = starts.back() / double(n - 1);
    } else if (n > 1 && h.frameTimeMs > 0.0) {
        starts = evenFrameStarts(n, h.frameTimeMs);
        seq.frameTimeMs = h.frameTimeMs;
    }
    if (starts.empty() || !(starts.back() > 0.0)) {
        seq.setEvenPhases();
        return;
    }
    // The R-R interval where the file states one (Nominal Interval, else Heart Rate); without
    // it the cine is taken as one cycle, and says so (cycleAssumed).
    const double rr = rrIntervalMs({}, h.nominalIntervalMs, h.heartRateBpm);
    assignCinePhases(seq, starts, rr > 0.0 ? 60000.0 / rr : 0.0);
}

}  // namespace

VolumeSequence readDicomFile(const std::filesystem::path& file, const Progress& progress) {
    if (progress) progress(0.0, "reading DICOM");
    DicomObject obj = readDicomObject(file);
    if (isMultiFrameStack(obj.header)) {
        VolumeSequence seq = readDicomMultiFrameStack(std::move(obj));
        if (progress) progress(1.0, "reading DICOM");
        return seq;
    }
    const DicomHeader& h = obj.header;
    VolumeSequence seq;
    seq.readReport.path = h.isMultiFrame() ? "DICOM cine (one plane, " + std::to_string(h.frames) + " frames)" : "DICOM single image";
    seq.readReport.sopClassUid = h.sopClassUid;
    seq.scalarType = obj.scalarType;
    seq.components = obj.components;
    seq.rescaleSlope = h.rescaleSlope;
    seq.rescaleIntercept = h.rescaleIntercept;
    seq.frames = std::move(obj.frames);
    placePlane(h, seq);
    timeFrames(h, seq);
    // Ultrasound: phases by R wave (0018,6060), and where the pixel scale came from as a note
    // (`info` shows it). Whether a missing scale needs a warning is the scene's to say: a scene
    // may give one (io/UserCalibration.h, pixelScaleWarnings).
    if (h.modality == "US") seq.readReport.notes.push_back(applyUltrasoundCineFields(readUltrasoundCineFields(file), seq, file));
    validateRead(seq, file);
    if (progress) progress(1.0, "reading DICOM");
    return seq;
}

}  // namespace phasecast::io
