#include "io/DicomHeader.h"

#include "io/DicomPreflight.h"
#include "io/DicomFrameInfo.h"
#include "io/DicomTags.h"
#include "io/DicomValues.h"
#include "io/GdcmMessages.h"
#include "io/InputError.h"

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>

#include <cmath>

namespace phasecast::io {



namespace {

const gdcm::Tag kUltrasoundRegions(0x0018, 0x6011);

std::optional<std::string> text(const gdcm::DataSet& ds, const gdcm::Tag& tag) { return dicomText(ds, tag); }
std::vector<double> numbers(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file) {
    return dicomNumbers(ds, tag, file);
}
std::optional<double> number(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file) {
    return dicomNumber(ds, tag, file);
}

// A binary unsigned short (US) element, decoded by GDCM with its dictionary VR.
template <std::uint16_t Group, std::uint16_t Element>
std::optional<int> ushortValue(const gdcm::DataSet& ds) {
    const gdcm::Tag tag(Group, Element);
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return std::nullopt;
    gdcm::Attribute<Group, Element> a;
    a.SetFromDataElement(ds.GetDataElement(tag));
    return int(a.GetValue());
}

template <std::uint16_t Group, std::uint16_t Element>
std::optional<double> doubleValue(const gdcm::DataSet& ds) {
    const gdcm::Tag tag(Group, Element);
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return std::nullopt;
    gdcm::Attribute<Group, Element> a;
    a.SetFromDataElement(ds.GetDataElement(tag));
    return double(a.GetValue());
}

const gdcm::DataSet* item(const gdcm::DataSet& ds, const gdcm::Tag& seqTag, std::size_t index = 1) {
    return dicomItem(ds, seqTag, index);
}

std::optional<dvec3> vec3(const std::vector<double>& v, const gdcm::Tag& tag, const std::filesystem::path& file,
                          std::size_t offset = 0) {
    return dicomVec3(v, tag, file, offset);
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

    h.position = vec3(numbers(*positionSet, ipp, file), ipp, file);
    const auto o = numbers(*orientationSet, iop, file);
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
    if (auto v = numbers(*measuresSet, ps, file); !v.empty()) {
        setSpacing(v, ps);
    } else if (auto w = numbers(ds, tags::ImagerPixelSpacing, file); !w.empty()) {
        setSpacing(w, tags::ImagerPixelSpacing);
    } else if (const gdcm::DataSet* region = item(ds, kUltrasoundRegions)) {
        // Ultrasound calibration: the first region whose both axes are in cm (units code 3).
        const auto sq = ds.GetDataElement(kUltrasoundRegions).GetValueAsSQ();
        for (std::size_t i = 1; sq && i <= sq->GetNumberOfItems(); ++i) {
            region = &sq->GetItem(i).GetNestedDataSet();
            const auto ux = ushortValue<0x0018, 0x6024>(*region), uy = ushortValue<0x0018, 0x6026>(*region);
            const auto dx = doubleValue<0x0018, 0x602c>(*region), dy = doubleValue<0x0018, 0x602e>(*region);
            if (ux == 3 && uy == 3 && dx && dy && *dx > 0.0 && *dy > 0.0 && std::isfinite(*dx) && std::isfinite(*dy)) {
                h.pixelSpacing = dvec2(*dx * 10.0, *dy * 10.0);
                h.pixelSpacingSource = tagName(kUltrasoundRegions);
                break;
            }
        }
    }
    h.sliceThickness = number(*measuresSet, tags::SliceThickness, file).value_or(0.0);
    if (h.sliceThickness <= 0.0) h.sliceThickness = number(ds, tags::SliceThickness, file).value_or(0.0);
    h.spacingBetweenSlices = number(*measuresSet, tags::SpacingBetweenSlices, file).value_or(0.0);
    if (h.spacingBetweenSlices <= 0.0) h.spacingBetweenSlices = number(ds, tags::SpacingBetweenSlices, file).value_or(0.0);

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
    h.sopClassUid = text(ds, tags::SopClassUid).value_or("");
    h.modality = text(ds, tags::Modality).value_or("");
    h.seriesUid = text(ds, tags::SeriesInstanceUid).value_or("");
    h.instanceNumber = int(number(ds, tags::InstanceNumber, file).value_or(0.0));
    if (const auto t = number(ds, tags::TemporalPositionIdentifier, file)) h.temporalPosition = int(*t);

    const auto rows = ushortValue<0x0028, 0x0010>(ds), columns = ushortValue<0x0028, 0x0011>(ds);
    if (!rows || *rows <= 0) throw InputError(file, tagName(tags::Rows), "missing or zero");
    if (!columns || *columns <= 0) throw InputError(file, tagName(tags::Columns), "missing or zero");
    h.rows = *rows;
    h.columns = *columns;
    if (const auto n = number(ds, tags::NumberOfFrames, file)) {
        if (!(*n >= 1.0 && *n <= 1e6 && *n == std::floor(*n)))
            throw InputError(file, tagName(tags::NumberOfFrames), "expected a whole number from 1 to 1000000");
        h.frames = int(*n);
    }
    h.samplesPerPixel = ushortValue<0x0028, 0x0002>(ds).value_or(1);
    h.bitsAllocated = ushortValue<0x0028, 0x0100>(ds).value_or(0);
    h.photometric = text(ds, tags::PhotometricInterpretation).value_or("");
    h.hasPixelData = ds.FindDataElement(tags::PixelData) && !ds.GetDataElement(tags::PixelData).IsEmpty();

    readGeometry(ds, h, file);

    h.triggerTimeMs = number(ds, tags::TriggerTime, file);
    h.nominalIntervalMs = std::max(0.0, number(ds, tags::NominalInterval, file).value_or(0.0));
    h.heartRateBpm = std::max(0.0, number(ds, tags::HeartRate, file).value_or(0.0));
    h.frameTimeMs = std::max(0.0, number(ds, tags::FrameTime, file).value_or(0.0));
    if (h.frameTimeMs == 0.0)
        if (const double rate = number(ds, tags::CineRate, file).value_or(0.0); rate > 0.0) h.frameTimeMs = 1000.0 / rate;
    h.frameTimeVectorMs = numbers(ds, tags::FrameTimeVector, file);
    for (double t : h.frameTimeVectorMs)
        if (t < 0.0) throw InputError(file, tagName(tags::FrameTimeVector), "frame times must not be negative");

    h.rescaleSlope = number(ds, tags::RescaleSlope, file).value_or(1.0);
    h.rescaleIntercept = number(ds, tags::RescaleIntercept, file).value_or(0.0);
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
