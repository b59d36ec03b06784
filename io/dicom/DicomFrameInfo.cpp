#include "io/dicom/DicomFrameInfo.h"

#include "io/dicom/DicomTags.h"
#include "io/dicom/DicomValues.h"
#include "io/InputError.h"

#include <gdcmAttribute.h>

#include <cmath>

namespace phasecast::io {

namespace {

// Binary values (FD, UL) through GDCM's typed attributes, which know their VR; empty when absent.
template <std::uint16_t Group, std::uint16_t Element>
std::optional<double> binaryValue(const gdcm::DataSet* ds) {
    const gdcm::Tag tag(Group, Element);
    if (!ds || !ds->FindDataElement(tag) || ds->GetDataElement(tag).IsEmpty()) return std::nullopt;
    gdcm::Attribute<Group, Element> a;
    a.SetFromDataElement(ds->GetDataElement(tag));
    return double(a.GetValue());
}

std::vector<long long> dimensionIndexValues(const gdcm::DataSet* ds) {
    const gdcm::Tag tag(0x0020, 0x9157);
    std::vector<long long> out;
    if (!ds || !ds->FindDataElement(tag) || ds->GetDataElement(tag).IsEmpty()) return out;
    gdcm::Attribute<0x0020, 0x9157> a;
    a.SetFromDataElement(ds->GetDataElement(tag));
    for (unsigned i = 0; i < a.GetNumberOfValues(); ++i) out.push_back((long long)a.GetValue(i));
    return out;
}

// Image Position/Orientation (Patient) from the plane macros, else Image Position/Orientation
// (Volume) from the volume macros of an Enhanced US Volume (binary FD values, through GDCM's
// typed attributes), in its Volume Frame of Reference.
void readPlacement(const gdcm::DataSet& ds, std::size_t frame, const std::filesystem::path& file, DicomFrameInfo& f) {
    if (const gdcm::DataSet* g = functionalGroup(ds, tags::PlanePositionSequence, frame))
        f.position = dicomVec3(dicomNumbers(*g, tags::ImagePosition, file), tags::ImagePosition, file);
    std::vector<double> o;
    if (const gdcm::DataSet* g = functionalGroup(ds, tags::PlaneOrientationSequence, frame)) o = dicomNumbers(*g, tags::ImageOrientation, file);
    if (!f.position)
        if (const gdcm::DataSet* g = functionalGroup(ds, tags::PlanePositionVolumeSequence, frame); g && g->FindDataElement(tags::ImagePositionVolume)) {
            gdcm::Attribute<0x0020, 0x9301> a;
            a.SetFromDataElement(g->GetDataElement(tags::ImagePositionVolume));
            f.position = dvec3(a.GetValue(0), a.GetValue(1), a.GetValue(2));
            f.volumeFrameOfReference = true;
        }
    if (o.empty())
        if (const gdcm::DataSet* g = functionalGroup(ds, tags::PlaneOrientationVolumeSequence, frame); g && g->FindDataElement(tags::ImageOrientationVolume)) {
            gdcm::Attribute<0x0020, 0x9302> a;
            a.SetFromDataElement(g->GetDataElement(tags::ImageOrientationVolume));
            for (unsigned i = 0; i < 6; ++i) o.push_back(a.GetValue(i));
        }
    if (!o.empty() && o.size() != 6) throw InputError(file, tagName(tags::ImageOrientation), "expected 6 direction cosines");
    for (double v : o)
        if (!std::isfinite(v)) throw InputError(file, tagName(tags::ImageOrientation), "the direction cosines must be finite");
    if (f.position && !(std::isfinite(f.position->x) && std::isfinite(f.position->y) && std::isfinite(f.position->z)))
        throw InputError(file, tagName(tags::ImagePosition), "the position must be finite");
    if (o.size() == 6) {
        f.rowDirection = dvec3(o[0], o[1], o[2]);
        f.columnDirection = dvec3(o[3], o[4], o[5]);
    }
}

DicomFrameInfo frameFromGroups(const gdcm::DataSet& ds, std::size_t frame, const std::filesystem::path& file) {
    DicomFrameInfo f;
    readPlacement(ds, frame, file, f);
    if (const gdcm::DataSet* g = functionalGroup(ds, tags::PixelMeasuresSequence, frame)) {
        const auto v = dicomNumbers(*g, tags::PixelSpacing, file);
        if (!v.empty() && (v.size() != 2 || !(v[0] > 0.0 && v[1] > 0.0)))
            throw InputError(file, tagName(tags::PixelSpacing), "expected two positive numbers (row and column spacing)");
        if (v.size() == 2) f.pixelSpacing = dvec2(v[1], v[0]);  // row spacing (y) first
    }
    const gdcm::DataSet* cardiac = functionalGroup(ds, tags::CardiacSynchronizationSequence, frame);
    f.triggerDelayMs = binaryValue<0x0020, 0x9153>(cardiac);  // Nominal Cardiac Trigger Delay Time
    f.rrIntervalMs = binaryValue<0x0020, 0x9251>(cardiac);    // R-R Interval Time Nominal
    if (f.triggerDelayMs && !(*f.triggerDelayMs >= 0.0))
        throw InputError(file, "(0020,9153) Nominal Cardiac Trigger Delay Time", "must not be negative");
    const gdcm::DataSet* content = functionalGroup(ds, tags::FrameContentSequence, frame);
    if (const auto t = binaryValue<0x0020, 0x9128>(content)) f.temporalPositionIndex = (long long)*t;
    f.dimensionIndex = dimensionIndexValues(content);
    if (const gdcm::DataSet* g = functionalGroup(ds, tags::PixelValueTransformationSequence, frame)) {
        f.rescaleSlope = dicomNumber(*g, tags::RescaleSlope, file);
        f.rescaleIntercept = dicomNumber(*g, tags::RescaleIntercept, file);
        if (f.rescaleSlope && *f.rescaleSlope == 0.0) f.rescaleSlope = 1.0;  // a writer's "unset"
    }
    return f;
}

}  // namespace

std::vector<DicomFrameInfo> readFrameInfo(const gdcm::DataSet& ds, int frames, const std::filesystem::path& file,
                                          std::string& source) {
    std::vector<DicomFrameInfo> out;
    if (ds.FindDataElement(tags::PerFrameFunctionalGroups)) {
        // An enhanced object: one item of macros per frame (PS3.3 C.7.6.16). An empty sequence,
        // or items with nothing in them, say nothing of where the frames lie; they are not a
        // cine at the origin.
        const std::size_t items = dicomItemCount(ds, tags::PerFrameFunctionalGroups);
        if (items != std::size_t(frames))
            throw InputError(file, tagName(tags::PerFrameFunctionalGroups),
                             "has " + std::to_string(items) + " items for " + std::to_string(frames) + " frames");
        bool anyMacro = false;
        for (std::size_t f = 1; f <= items && !anyMacro; ++f) anyMacro = !dicomItem(ds, tags::PerFrameFunctionalGroups, f)->IsEmpty();
        const gdcm::DataSet* shared = dicomItem(ds, tags::SharedFunctionalGroups);
        const bool sharedPlacement = shared && (dicomItem(*shared, tags::PlanePositionSequence) || dicomItem(*shared, tags::PlanePositionVolumeSequence));
        if (!anyMacro && !sharedPlacement)
            throw InputError(file, tagName(tags::PerFrameFunctionalGroups),
                             "its " + std::to_string(items) + " items are all empty, and no shared Plane Position says where the frames lie");
        source = "functional groups";
        for (std::size_t f = 1; f <= items; ++f) out.push_back(frameFromGroups(ds, f, file));
        return out;
    }
    // A classic multi-frame object whose frames are slices (RT Dose, some NM and CT exports):
    // frame k lies at Image Position + offset[k] along the normal of the Image Orientation.
    const std::vector<double> offsets = dicomNumbers(ds, tags::GridFrameOffsetVector, file);
    if (offsets.empty()) return out;
    if (offsets.size() != std::size_t(frames))
        throw InputError(file, tagName(tags::GridFrameOffsetVector),
                         "has " + std::to_string(offsets.size()) + " offsets for " + std::to_string(frames) + " frames");
    const auto p = dicomVec3(dicomNumbers(ds, tags::ImagePosition, file), tags::ImagePosition, file);
    const auto o = dicomNumbers(ds, tags::ImageOrientation, file);
    if (!p || o.size() != 6)
        throw InputError(file, tagName(tags::GridFrameOffsetVector), "needs Image Position and Image Orientation (Patient)");
    const dvec3 row(o[0], o[1], o[2]), column(o[3], o[4], o[5]);
    const dvec3 normal = glm::cross(row, column);
    if (!(glm::length(normal) > 0.5)) throw InputError(file, tagName(tags::ImageOrientation), "the directions are degenerate");
    // PS3.3 C.8.8.3.2: offsets relative to the Image Position (first value 0) or, when the first
    // is not 0, absolute along the normal (the position's own component counted once).
    const double base = offsets.front() == 0.0 ? 0.0 : glm::dot(*p, glm::normalize(normal));
    source = tagName(tags::GridFrameOffsetVector);
    for (double d : offsets) {
        DicomFrameInfo f;
        f.position = *p + glm::normalize(normal) * (d - base);
        out.push_back(f);
    }
    return out;
}

}  // namespace phasecast::io
