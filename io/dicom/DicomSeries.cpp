// A folder of single-frame DICOM files of one series as a VolumeSequence. Files are grouped by
// slice position (Image Position (Patient) along the normal); within each position, ordered by
// Trigger Time (else Temporal Position Identifier, else Instance Number), the k-th file of
// every position forming phase k. Ranking per position, rather than matching trigger values,
// keeps phases together when each slice was acquired in its own breath-hold and its trigger
// times differ by a few ms from the next slice's.
#include "io/dicom/DicomReader.h"

#include "io/CardiacTiming.h"
#include "io/FramePhases.h"
#include "io/dicom/DicomHeader.h"
#include "io/dicom/DicomMultiFrame.h"
#include "io/dicom/DicomObject.h"
#include "io/InputError.h"
#include "io/NaturalOrder.h"
#include "io/dicom/SliceStack.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <sstream>

namespace phasecast::io {

using namespace fusion;

namespace {

constexpr const char* kRowsTag = "(0028,0010) Rows";
constexpr const char* kPositionTag = "(0020,0032) Image Position (Patient)";
constexpr const char* kOrientationTag = "(0020,0037) Image Orientation (Patient)";
constexpr const char* kTriggerTag = "(0018,1060) Trigger Time";
// Files whose positions along the normal differ by less than this are the same slice.
constexpr double kSamePositionMm = 0.01;

std::vector<std::filesystem::path> dicomFilesIn(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.' || name == "DICOMDIR") continue;
        if (isDicomFile(entry.path())) files.push_back(entry.path());
    }
    if (ec) throw InputError(dir, "", "cannot list the folder: " + ec.message());
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
        return naturalLess(a.filename().string(), b.filename().string());
    });
    return files;
}

std::string name(const std::filesystem::path& p) { return p.filename().string(); }

void checkOneSeries(const std::vector<DicomHeader>& headers, const std::filesystem::path& dir) {
    std::map<std::string, int> counts;
    for (const auto& h : headers) ++counts[h.seriesUid];
    if (counts.size() <= 1) return;
    std::ostringstream list;
    for (const auto& [uid, n] : counts) list << (list.tellp() > 0 ? ", " : "") << (uid.empty() ? "(none)" : uid) << ": " << n << " files";
    throw InputError(dir, "(0020,000E) Series Instance UID",
                     "the folder holds " + std::to_string(counts.size()) + " series (" + list.str() +
                         "); put each series in its own folder");
}

// Same grid, orientation and pixel size in every file; returns the common slice plane.
SlicePlane commonPlane(const std::vector<DicomHeader>& headers) {
    const DicomHeader& first = headers.front();
    SlicePlane plane;
    plane.columns = first.columns;
    plane.rows = first.rows;
    if (first.pixelSpacing) plane.pixelSpacing = *first.pixelSpacing;
    for (const DicomHeader& h : headers) {
        if (h.rows != first.rows || h.columns != first.columns)
            throw InputError(h.file, kRowsTag,
                             std::to_string(h.columns) + " x " + std::to_string(h.rows) + " pixels, but " + name(first.file) +
                                 " has " + std::to_string(first.columns) + " x " + std::to_string(first.rows));
        if (!h.position) throw InputError(h.file, kPositionTag, "missing: the slices of a series cannot be placed");
        if (!h.rowDirection || !h.columnDirection) throw InputError(h.file, kOrientationTag, "missing");
        if (glm::length(*h.rowDirection - *first.rowDirection) > 1e-4 ||
            glm::length(*h.columnDirection - *first.columnDirection) > 1e-4)
            throw InputError(h.file, kOrientationTag, "differs from " + name(first.file) + "'s: the slices are not parallel");
        if (h.pixelSpacing.has_value() != first.pixelSpacing.has_value() ||
            (h.pixelSpacing && glm::length(*h.pixelSpacing - *first.pixelSpacing) > 1e-4 * glm::length(*first.pixelSpacing)))
            throw InputError(h.file, "(0028,0030) Pixel Spacing", "differs from " + name(first.file) + "'s");
    }
    plane.rowDirection = *first.rowDirection;
    plane.columnDirection = *first.columnDirection;
    return plane;
}

// Files grouped by position along the normal, positions ascending.
std::vector<std::vector<std::size_t>> groupByPosition(const std::vector<DicomHeader>& headers, const dvec3& normal) {
    std::vector<std::size_t> byDistance(headers.size());
    std::iota(byDistance.begin(), byDistance.end(), std::size_t(0));
    const auto d = [&](std::size_t i) { return distanceAlong(*headers[i].position, normal); };
    std::stable_sort(byDistance.begin(), byDistance.end(), [&](std::size_t a, std::size_t b) { return d(a) < d(b); });
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i : byDistance) {
        if (groups.empty() || d(i) - d(groups.back().front()) > kSamePositionMm) groups.emplace_back();
        else if (glm::length(*headers[i].position - *headers[groups.back().front()].position) > kSamePositionMm)
            throw InputError(headers[i].file, kPositionTag,
                             "lies in the plane of " + name(headers[groups.back().front()].file) + " but shifted within it");
        groups.back().push_back(i);
    }
    return groups;
}

enum class PhaseKey { TriggerTime, TemporalPosition, InstanceNumber };

PhaseKey phaseKeyOf(const std::vector<DicomHeader>& headers) {
    if (std::all_of(headers.begin(), headers.end(), [](const auto& h) { return h.triggerTimeMs.has_value(); }))
        return PhaseKey::TriggerTime;
    if (std::all_of(headers.begin(), headers.end(), [](const auto& h) { return h.temporalPosition.has_value(); }))
        return PhaseKey::TemporalPosition;
    return PhaseKey::InstanceNumber;
}

double keyValue(const DicomHeader& h, PhaseKey key) {
    switch (key) {
    case PhaseKey::TriggerTime: return *h.triggerTimeMs;
    case PhaseKey::TemporalPosition: return double(*h.temporalPosition);
    case PhaseKey::InstanceNumber: return double(h.instanceNumber);
    }
    return 0.0;
}

// Orders each position's files by phase and checks that every position has one per phase.
void orderPhases(std::vector<std::vector<std::size_t>>& positions, const std::vector<DicomHeader>& headers, PhaseKey key) {
    const std::size_t phases = positions.front().size();
    for (auto& group : positions) {
        std::stable_sort(group.begin(), group.end(), [&](std::size_t a, std::size_t b) {
            return keyValue(headers[a], key) < keyValue(headers[b], key);
        });
        if (group.size() != phases) {
            throw InputError(headers[group.front()].file, kPositionTag,
                             "this slice position has " + std::to_string(group.size()) + " files, the position of " +
                                 name(headers[positions.front().front()].file) + " has " + std::to_string(phases) +
                                 ": every slice needs one file per phase (missing files?)");
        }
        for (std::size_t k = 1; k < group.size(); ++k)
            if (keyValue(headers[group[k]], key) == keyValue(headers[group[k - 1]], key)) {
                if (key == PhaseKey::InstanceNumber)
                    throw InputError(headers[group[k]].file, kTriggerTag,
                                     "missing, and " + name(headers[group[k - 1]].file) +
                                         " lies at the same position: the phases cannot be told apart");
                throw InputError(headers[group[k]].file, key == PhaseKey::TriggerTime ? kTriggerTag : "(0020,0100) Temporal Position Identifier",
                                 "same value and position as " + name(headers[group[k - 1]].file) + " (a duplicate file?)");
            }
    }
}

template <typename T>
void toPhysicalFloat(const std::byte* src, std::size_t n, double slope, double intercept, std::byte* dst) {
    for (std::size_t i = 0; i < n; ++i) {
        T v;
        std::memcpy(&v, src + i * sizeof(T), sizeof(T));
        const float f = float(double(v) * slope + intercept);
        std::memcpy(dst + i * 4, &f, 4);
    }
}

void copyAsPhysical(const DicomObject& obj, std::byte* dst) {
    const std::size_t n = std::size_t(obj.columns) * obj.rows * obj.components;
    const std::byte* src = obj.frames.front()->data();
    const double s = obj.header.rescaleSlope, b = obj.header.rescaleIntercept;
    switch (obj.scalarType) {
    case ScalarType::UInt8: toPhysicalFloat<std::uint8_t>(src, n, s, b, dst); break;
    case ScalarType::Int8: toPhysicalFloat<std::int8_t>(src, n, s, b, dst); break;
    case ScalarType::UInt16: toPhysicalFloat<std::uint16_t>(src, n, s, b, dst); break;
    case ScalarType::Int16: toPhysicalFloat<std::int16_t>(src, n, s, b, dst); break;
    case ScalarType::Float32: toPhysicalFloat<float>(src, n, s, b, dst); break;
    }
}

// Several multi-frame objects of one series (an enhanced cine as one file per slice or per phase):
// their frames are gathered, in Instance Number order, and stacked as one object's would be.
VolumeSequence readMultiFrameFiles(std::vector<DicomHeader> headers, const std::filesystem::path& dir, const Progress& progress) {
    std::stable_sort(headers.begin(), headers.end(), [](const DicomHeader& a, const DicomHeader& b) { return a.instanceNumber < b.instanceNumber; });
    MultiFrameStack all;
    for (std::size_t i = 0; i < headers.size(); ++i) {
        const DicomHeader& h = headers[i];
        if (h.frameInfo.empty())
            throw InputError(h.file, "(5200,9230) Per-frame Functional Groups Sequence",
                             "missing: a folder mixing multi-frame objects with others must hold only multi-frame objects whose "
                             "frames are placed (enhanced, or with a Grid Frame Offset Vector)");
        MultiFrameStack one = stackOf(readDicomObject(h.file));
        if (i == 0) {
            all.header = one.header;
            all.scalarType = one.scalarType;
            all.components = one.components;
        } else if (one.header.columns != all.header.columns || one.header.rows != all.header.rows ||
                   one.scalarType != all.scalarType || one.components != all.components) {
            throw InputError(h.file, kRowsTag, "size or pixel format differs from " + name(all.header.file) + "'s");
        }
        for (std::size_t f = 0; f < one.frames.size(); ++f) {
            // Rescale defaults of this file, where its frames do not carry their own.
            DicomFrameInfo info = one.frames[f];
            if (!info.rescaleSlope) info.rescaleSlope = one.header.rescaleSlope;
            if (!info.rescaleIntercept) info.rescaleIntercept = one.header.rescaleIntercept;
            all.frames.push_back(info);
            all.pixels.push_back(one.pixels[f]);
            all.frameNames.push_back(name(h.file) + " frame " + std::to_string(f + 1));
        }
        if (progress) progress(0.2 + 0.7 * double(i + 1) / double(headers.size()), "decoding DICOM files");
    }
    all.source = std::to_string(headers.size()) + " multi-frame files (" + all.header.frameInfoSource + ")";
    return stackFrames(all, dir);
}

}  // namespace

VolumeSequence readDicomSeries(const std::filesystem::path& dir, const Progress& progress) {
    const std::vector<std::filesystem::path> files = dicomFilesIn(dir);
    std::error_code ec;
    // A CD/DVD layout: a DICOMDIR beside the folders that hold the images.
    if (files.empty() && std::filesystem::is_regular_file(dir / "DICOMDIR", ec)) return readDicomDir(dir / "DICOMDIR", progress);
    if (files.empty()) throw InputError(dir, "", "no DICOM files in this folder (expected *.dcm or files with the DICM marker)");
    return readDicomSeriesFiles(files, dir, progress);
}

VolumeSequence readDicomSeriesFiles(const std::vector<std::filesystem::path>& files, const std::filesystem::path& dir,
                                    const Progress& progress) {
    if (files.size() == 1) return readDicomFile(files.front(), progress);

    std::vector<DicomHeader> headers;
    headers.reserve(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        headers.push_back(readDicomHeader(files[i]));
        if (progress) progress(0.2 * double(i + 1) / double(files.size()), "reading DICOM headers");
    }
    checkOneSeries(headers, dir);
    if (std::any_of(headers.begin(), headers.end(), [](const DicomHeader& h) { return h.isMultiFrame(); }))
        return readMultiFrameFiles(std::move(headers), dir, progress);
    const SlicePlane plane = commonPlane(headers);
    const dvec3 normal = sliceNormal(plane, headers.front().file);
    std::vector<std::vector<std::size_t>> positions = groupByPosition(headers, normal);
    const PhaseKey key = phaseKeyOf(headers);
    orderPhases(positions, headers, key);
    const std::size_t slices = positions.size(), phases = positions.front().size();

    std::vector<dvec3> slicePositions;
    for (const auto& group : positions) slicePositions.push_back(*headers[group.front()].position);
    const DicomHeader& first = headers.front();
    const double singleSpacing = first.spacingBetweenSlices > 0.0 ? first.spacingBetweenSlices : first.sliceThickness;
    const SliceStack stack = stackSlices(slicePositions, plane, singleSpacing, dir);

    // One rescale for all files keeps the stored type; differing ones (some scanners scale each
    // slice) turn the data into float32 physical values.
    const bool sameRescale = std::all_of(headers.begin(), headers.end(), [&](const DicomHeader& h) {
        return h.rescaleSlope == first.rescaleSlope && h.rescaleIntercept == first.rescaleIntercept;
    });

    VolumeSequence seq;
    seq.geometry = stack.geometry;
    seq.spatiallyCalibrated = first.pixelSpacing.has_value();
    seq.rescaleSlope = sameRescale ? first.rescaleSlope : 1.0;
    seq.rescaleIntercept = sameRescale ? first.rescaleIntercept : 0.0;

    std::size_t done = 0;
    for (std::size_t p = 0; p < phases; ++p) {
        std::shared_ptr<std::vector<std::byte>> volume;
        std::size_t sliceBytes = 0;
        for (std::size_t z = 0; z < slices; ++z) {
            const DicomHeader& h = headers[positions[stack.order[z]][p]];
            DicomObject obj = readDicomObject(h.file);
            if (!volume) {
                if (p == 0) {
                    seq.scalarType = sameRescale ? obj.scalarType : ScalarType::Float32;
                    seq.components = obj.components;
                    if (std::uint64_t(seq.bytesPerFrame()) * phases > MaxImageBytes)
                        throw InputError(dir, "", "the series would take " +
                                                      std::to_string((std::uint64_t(seq.bytesPerFrame()) * phases) >> 20) +
                                                      " MiB, beyond the limit");
                }
                volume = std::make_shared<std::vector<std::byte>>(seq.bytesPerFrame());
                sliceBytes = seq.bytesPerFrame() / slices;
            }
            if (obj.components != seq.components ||
                (sameRescale ? obj.scalarType != seq.scalarType : false) || obj.frames.size() != 1)
                throw InputError(h.file, "(0028,0100) Bits Allocated",
                                 "pixel format differs from the other files of the series");
            std::byte* dst = volume->data() + z * sliceBytes;
            if (sameRescale) std::memcpy(dst, obj.frames.front()->data(), sliceBytes);
            else copyAsPhysical(obj, dst);
            if (progress) progress(0.2 + 0.8 * double(++done) / double(slices * phases), "decoding DICOM slices");
        }
        seq.frames.push_back(std::move(volume));
    }

    if (key == PhaseKey::TriggerTime && phases > 1) {
        std::vector<double> triggers(phases, 0.0);
        for (std::size_t p = 0; p < phases; ++p) {
            for (const auto& group : positions) triggers[p] += *headers[group[p]].triggerTimeMs;
            triggers[p] /= double(slices);
        }
        double nominal = 0.0, heartRate = 0.0;
        for (const auto& h : headers) {
            if (nominal == 0.0) nominal = h.nominalIntervalMs;
            if (heartRate == 0.0) heartRate = h.heartRateBpm;
        }
        const double rr = rrIntervalMs(triggers, nominal, heartRate);
        if (rr > 0.0) {
            assignGatedPhases(seq, triggers, rr);
        } else {
            seq.setEvenPhases();
        }
    } else {
        seq.setEvenPhases();
    }
    seq.readReport.path = "DICOM series: " + std::to_string(headers.size()) + " files, " + std::to_string(slices) +
                          " slice(s) x " + std::to_string(phases) + " phase(s), phases by " +
                          (key == PhaseKey::TriggerTime ? "trigger time" : key == PhaseKey::TemporalPosition ? "temporal position" : "instance number");
    seq.readReport.sopClassUid = first.sopClassUid;
    validateRead(seq, dir);
    return seq;
}

}  // namespace phasecast::io
