// Recording a live tracked stream as a PLUS sequence metafile while it arrives: FILE.igs.mha is
// the header (PLUS's per-frame fields: Seq_FrameNNNN_XToYTransform, ...Status, ...Timestamp,
// ...ImageStatus) and names its data file FILE.igs.raw (ElementDataFile), which the frames are
// appended to. Both are streamed, never held in memory: sync() makes the data durable
// (fdatasync) and then rewrites the header through the output module (a temporary file, fsync,
// rename), so the header on disk only ever names frames whose pixels are durable. Called once a
// second, a crash or a power cut loses at most the last second; the file is readable at every
// moment by readTrackedSequence (and by 3D Slicer and PLUS, which take a detached data file).
//
// The Image frame is PLUS's: pixel column and row (ElementSpacing 1, no offset); the image's pose
// and pixel size are in its transforms (ImageToReference for an "Image_Reference" device).
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"
#include "io/output/OutputFile.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace phasecast::io {

struct RecordedTransform {
    std::string name;  // PLUS name, e.g. "ProbeToTracker"
    dmat4 toFromFrom{1.0};
    bool ok = true;
};

struct RecordedFrame {
    double timestampSeconds = 0.0;
    fusion::ScalarType scalarType = fusion::ScalarType::UInt8;
    int components = 1;
    ivec2 dims{1, 1};
    std::shared_ptr<const std::vector<std::byte>> pixels;
    std::vector<RecordedTransform> transforms;
    bool imageOk = true;
    // Other per-frame fields, written as Seq_FrameNNNN_<name> = <value> (PLUS's custom frame
    // fields: what came with the frame, e.g. its ECG). Names are letters and digits; a value is
    // one line (PLUS reads header lines of up to 999 characters: keep it shorter).
    std::vector<std::pair<std::string, std::string>> fields;
};

class TrackedSequenceRecorder {
public:
    // Checks both targets (FILE.igs.mha and its data file) and creates the data file. Nothing
    // names it until the first sync() with a frame.
    TrackedSequenceRecorder(const std::filesystem::path& target, Overwrite overwrite);
    ~TrackedSequenceRecorder();
    TrackedSequenceRecorder(const TrackedSequenceRecorder&) = delete;
    TrackedSequenceRecorder& operator=(const TrackedSequenceRecorder&) = delete;

    // Appends a frame. Returns false (and records nothing) for a frame whose size, type or
    // channels differ from the first frame's (one sequence holds one kind of image), and once
    // the recording is full (MaxFrames, or a header of MaxHeaderBytes).
    bool add(const RecordedFrame& frame);
    // Makes every frame added so far durable and names them in the header.
    void sync();

    std::size_t frameCount() const { return frames_; }
    std::size_t durableFrameCount() const { return durable_; }
    std::uint64_t dataBytes() const { return dataBytes_; }
    const std::filesystem::path& dataFile() const { return dataPath_; }

    // Most frames one recording holds: the header (about 600 bytes a frame) stays within what
    // the MetaImage reader accepts (MaxMetaHeaderBytes).
    static constexpr std::size_t MaxFrames = 90000;
    // The header's per-frame fields together: within the MetaImage reader's MaxMetaHeaderBytes
    // (64 MiB), however much ECG the frames carry.
    static constexpr std::size_t MaxHeaderBytes = 60u << 20;

private:
    std::string headerText() const;

    std::filesystem::path target_, dataPath_;
    Overwrite overwrite_;
    int fd_ = -1;
    std::size_t frames_ = 0, durable_ = 0;
    std::uint64_t dataBytes_ = 0;
    RecordedFrame first_;     // the kind of image the sequence holds (pixels not kept)
    std::string frameLines_;  // the per-frame header fields of every frame added
};

}  // namespace phasecast::io
