#include "io/DicomHeader.h"

#include "io/DicomPreflight.h"
#include "io/DicomTags.h"
#include "io/GdcmMessages.h"
#include "io/InputError.h"

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>

#include <charconv>
#include <cmath>

namespace phasecast::io {



namespace {

const gdcm::Tag kSharedGroups(0x5200, 0x9229), kPerFrameGroups(0x5200, 0x9230);
const gdcm::Tag kPlanePositionSeq(0x0020, 0x9113), kPlaneOrientationSeq(0x0020, 0x9116),
    kPixelMeasuresSeq(0x0028, 0x9110), kUltrasoundRegions(0x0018, 0x6011);

// The value of a text element (DS, IS, UI, CS, ...) without padding; empty when absent.
std::optional<std::string> text(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
    if (!ds.FindDataElement(tag)) return std::nullopt;
    const gdcm::DataElement& de = ds.GetDataElement(tag);
    const gdcm::ByteValue* bv = de.GetByteValue();
    if (!bv || bv->GetLength() == 0) return std::nullopt;
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && s[b] == ' ') ++b;
    s.erase(0, b);
    if (s.empty()) return std::nullopt;
    return s;
}

// The numbers of a DS or IS element (backslash-separated); empty when absent. A value that is
// not a number is an error naming the tag.
std::vector<double> numbers(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file) {
    std::vector<double> out;
    const auto s = text(ds, tag);
    if (!s) return out;
    std::size_t start = 0;
    while (start <= s->size()) {
        std::size_t end = s->find('\\', start);
        if (end == std::string::npos) end = s->size();
        std::string item = s->substr(start, end - start);
        while (!item.empty() && item.back() == ' ') item.pop_back();
        std::size_t b = 0;
        while (b < item.size() && (item[b] == ' ' || item[b] == '+')) ++b;
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(item.data() + b, item.data() + item.size(), v);
        if (ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v) || b == item.size())
            throw InputError(file, tagName(tag), "\"" + item + "\" is not a number");
        out.push_back(v);
        start = end + 1;
    }
    return out;
}

std::optional<double> number(const gdcm::DataSet& ds, const gdcm::Tag& tag, const std::filesystem::path& file) {
    const auto v = numbers(ds, tag, file);
    if (v.empty()) return std::nullopt;
    return v.front();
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

// Item `index` (1-based, as GDCM counts) of a sequence element, or null.
const gdcm::DataSet* item(const gdcm::DataSet& ds, const gdcm::Tag& seqTag, std::size_t index = 1) {
    if (!ds.FindDataElement(seqTag)) return nullptr;
    gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(seqTag).GetValueAsSQ();
    if (!sq || sq->GetNumberOfItems() < index) return nullptr;
    return &sq->GetItem(index).GetNestedDataSet();
}

// The data set of a functional-group macro (Plane Position, Pixel Measures, ...) of an enhanced
// multi-frame object: from the shared groups, else from the first frame's.
const gdcm::DataSet* functionalGroup(const gdcm::DataSet& ds, const gdcm::Tag& macro, std::size_t frame = 1) {
    for (const gdcm::Tag& groups : {kSharedGroups, kPerFrameGroups}) {
        const gdcm::DataSet* g = item(ds, groups, groups == kSharedGroups ? 1 : frame);
        if (const gdcm::DataSet* m = g ? item(*g, macro) : nullptr) return m;
    }
    return nullptr;
}

std::optional<dvec3> vec3(const std::vector<double>& v, const gdcm::Tag& tag, const std::filesystem::path& file,
                          std::size_t offset = 0) {
    if (v.empty()) return std::nullopt;
    if (v.size() < offset + 3) throw InputError(file, tagName(tag), "expected " + std::to_string(offset + 3) + " numbers");
    return dvec3(v[offset], v[offset + 1], v[offset + 2]);
}

void readGeometry(const gdcm::DataSet& ds, DicomHeader& h, const std::filesystem::path& file) {
    const gdcm::Tag ipp = tags::ImagePosition, iop = tags::ImageOrientation, ps = tags::PixelSpacing;
    const gdcm::DataSet* positionSet = &ds;
    const gdcm::DataSet* orientationSet = &ds;
    const gdcm::DataSet* measuresSet = &ds;
    if (!ds.FindDataElement(ipp))
        if (const auto* g = functionalGroup(ds, kPlanePositionSeq)) positionSet = g;
    if (!ds.FindDataElement(iop))
        if (const auto* g = functionalGroup(ds, kPlaneOrientationSeq)) orientationSet = g;
    if (!ds.FindDataElement(ps))
        if (const auto* g = functionalGroup(ds, kPixelMeasuresSeq)) measuresSet = g;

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

    // An enhanced multi-frame object whose frames lie at different positions is a volume (or a
    // volume over time), not a cine of one plane.
    if (h.frames > 1 && ds.FindDataElement(kPerFrameGroups)) {
        const gdcm::DataSet* first = item(ds, kPerFrameGroups, 1);
        const gdcm::DataSet* last = item(ds, kPerFrameGroups, std::size_t(h.frames));
        const gdcm::DataSet* p0 = first ? item(*first, kPlanePositionSeq) : nullptr;
        const gdcm::DataSet* p1 = last ? item(*last, kPlanePositionSeq) : nullptr;
        if (p0 && p1) {
            const auto a = vec3(numbers(*p0, ipp, file), ipp, file), b = vec3(numbers(*p1, ipp, file), ipp, file);
            h.framePositionsVary = a && b && glm::length(*a - *b) > 1e-3;
        }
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
