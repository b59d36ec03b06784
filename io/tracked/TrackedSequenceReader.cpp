#include "io/tracked/TrackedSequenceReader.h"

#include "io/FramePhases.h"
#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/scene/ItkTransformFile.h"
#include "io/MatrixText.h"
#include "io/meta/MetaImageReader.h"
#include "io/meta/NrrdReader.h"
#include "io/meta/SequenceTimestamps.h"
#include "io/tracked/PlusConfig.h"
#include "io/TextFields.h"
#include "io/output/InputRegistry.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace phasecast::io {

using namespace fusion;

namespace {

// "EcgSamples", "EcgSamples2", ...: the name, then nothing or a chunk number.
bool isChunkOf(const std::string& name, std::string_view base) {
    if (!startsWith(name, base)) return false;
    return std::all_of(name.begin() + std::ptrdiff_t(base.size()), name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A live recording's ECG fields (FILE_FORMATS.md, "Live recordings"): samples as "t mV" pairs,
// R peaks as times. The header's size bounds how many there are.
void parseRecordedEcg(const std::string& name, const std::string& value, const std::filesystem::path& file,
                      const std::string& key, TrackedSequence& out) {
    if (isChunkOf(name, "EcgSamples")) {
        const std::vector<double> v = parseNumbers(value, file, key.substr(0, 60));
        if (v.size() % 2 != 0) throw InputError(file, key.substr(0, 60), "expected pairs of time (s) and value (mV)");
        for (std::size_t i = 0; i + 1 < v.size(); i += 2) out.ecg.push_back({v[i], v[i + 1]});
    } else if (isChunkOf(name, "EcgRPeaks")) {
        for (double t : parseNumbers(value, file, key.substr(0, 60))) out.rPeakSeconds.push_back(t);
    }
}

}  // namespace

void parseTrackedFields(const std::vector<std::pair<std::string, std::string>>& fields, std::size_t frameCount,
                        const std::filesystem::path& file, TrackedSequence& out) {
    out.frames.assign(frameCount, TrackedFrame{});
    out.ecg.clear();
    out.rPeakSeconds.clear();
    // Statuses may come before or after their matrix; collect both, then combine.
    std::vector<std::map<std::string, std::string>> statuses(frameCount);
    for (const auto& [key, value] : fields) {
        if (!startsWith(key, "Seq_Frame")) continue;
        const std::size_t digits = 9, underscore = key.find('_', digits);
        if (underscore == std::string::npos || underscore == digits) throw InputError(file, key.substr(0, 60), "expected Seq_FrameNNNN_Name");
        std::size_t frame = 0;
        const auto [p, ec] = std::from_chars(key.data() + digits, key.data() + underscore, frame);
        if (ec != std::errc() || p != key.data() + underscore) throw InputError(file, key.substr(0, 60), "the frame number is not a number");
        if (frame >= frameCount)
            throw InputError(file, key.substr(0, 60), "frame " + std::to_string(frame) + " is beyond the " + std::to_string(frameCount) + " frames of the image");
        const std::string name = key.substr(underscore + 1);
        TrackedFrame& f = out.frames[frame];
        if (name == "ImageStatus" || name == "Status") {
            // MetaImage sequences say ImageStatus; PLUS's NRRD writer (vtkPlusNrrdSequenceIO,
            // vtkIGSIONrrdSequenceIO) writes the same field as Seq_FrameNNNN_Status.
            f.imageOk = value == "OK";
        } else if (endsWith(name, "TransformStatus")) {
            statuses[frame][name.substr(0, name.size() - 15)] = value;
        } else if (endsWith(name, "Transform")) {
            const std::string transform = name.substr(0, name.size() - 9);
            if (!splitTransformName(transform)) throw InputError(file, key.substr(0, 60), "the name is not of the form AToB");
            // A matrix is required to be a valid affine only when its status is OK; others are
            // kept flagged (PLUS writes identity or zeros for missing tracking).
            TrackedTransform& t = f.transforms[transform];
            t.toFromFrom = parseMatrix4(value, file, key, false);
        } else if (name != "Timestamp") {
            // Timestamp: sequenceTimestamps, below. The others (UnfilteredTimestamp, FrameNumber,
            // a live recording's ECG and messages) are kept as written.
            f.fields[name] = value;
            parseRecordedEcg(name, value, file, key, out);
        }
    }
    const auto byTime = [](const EcgSample& a, const EcgSample& b) { return a.seconds < b.seconds; };
    std::stable_sort(out.ecg.begin(), out.ecg.end(), byTime);
    std::sort(out.rPeakSeconds.begin(), out.rPeakSeconds.end());
    // Field names in errors as PLUS writes them (4-digit frame numbers).
    const auto frameField = [](std::size_t frame, const std::string& name) {
        char prefix[40];
        std::snprintf(prefix, sizeof prefix, "Seq_Frame%04zu_", frame);
        return prefix + name;
    };
    // Timestamps are all or nothing: a frame without one, where others have one, means the
    // image holds more frames than the header describes (it would read as time 0, untracked).
    const std::vector<double> times = sequenceTimestamps(fields, frameCount, file);
    for (std::size_t frame = 0; frame < times.size(); ++frame) out.frames[frame].timestampSeconds = times[frame];
    for (std::size_t frame = 0; frame < frameCount; ++frame) {
        for (auto& [name, t] : out.frames[frame].transforms) {
            const auto s = statuses[frame].find(name);
            t.ok = s == statuses[frame].end() || s->second == "OK";
            if (t.ok) checkAffine(t.toFromFrom, file, frameField(frame, name + "Transform"));
            else t.toFromFrom = dmat4(1.0);
        }
        for (const auto& [name, s] : statuses[frame])
            if (!out.frames[frame].transforms.count(name))
                throw InputError(file, frameField(frame, name + "TransformStatus"), "has no matching transform");
    }
}

void checkTrackedFields(const std::filesystem::path& file, std::size_t frameCount) {
    const std::string name = lowercase(file.filename().string());
    const bool nrrd = endsWith(name, ".nrrd") || endsWith(name, ".nhdr");
    TrackedSequence unused;
    parseTrackedFields(nrrd ? readNrrdHeader(file).keyValues : readMetaHeader(file).fields, frameCount, file, unused);
}

TrackedSequence readTrackedSequence(const std::filesystem::path& file, const TrackedSequenceOptions& options,
                                    const Progress& progress) {
    // The input rules of every reader (io/InputFiles.h): a regular file, never a FIFO; and an
    // input of the command, so that no output (`phasecast export --overwrite`) replaces it.
    requireRegularFile(file);
    registerInput(file);
    TrackedSequence seq;
    std::vector<std::pair<std::string, std::string>> fields;
    const std::string name = lowercase(file.filename().string());
    if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) {
        NrrdHeader h;
        seq.images = readNrrd(file, progress, &h);
        fields = h.keyValues;
    } else {
        MetaHeader h;
        seq.images = readMetaImage(file, progress, &h);
        fields = h.fields;
    }
    if (!seq.images.isPlanar())
        throw InputError(file, "DimSize", "a tracked sequence holds 2D frames (expected a list of 2D images)");
    parseTrackedFields(fields, seq.images.frameCount(), file, seq);

    if (!options.calibration.empty()) {
        registerInput(options.calibration);
        const std::string c = lowercase(options.calibration.filename().string());
        if (endsWith(c, ".xml")) seq.staticTransforms = readPlusCoordinateDefinitions(options.calibration);
        else if (endsWith(c, ".tfm") || isItkTransformFile(options.calibration))
            seq.staticTransforms["ImageToProbe"] = readItkTransform(options.calibration).movingFromFixed;
        else seq.staticTransforms["ImageToProbe"] = readMatrixFile(options.calibration);
    }

    // The image readers took the phases from the timestamps where they increase (the cine rule,
    // one cycle assumed: io/meta/SequenceTimestamps.h); a heart rate or R peaks place them here.
    std::vector<double> times;
    for (const auto& f : seq.frames) times.push_back(f.timestampSeconds);
    if (times.size() >= 2) seq.images.frameTimeMs = 1000.0 * (times.back() - times.front()) / double(times.size() - 1);
    if (seq.images.frameTimeMs < 0.0) seq.images.frameTimeMs = 0.0;
    try {
        assignFramePhases(seq.images, times, options.heartRateBpm, options.rPeakSeconds);
    } catch (const std::invalid_argument& e) {
        throw InputError(file, "Timestamp", e.what());
    }
    return seq;
}

}  // namespace phasecast::io
