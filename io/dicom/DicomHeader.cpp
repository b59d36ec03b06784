#include "io/dicom/DicomHeader.h"

#include "io/dicom/DicomFrameInfo.h"
#include "io/dicom/DicomPreflight.h"
#include "io/dicom/DicomTags.h"
#include "io/dicom/DicomUltrasoundRegions.h"
#include "io/dicom/DicomValues.h"
#include "io/dicom/GdcmMessages.h"
#include "io/InputError.h"

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>
#include <gdcmReader.h>

#include <cmath>

namespace phasecast::io {

namespace {

const gdcm::Tag kUltrasoundRegions(0x0018, 0x6011);

// A binary unsigned short (US) element, decoded by GDCM with its dictionary VR.
template <std::uint16_t Group, std::uint16_t Element>
std::optional<int> ushortValue(const gdcm::DataSet& ds) {
    const gdcm::Tag tag(Group, Element);
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return std::nullopt;
    gdcm::Attribute<Group, Element> a;
    a.SetFromDataElement(ds.GetDataElement(tag));
    return int(a.GetValue());
}

void readGeometry(const gdcm::DataSet& ds, DicomHeader& h, const std::filesystem::path& file) {
    const gdcm::Tag ipp = tags::ImagePosition, iop = tags::ImageOrientation, ps = tags::PixelSpacing;
    const gdcm::DataSet* positionSet = &ds;
    const gdcm::DataSet* orientationSet = &ds;
    const gdcm::DataSet* measuresSet = &ds;
    if (!ds.FindDataElement(ipp))
        if (const auto* g = functionalGroup(ds, tags::PlanePositionSequence)) positionSet = g;
    if (!ds.FindDataElement(iop))
        if (const auto* g = functionalGroup(ds, tags::PlaneOrientationSequence)) orientationSet = g;
    if (!ds.FindDataElement(ps))
        if (const auto* g = functionalGroup(ds, tags::PixelMeasuresSequence)) measuresSet = g;

    h.position = dicomVec3(dicomNumbers(*positionSet, ipp, file), ipp, file);
    const auto o = dicomNumbers(*orientationSet, iop, file);
    if (!o.empty()) {
        if (o.size() != 6) throw InputError(file, tagName(iop), "expected 6 direction cosines");
        h.rowDirection = dvec3(o[0], o[1], o[2]);
        h.columnDirection = dvec3(o[3], o[4], o[5]);
    }

    // Pixel Spacing is "row spacing \ column spacing": the y step first.
    const auto setSpacing = [&](const std::vector<double>& v, const gdcm::Tag& tag) {
        if (v.size() != 2 || !(v[0] > 0.0 && v[1] > 0.0))
            throw InputError(file, tagName(tag), "expected two positive numbers (row and column spacing)");
        h.pixelSpacing = dvec2(v[1], v[0]);
        h.pixelSpacingSource = tagName(tag);
    };
    if (auto v = dicomNumbers(*measuresSet, ps, file); !v.empty()) {
        setSpacing(v, ps);
    } else if (auto w = dicomNumbers(ds, tags::ImagerPixelSpacing, file); !w.empty()) {
        setSpacing(w, tags::ImagerPixelSpacing);
    } else if (const auto region = calibratingRegion(h.ultrasoundRegions)) {
        // Ultrasound calibration: the 2D region whose both axes are in cm.
        h.pixelSpacing = regionPixelMm(*region);
        h.pixelSpacingSource = tagName(kUltrasoundRegions);
    }
    h.sliceThickness = dicomNumber(*measuresSet, tags::SliceThickness, file).value_or(0.0);
    if (h.sliceThickness <= 0.0) h.sliceThickness = dicomNumber(ds, tags::SliceThickness, file).value_or(0.0);
    h.spacingBetweenSlices = dicomNumber(*measuresSet, tags::SpacingBetweenSlices, file).value_or(0.0);
    if (h.spacingBetweenSlices <= 0.0) h.spacingBetweenSlices = dicomNumber(ds, tags::SpacingBetweenSlices, file).value_or(0.0);

    if (h.frames > 1) {
        h.frameInfo = readFrameInfo(ds, h.frames, file, h.frameInfoSource);
        for (const DicomFrameInfo& f : h.frameInfo)
            if (f.position && h.frameInfo.front().position && glm::length(*f.position - *h.frameInfo.front().position) > 1e-3)
                h.framePositionsVary = true;
    }
}

}  // namespace

DicomHeader parseDicomHeader(const gdcm::DataSet& ds, const std::filesystem::path& file) {
    DicomHeader h;
    h.file = file;
    h.sopClassUid = dicomText(ds, tags::SopClassUid).value_or("");
    h.modality = dicomText(ds, tags::Modality).value_or("");
    h.seriesUid = dicomText(ds, tags::SeriesInstanceUid).value_or("");
    h.instanceNumber = int(dicomNumber(ds, tags::InstanceNumber, file).value_or(0.0));
    if (const auto t = dicomNumber(ds, tags::TemporalPositionIdentifier, file)) h.temporalPosition = int(*t);

    const auto rows = ushortValue<0x0028, 0x0010>(ds), columns = ushortValue<0x0028, 0x0011>(ds);
    if (!rows || *rows <= 0) throw InputError(file, tagName(tags::Rows), "missing or zero");
    if (!columns || *columns <= 0) throw InputError(file, tagName(tags::Columns), "missing or zero");
    h.rows = *rows;
    h.columns = *columns;
    if (const auto n = dicomNumber(ds, tags::NumberOfFrames, file)) {
        if (!(*n >= 1.0 && *n <= 1e6 && *n == std::floor(*n)))
            throw InputError(file, tagName(tags::NumberOfFrames), "expected a whole number from 1 to 1000000");
        h.frames = int(*n);
    }
    h.samplesPerPixel = ushortValue<0x0028, 0x0002>(ds).value_or(1);
    h.bitsAllocated = ushortValue<0x0028, 0x0100>(ds).value_or(0);
    h.photometric = dicomText(ds, tags::PhotometricInterpretation).value_or("");
    h.hasPixelData = ds.FindDataElement(tags::PixelData) && !ds.GetDataElement(tags::PixelData).IsEmpty();

    h.ultrasoundRegions = parseUltrasoundRegions(ds, file);
    readGeometry(ds, h, file);

    h.triggerTimeMs = dicomNumber(ds, tags::TriggerTime, file);
    h.nominalIntervalMs = std::max(0.0, dicomNumber(ds, tags::NominalInterval, file).value_or(0.0));
    h.heartRateBpm = std::max(0.0, dicomNumber(ds, tags::HeartRate, file).value_or(0.0));
    h.frameTimeMs = std::max(0.0, dicomNumber(ds, tags::FrameTime, file).value_or(0.0));
    if (h.frameTimeMs == 0.0)
        if (const double rate = dicomNumber(ds, tags::CineRate, file).value_or(0.0); rate > 0.0) h.frameTimeMs = 1000.0 / rate;
    h.frameTimeVectorMs = dicomNumbers(ds, tags::FrameTimeVector, file);
    for (double t : h.frameTimeVectorMs)
        if (t < 0.0) throw InputError(file, tagName(tags::FrameTimeVector), "frame times must not be negative");

    h.rescaleSlope = dicomNumber(ds, tags::RescaleSlope, file).value_or(1.0);
    h.rescaleIntercept = dicomNumber(ds, tags::RescaleIntercept, file).value_or(0.0);
    if (h.rescaleSlope == 0.0) h.rescaleSlope = 1.0;  // a zero slope is a writer's "unset"
    return h;
}

DicomHeader readDicomHeader(const std::filesystem::path& file) {
    preflightDicom(file);  // before GDCM: a truncated header would abort in its assert()s
    GdcmMessages messages;
    gdcm::Reader reader;
    reader.SetFileName(file.string().c_str());
    if (!reader.ReadUpToTag(tags::PixelData)) {
        const std::string why = messages.summary();
        throw InputError(file, "", "not a readable DICOM file" + (why.empty() ? std::string() : " (" + why + ")"));
    }
    return parseDicomHeader(reader.GetFile().GetDataSet(), file);
}

}  // namespace phasecast::io
