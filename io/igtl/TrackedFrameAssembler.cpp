#include "io/igtl/TrackedFrameAssembler.h"

#include "fusion/TrackedSequence.h"

#include <cmath>

namespace phasecast::io {

namespace {

bool sameTime(double a, double b) { return std::abs(a - b) < 1e-7; }  // timestamps are to the nanosecond

}  // namespace

std::string imagePoseTransformName(const std::string& device) {
    const std::size_t underscore = device.find('_');
    if (underscore == std::string::npos) return {};
    const std::string from = device.substr(0, underscore), to = device.substr(underscore + 1);
    const std::string name = from + "To" + to;
    return from != to && fusion::splitTransformName(name) ? name : std::string();
}

std::optional<RecordedFrame> TrackedFrameAssembler::finish() {
    if (!pending_) return std::nullopt;
    RecordedFrame frame = std::move(*pending_);
    pending_.reset();
    for (const auto& [name, t] : pendingTransforms_) frame.transforms.push_back(t);
    for (const auto& [name, time] : seen_)
        if (!pendingTransforms_.count(name)) frame.transforms.push_back({name, dmat4(1.0), false});
    pendingTransforms_.clear();
    return frame;
}

std::optional<RecordedFrame> TrackedFrameAssembler::add(const LiveMessage& m) {
    std::optional<RecordedFrame> done;
    if (pending_ && !sameTime(m.timestampSeconds, pending_->timestampSeconds)) done = finish();
    if (const auto* image = std::get_if<LiveImage>(&m.content)) {
        if (pending_) done = finish();  // two images at one time: each is its own frame
        if (image->dims.z != 1) {
            ++skippedVolumes_;
            return done;
        }
        RecordedFrame f;
        f.timestampSeconds = m.timestampSeconds;
        f.scalarType = image->scalarType;
        f.components = image->components;
        f.dims = {image->dims.x, image->dims.y};
        f.pixels = image->pixels;
        pending_ = std::move(f);
        pendingReceived_ = m.receivedSeconds;
        if (const std::string pose = imagePoseTransformName(m.device); !pose.empty()) {
            pendingTransforms_[pose] = {pose, image->frameFromIndex, true};
            seen_[pose] = m.timestampSeconds;
        }
        for (const auto& [name, e] : early_)
            if (sameTime(e.first, m.timestampSeconds)) pendingTransforms_[name] = {name, e.second, true};
        early_.clear();
    } else if (const auto* transforms = std::get_if<LiveTransforms>(&m.content)) {
        for (const LiveTransform& t : transforms->transforms) {
            if (!fusion::splitTransformName(t.name)) {
                ++skippedNames_;
                continue;
            }
            seen_[t.name] = m.timestampSeconds;
            if (pending_ && sameTime(m.timestampSeconds, pending_->timestampSeconds))
                pendingTransforms_[t.name] = {t.name, t.toFromFrom, true};
            else
                early_[t.name] = {m.timestampSeconds, t.toFromFrom};
        }
    }
    return done;
}

std::optional<RecordedFrame> TrackedFrameAssembler::flush(double nowSeconds, double quietSeconds) {
    if (!pending_ || nowSeconds - pendingReceived_ < quietSeconds) return std::nullopt;
    return finish();
}

}  // namespace phasecast::io
