#include "io/dicom/DicomMultiFrame.h"

#include "io/CardiacTiming.h"
#include "io/FramePhases.h"
#include "io/InputError.h"
#include "io/dicom/SliceStack.h"

#include <algorithm>
#include <cstring>
#include <numeric>

// Why not gdcm::ImageHelper for the geometry (Debian's GDCM 3.0.21): on an Enhanced MR cine of
// two positions x 5 phases whose shared Pixel Measures say 1.6\1.4 mm, GetSpacingValue() prints
// "This Enhanced Multiframe is not supported for now" (ComputeZSpacingFromIPP) and returns
// 1 1 1, in-plane spacing included; GetOriginValue() returns the first *stored* frame's
// position, not the lowest slice's; a classic MR multi-frame with a Grid Frame Offset Vector also
// gets 1 1 1 (GDCM reads that vector for RT Dose only). The per-frame values are therefore read
// here from the functional groups with gdcm::Attribute (io/dicom/DicomFrameInfo.cpp) and stacked with
// the series rules. Cases: tests/io/DicomMultiFrameTest.cpp.

namespace phasecast::io {

using namespace fusion;

namespace {

constexpr const char* kPerFrameTag = "(5200,9230) Per-frame Functional Groups Sequence";
constexpr const char* kPositionTag = "(0020,0032) Image Position (Patient)";
constexpr const char* kOrientationTag = "(0020,0037) Image Orientation (Patient)";
// Frames whose positions along the normal differ by less than this are the same slice.
constexpr double kSamePositionMm = 0.01;

enum class PhaseKey { TriggerDelay, TemporalPosition, DimensionIndex, FrameOrder };

const char* phaseKeyName(PhaseKey k) {
    switch (k) {
    case PhaseKey::TriggerDelay: return "trigger delay";
    case PhaseKey::TemporalPosition: return "temporal position index";
    case PhaseKey::DimensionIndex: return "dimension index";
    case PhaseKey::FrameOrder: return "frame order";
    }
    return "";
}

PhaseKey phaseKeyOf(const std::vector<DicomFrameInfo>& frames) {
    const auto all = [&](auto has) { return std::all_of(frames.begin(), frames.end(), has); };
    if (all([](const DicomFrameInfo& f) { return f.triggerDelayMs.has_value(); })) return PhaseKey::TriggerDelay;
    if (all([](const DicomFrameInfo& f) { return f.temporalPositionIndex.has_value(); })) return PhaseKey::TemporalPosition;
    if (all([](const DicomFrameInfo& f) { return !f.dimensionIndex.empty(); })) return PhaseKey::DimensionIndex;
    return PhaseKey::FrameOrder;
}

// a before b within one position, by the phase key.
bool phaseBefore(const DicomFrameInfo& a, const DicomFrameInfo& b, PhaseKey key) {
    switch (key) {
    case PhaseKey::TriggerDelay: return *a.triggerDelayMs < *b.triggerDelayMs;
    case PhaseKey::TemporalPosition: return *a.temporalPositionIndex < *b.temporalPositionIndex;
    case PhaseKey::DimensionIndex: return a.dimensionIndex < b.dimensionIndex;
    case PhaseKey::FrameOrder: return false;  // stable sort keeps the frame order
    }
    return false;
}

SlicePlane commonPlane(const MultiFrameStack& in) {
    const DicomHeader& h = in.header;
    SlicePlane plane;
    plane.columns = h.columns;
    plane.rows = h.rows;
    const DicomFrameInfo& first = in.frames.front();
    const auto row = first.rowDirection ? first.rowDirection : h.rowDirection;
    const auto column = first.columnDirection ? first.columnDirection : h.columnDirection;
    if (!row || !column) throw InputError(h.file, kOrientationTag, "missing: the frames cannot be stacked");
    plane.rowDirection = *row;
    plane.columnDirection = *column;
    const auto spacing = first.pixelSpacing ? first.pixelSpacing : h.pixelSpacing;
    if (spacing) plane.pixelSpacing = *spacing;
    for (std::size_t f = 0; f < in.frames.size(); ++f) {
        const DicomFrameInfo& i = in.frames[f];
        const std::string& frame = in.frameNames[f];
        if (!i.position) throw InputError(h.file, kPositionTag, frame + " has no position");
        if ((i.rowDirection && glm::length(*i.rowDirection - *row) > 1e-4) ||
            (i.columnDirection && glm::length(*i.columnDirection - *column) > 1e-4))
            throw InputError(h.file, kOrientationTag, frame + "'s orientation differs from frame 1's: the frames are not parallel");
        if (i.pixelSpacing && spacing && glm::length(*i.pixelSpacing - *spacing) > 1e-4 * glm::length(*spacing))
            throw InputError(h.file, "(0028,0030) Pixel Spacing", frame + "'s differs from frame 1's");
    }
    return plane;
}

// Frame indices grouped by position along the normal (ascending), each group in phase order.
std::vector<std::vector<std::size_t>> slicesAndPhases(const MultiFrameStack& in, const dvec3& normal, PhaseKey key) {
    const DicomHeader& h = in.header;
    const auto& info = in.frames;
    const auto& names = in.frameNames;
    std::vector<std::size_t> order(info.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    const auto along = [&](std::size_t i) { return distanceAlong(*info[i].position, normal); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return along(a) < along(b); });
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i : order) {
        if (groups.empty() || along(i) - along(groups.back().front()) > kSamePositionMm) groups.emplace_back();
        else if (glm::length(*info[i].position - *info[groups.back().front()].position) > kSamePositionMm)
            throw InputError(h.file, kPositionTag, names[i] + " lies in the plane of " + names[groups.back().front()] +
                                                       " but shifted within it");
        groups.back().push_back(i);
    }
    for (auto& g : groups) {
        std::sort(g.begin(), g.end());  // frame order first: the tie-break of FrameOrder
        std::stable_sort(g.begin(), g.end(), [&](std::size_t a, std::size_t b) { return phaseBefore(info[a], info[b], key); });
        if (g.size() != groups.front().size())
            throw InputError(h.file, kPerFrameTag, "the position of " + names[g.front()] + " holds " + std::to_string(g.size()) +
                                                       " frames, that of " + names[groups.front().front()] + " " +
                                                       std::to_string(groups.front().size()) + ": every slice needs one frame per phase");
        for (std::size_t k = 1; k < g.size() && key != PhaseKey::FrameOrder; ++k)
            if (!phaseBefore(info[g[k - 1]], info[g[k]], key))
                throw InputError(h.file, kPerFrameTag, names[g[k - 1]] + " and " + names[g[k]] + " share a position and a " +
                                                           phaseKeyName(key) + ": the phases cannot be told apart");
    }
    return groups;
}

// Per-frame rescale: one for all keeps the stored type, else float32 physical values.
struct Rescale {
    bool uniform = true;
    double slope = 1.0, intercept = 0.0;
};

Rescale rescaleOf(const MultiFrameStack& in) {
    Rescale r{true, in.header.rescaleSlope, in.header.rescaleIntercept};
    const DicomFrameInfo& first = in.frames.front();
    if (first.rescaleSlope) r.slope = *first.rescaleSlope;
    if (first.rescaleIntercept) r.intercept = *first.rescaleIntercept;
    for (const DicomFrameInfo& f : in.frames)
        if (f.rescaleSlope.value_or(r.slope) != r.slope || f.rescaleIntercept.value_or(r.intercept) != r.intercept) r.uniform = false;
    return r;
}

template <typename T> void toPhysical(const std::byte* src, std::size_t n, double slope, double intercept, std::byte* dst) {
    for (std::size_t i = 0; i < n; ++i) {
        T v;
        std::memcpy(&v, src + i * sizeof(T), sizeof(T));
        const float f = float(double(v) * slope + intercept);
        std::memcpy(dst + i * 4, &f, 4);
    }
}

void copyPhysical(const MultiFrameStack& in, std::size_t frame, const Rescale& common, std::byte* dst) {
    const std::size_t n = std::size_t(in.header.columns) * std::size_t(in.header.rows) * std::size_t(in.components);
    const std::byte* src = in.pixels[frame]->data();
    const DicomFrameInfo& info = in.frames[frame];
    const double s = info.rescaleSlope.value_or(common.slope), b = info.rescaleIntercept.value_or(common.intercept);
    switch (in.scalarType) {
    case ScalarType::UInt8: toPhysical<std::uint8_t>(src, n, s, b, dst); break;
    case ScalarType::Int8: toPhysical<std::int8_t>(src, n, s, b, dst); break;
    case ScalarType::UInt16: toPhysical<std::uint16_t>(src, n, s, b, dst); break;
    case ScalarType::Int16: toPhysical<std::int16_t>(src, n, s, b, dst); break;
    case ScalarType::Float32: toPhysical<float>(src, n, s, b, dst); break;
    }
}

// Phases from the trigger delays (mean over the slices of each phase), as for a series.
void phaseFromTriggers(const MultiFrameStack& in, const std::vector<std::vector<std::size_t>>& groups, VolumeSequence& seq) {
    const DicomHeader& h = in.header;
    const std::size_t phases = groups.front().size();
    std::vector<double> triggers(phases, 0.0);
    for (std::size_t p = 0; p < phases; ++p) {
        for (const auto& g : groups) triggers[p] += *in.frames[g[p]].triggerDelayMs;
        triggers[p] /= double(groups.size());
    }
    double rrNominal = h.nominalIntervalMs;
    for (const DicomFrameInfo& f : in.frames)
        if (rrNominal <= 0.0 && f.rrIntervalMs && *f.rrIntervalMs > 0.0) rrNominal = *f.rrIntervalMs;
    const double rr = rrIntervalMs(triggers, rrNominal, h.heartRateBpm);
    if (!(rr > 0.0)) return;
    assignGatedPhases(seq, triggers, rr);
}

}  // namespace

bool isMultiFrameStack(const DicomHeader& h) {
    if (h.frameInfo.size() < 2) return false;
    return h.framePositionsVary ||
           std::all_of(h.frameInfo.begin(), h.frameInfo.end(), [](const DicomFrameInfo& f) { return f.triggerDelayMs.has_value(); });
}

MultiFrameStack stackOf(DicomObject obj) {
    MultiFrameStack in;
    in.header = std::move(obj.header);
    in.frames = in.header.frameInfo;
    in.pixels = std::move(obj.frames);
    in.scalarType = obj.scalarType;
    in.components = obj.components;
    in.source = in.header.frameInfoSource;
    for (std::size_t f = 0; f < in.frames.size(); ++f) in.frameNames.push_back("frame " + std::to_string(f + 1));
    if (in.pixels.size() != in.frames.size())
        throw InputError(in.header.file, kPerFrameTag, "describes " + std::to_string(in.frames.size()) + " frames, the pixel data holds " +
                                                           std::to_string(in.pixels.size()));
    return in;
}

VolumeSequence readDicomMultiFrameStack(DicomObject obj) {
    MultiFrameStack in = stackOf(std::move(obj));
    return stackFrames(in, in.header.file);
}

VolumeSequence stackFrames(MultiFrameStack& in, const std::filesystem::path& where) {
    const DicomHeader& h = in.header;
    const SlicePlane plane = commonPlane(in);
    const dvec3 normal = sliceNormal(plane, h.file);
    const PhaseKey key = phaseKeyOf(in.frames);
    const auto groups = slicesAndPhases(in, normal, key);
    const std::size_t slices = groups.size(), phases = groups.front().size();
    std::vector<dvec3> positions;
    for (const auto& g : groups) positions.push_back(*in.frames[g.front()].position);
    const double single = h.spacingBetweenSlices > 0.0 ? h.spacingBetweenSlices : h.sliceThickness;
    const SliceStack stack = stackSlices(positions, plane, single, where);

    const Rescale rescale = rescaleOf(in);
    VolumeSequence seq;
    seq.geometry = stack.geometry;
    seq.spatiallyCalibrated = h.pixelSpacing.has_value() || in.frames.front().pixelSpacing.has_value();
    seq.components = in.components;
    seq.scalarType = rescale.uniform ? in.scalarType : ScalarType::Float32;
    seq.rescaleSlope = rescale.uniform ? rescale.slope : 1.0;
    seq.rescaleIntercept = rescale.uniform ? rescale.intercept : 0.0;
    if (std::uint64_t(seq.bytesPerFrame()) * phases > MaxImageBytes)
        throw InputError(where, "", "the frames would take " + std::to_string((std::uint64_t(seq.bytesPerFrame()) * phases) >> 20) +
                                        " MiB, beyond the limit");
    const std::size_t sliceBytes = seq.bytesPerFrame() / slices;
    for (std::size_t p = 0; p < phases; ++p) {
        auto volume = std::make_shared<std::vector<std::byte>>(seq.bytesPerFrame());
        for (std::size_t z = 0; z < slices; ++z) {
            const std::size_t frame = groups[stack.order[z]][p];
            std::byte* dst = volume->data() + z * sliceBytes;
            if (rescale.uniform) std::memcpy(dst, in.pixels[frame]->data(), sliceBytes);
            else copyPhysical(in, frame, rescale, dst);
        }
        seq.frames.push_back(std::move(volume));
    }
    in.pixels.clear();
    seq.setEvenPhases();
    if (key == PhaseKey::TriggerDelay && phases > 1) phaseFromTriggers(in, groups, seq);
    seq.readReport.path = "DICOM multi-frame by " + in.source + ": " + std::to_string(slices) + " slice(s) x " +
                          std::to_string(phases) + " phase(s), phases by " + phaseKeyName(key);
    seq.readReport.sopClassUid = h.sopClassUid;
    if (in.frames.front().volumeFrameOfReference)
        seq.readReport.notes.push_back("placed by Image Position/Orientation (Volume): the Volume Frame of Reference, taken as the world");
    validateRead(seq, where);
    return seq;
}

}  // namespace phasecast::io
