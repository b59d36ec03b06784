// Live messages -> the frames of a PLUS sequence: a 2D IMAGE and the TRANSFORMs that carry its
// timestamp make one tracked frame, as PLUS Server sends a tracked frame (the image first, then
// each transform, all with the frame's timestamp). The image's own matrix is recorded as the
// transform its device name says ("Image_Reference": ImageToReference). A transform that was
// seen before but did not come with this frame is recorded as INVALID for it (PLUS sends only
// valid transforms), so that a replayed sequence records back with the same statuses.
//
// What else arrived since the previous frame goes with the next frame that completes, as its
// custom fields (FILE_FORMATS.md, "Live recordings"): the ECG's samples (SENSOR messages of the
// device "ECG", each sample with its time) as EcgSamples, EcgSamples2, ... ("t mV" pairs, 25 a
// line), the R peaks detected in it live (io::LiveEcg) as EcgRPeaks, and every STATUS and STRING
// message as IgtlStatus1, IgtlString1, ... What waits for a frame is bounded: beyond
// MaxPendingSamples samples (or MaxPendingTexts messages) without one, the newest are dropped and
// counted, as are samples that are no finite number.
#pragma once

#include "fusion/TrackedSequence.h"
#include "io/igtl/LiveEcg.h"
#include "io/igtl/LiveMessage.h"
#include "io/tracked/TrackedSequenceRecorder.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phasecast::io {

// "Image_Reference" -> "ImageToReference". Empty for a device without '_' (no frame named: the
// pose is not recorded), or when the result is not a PLUS transform name of two frames.
std::string imagePoseTransformName(const std::string& device);

class TrackedFrameAssembler {
public:
    // Feeds one message; returns the frame it completed, if any.
    std::optional<RecordedFrame> add(const LiveMessage& message);
    // The frame still waiting for its transforms, when the stream has been quiet for
    // `quietSeconds` (steady clock) or has ended (quietSeconds 0).
    std::optional<RecordedFrame> flush(double nowSeconds, double quietSeconds = 0.0);

    const LiveEcg& ecg() const { return ecg_; }
    std::uint64_t droppedExtras() const { return droppedExtras_; }  // samples and texts beyond the bounds
    std::uint64_t skippedVolumes() const { return skippedVolumes_; }
    std::uint64_t skippedNames() const { return skippedNames_; }  // transforms not named AToB

    static constexpr std::size_t MaxPendingSamples = 360000;  // 1000 s of a 360 Hz ECG
    static constexpr std::size_t MaxPendingTexts = 256;
    // Lines under PLUS's 1000 characters at the widest: a 32-bit second with 6 decimals (17
    // characters) and a value of 6 digits with an exponent (12), 25 pairs, or 40 R-peak times.
    static constexpr std::size_t SamplesPerLine = 25, PeaksPerLine = 40;

private:
    std::optional<RecordedFrame> finish();
    void addExtras(const LiveMessage& message);
    std::vector<std::pair<std::string, std::string>> takeExtras();

    std::optional<RecordedFrame> pending_;
    double pendingReceived_ = 0.0;
    std::map<std::string, RecordedTransform> pendingTransforms_;
    std::map<std::string, double> seen_;  // every transform name so far, and its latest timestamp
    std::map<std::string, std::pair<double, dmat4>> early_;  // transforms that came before their image
    LiveEcg ecg_;
    std::vector<fusion::EcgSample> samples_;  // since the last frame
    std::vector<double> peaks_;
    std::vector<std::pair<std::string, std::string>> texts_;  // IgtlStatus / IgtlString, value
    std::uint64_t skippedVolumes_ = 0, skippedNames_ = 0, droppedExtras_ = 0;
};

}  // namespace phasecast::io
