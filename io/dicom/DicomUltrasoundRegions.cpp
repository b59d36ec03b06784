#include "io/dicom/DicomUltrasoundRegions.h"

#include "io/CardiacTiming.h"
#include "io/FramePhases.h"
#include "io/InputError.h"

#include <gdcmAttribute.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>

#include <cmath>
#include <cstdio>

namespace phasecast::io {

namespace {

template <std::uint16_t G, std::uint16_t E>
std::optional<double> scalar(const gdcm::DataSet& ds) {
    const gdcm::Tag tag(G, E);
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return std::nullopt;
    gdcm::Attribute<G, E> a;
    a.SetFromDataElement(ds.GetDataElement(tag));
    return double(a.GetValue());
}

template <std::uint16_t G, std::uint16_t E>
std::vector<double> values(const gdcm::DataSet& ds) {
    const gdcm::Tag tag(G, E);
    std::vector<double> out;
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return out;
    gdcm::Attribute<G, E> a;
    a.SetFromDataElement(ds.GetDataElement(tag));
    for (unsigned i = 0; i < a.GetNumberOfValues(); ++i) out.push_back(double(a.GetValue(i)));
    return out;
}

UltrasoundRegion region(const gdcm::DataSet& item, std::size_t index, const std::filesystem::path& file) {
    UltrasoundRegion r;
    const std::string where = "(0018,6011) Sequence of Ultrasound Regions, item " + std::to_string(index);
    const auto need = [&](std::optional<double> v, const char* tag) {
        if (!v || !std::isfinite(*v)) throw InputError(file, where + " " + tag, "missing or not a number");
        return *v;
    };
    r.bounds.x0 = int(need(scalar<0x0018, 0x6018>(item), "(0018,6018) Region Location Min X0"));
    r.bounds.y0 = int(need(scalar<0x0018, 0x601a>(item), "(0018,601A) Region Location Min Y0"));
    r.bounds.x1 = int(need(scalar<0x0018, 0x601c>(item), "(0018,601C) Region Location Max X1"));
    r.bounds.y1 = int(need(scalar<0x0018, 0x601e>(item), "(0018,601E) Region Location Max Y1"));
    if (r.bounds.x1 < r.bounds.x0 || r.bounds.y1 < r.bounds.y0)
        throw InputError(file, where, "the region's max corner lies before its min corner");
    r.spatialFormat = int(scalar<0x0018, 0x6012>(item).value_or(0));
    r.dataType = int(scalar<0x0018, 0x6014>(item).value_or(0));
    r.unitsX = int(scalar<0x0018, 0x6024>(item).value_or(0));
    r.unitsY = int(scalar<0x0018, 0x6026>(item).value_or(0));
    r.deltaX = scalar<0x0018, 0x602c>(item).value_or(0.0);
    r.deltaY = scalar<0x0018, 0x602e>(item).value_or(0.0);
    if (!std::isfinite(r.deltaX) || !std::isfinite(r.deltaY))
        throw InputError(file, where + " (0018,602C/602E) Physical Delta X/Y", "not finite");
    return r;
}

}  // namespace

std::vector<UltrasoundRegion> parseUltrasoundRegions(const gdcm::DataSet& ds, const std::filesystem::path& file) {
    std::vector<UltrasoundRegion> regions;
    const gdcm::Tag regionsTag(0x0018, 0x6011);
    if (!ds.FindDataElement(regionsTag)) return regions;
    const auto sq = ds.GetDataElement(regionsTag).GetValueAsSQ();
    for (std::size_t i = 1; sq && i <= sq->GetNumberOfItems(); ++i) regions.push_back(region(sq->GetItem(i).GetNestedDataSet(), i, file));
    return regions;
}

UltrasoundCineFields readUltrasoundCineFields(const std::filesystem::path& file) {
    gdcm::Reader reader;
    reader.SetFileName(file.string().c_str());
    if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010))) throw InputError(file, "", "not a readable DICOM file");
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    UltrasoundCineFields f;
    f.regions = parseUltrasoundRegions(ds, file);
    f.rWaveTimesMs = values<0x0018, 0x6060>(ds);
    f.heartRateBpm = scalar<0x0018, 0x1088>(ds).value_or(0.0);
    f.frameTimeMs = scalar<0x0018, 0x1063>(ds).value_or(0.0);
    f.frameTimeVectorMs = values<0x0018, 0x1065>(ds);
    for (std::size_t i = 0; i < f.rWaveTimesMs.size(); ++i)
        if (!std::isfinite(f.rWaveTimesMs[i]) || (i > 0 && !(f.rWaveTimesMs[i] > f.rWaveTimesMs[i - 1])))
            throw InputError(file, "(0018,6060) R Wave Time Vector", "expected ascending times in ms");
    return f;
}

std::optional<UltrasoundRegion> calibratingRegion(const std::vector<UltrasoundRegion>& regions) {
    for (const UltrasoundRegion& r : regions)
        if ((r.spatialFormat == us_region::SpatialFormat2D || r.spatialFormat == 0) && r.unitsX == us_region::UnitsCm &&
            r.unitsY == us_region::UnitsCm && r.deltaX > 0.0 && r.deltaY > 0.0)
            return r;
    return std::nullopt;
}

std::optional<UltrasoundRegion> imageRegion(const std::vector<UltrasoundRegion>& regions) {
    std::optional<UltrasoundRegion> firstImage;
    for (const UltrasoundRegion& r : regions) {
        if (r.spatialFormat != us_region::SpatialFormat2D) continue;
        if (r.dataType == us_region::DataTypeTissue) return r;
        if (!firstImage) firstImage = r;
    }
    return firstImage;
}

namespace {
// The R waves (ms) the phases run between: the file's, a single one extended by 60000 / Heart
// Rate; none without frame times, or with one R wave and no heart rate.
std::vector<double> rWavePeaks(const UltrasoundCineFields& f) {
    std::vector<double> peaks = f.rWaveTimesMs;
    if (peaks.size() == 1) {
        if (!(f.heartRateBpm > 0.0)) return {};
        peaks.push_back(peaks[0] + 60000.0 / f.heartRateBpm);
    }
    return peaks;
}
}  // namespace

std::vector<double> rWavePhases(const UltrasoundCineFields& f, int frameCount) {
    std::vector<double> starts;
    if (frameCount > 1 && int(f.frameTimeVectorMs.size()) == frameCount) starts = frameStartsFromVector(f.frameTimeVectorMs);
    else if (f.frameTimeMs > 0.0) starts = evenFrameStarts(frameCount, f.frameTimeMs);
    const std::vector<double> peaks = rWavePeaks(f);
    if (starts.empty() || peaks.empty()) return {};
    return phasesFromRPeaks(starts, peaks);  // ms throughout: the phases do not depend on the unit
}

std::string applyUltrasoundCineFields(const UltrasoundCineFields& fields, fusion::VolumeSequence& seq,
                                      const std::filesystem::path& file) {
    const std::vector<double> phases = rWavePhases(fields, int(seq.frameCount()));
    if (!phases.empty()) {
        seq.framePhases = phases;
        seq.phaseSource = fusion::PhaseSource::FileTiming;
        const std::vector<double> peaks = rWavePeaks(fields);
        seq.cycleMs = (peaks.back() - peaks.front()) / double(peaks.size() - 1);  // the mean R-R interval
        seq.cycleAssumed = false;
    }
    char note[256];
    const auto r = calibratingRegion(fields.regions);
    // Pixel Spacing wins over the regions in the header reader: name the one that was used.
    if (r && seq.spatiallyCalibrated && std::abs(seq.geometry.spacing.x - regionPixelMm(*r).x) < 1e-9 &&
        std::abs(seq.geometry.spacing.y - regionPixelMm(*r).y) < 1e-9)
        std::snprintf(note, sizeof note, "scale from the Sequence of Ultrasound Regions (0018,6011): %.4f x %.4f mm per pixel",
                      regionPixelMm(*r).x, regionPixelMm(*r).y);
    else if (seq.spatiallyCalibrated)
        std::snprintf(note, sizeof note, "scale from the Pixel Spacing: %.4f x %.4f mm per pixel", seq.geometry.spacing.x,
                      seq.geometry.spacing.y);
    else
        std::snprintf(note, sizeof note,
                      "warning: no pixel spacing and no ultrasound region in cm: read at 1 mm per pixel; a scene shows it at an "
                      "assumed image depth (io/UserCalibration.h) until a scale is given");
    return file.filename().string() + ": " + note;
}

}  // namespace phasecast::io
