#include "io/igtl/TrackedFrameAssembler.h"

#include "fusion/TrackedSequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phasecast::io {

namespace {

bool sameTime(double a, double b) { return std::abs(a - b) < 1e-7; }  // timestamps are to the nanosecond

// A header value on one line: control characters become spaces, and a sender's text is cut
// short (the header is rewritten whole at every sync).
std::string oneLine(const std::string& text, std::size_t most = 400) {
    std::string out = text.substr(0, most);
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    return out;
}

// A word of a value: no spaces (a device or error name; "-" when empty).
std::string word(const std::string& text) {
    std::string out = oneLine(text, 64);
    for (char& c : out)
        if (c == ' ') c = '_';
    return out.empty() ? "-" : out;
}

std::string number(const char* format, double v) {
    char text[40];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

}  // namespace

void TrackedFrameAssembler::addExtras(const LiveMessage& m) {
    if (const auto* s = std::get_if<LiveSensor>(&m.content)) {
        if (m.device != "ECG") return;  // LiveEcg's device: other sensors are not recorded
        for (double p : ecg_.add(m)) peaks_.push_back(p);
        // A block's samples follow its timestamp one sample period apart (LiveEcg's rule); the
        // rate is known from the second block on, and PLUS-like senders send one a message.
        const double rate = ecg_.sampleRateHz();
        for (std::size_t i = 0; i < s->values.size(); ++i) {
            if (samples_.size() >= MaxPendingSamples || !std::isfinite(s->values[i])) {
                ++droppedExtras_;
                continue;
            }
            samples_.push_back({m.timestampSeconds + (rate > 0.0 ? double(i) / rate : 0.0), s->values[i]});
        }
        return;
    }
    const auto* status = std::get_if<LiveStatus>(&m.content);
    const auto* text = std::get_if<LiveText>(&m.content);
    if (!status && !text) return;
    if (texts_.size() >= MaxPendingTexts) {
        ++droppedExtras_;
        return;
    }
    if (status)
        texts_.push_back({"IgtlStatus", word(m.device) + " " + std::to_string(status->code) + " " + std::to_string(status->subCode) + " " +
                                            word(status->errorName) + " " + oneLine(status->text)});
    else
        texts_.push_back({"IgtlString", word(m.device) + " " + oneLine(text->text)});
}

std::vector<std::pair<std::string, std::string>> TrackedFrameAssembler::takeExtras() {
    std::vector<std::pair<std::string, std::string>> out;
    for (std::size_t first = 0; first < samples_.size(); first += SamplesPerLine) {
        std::string line;
        for (std::size_t i = first; i < std::min(samples_.size(), first + SamplesPerLine); ++i)
            line += (line.empty() ? "" : " ") + number("%.6f", samples_[i].seconds) + " " + number("%.6g", samples_[i].millivolts);
        const std::size_t chunk = first / SamplesPerLine + 1;
        out.push_back({chunk == 1 ? "EcgSamples" : "EcgSamples" + std::to_string(chunk), line});
    }
    for (std::size_t first = 0; first < peaks_.size(); first += PeaksPerLine) {
        std::string line;
        for (std::size_t i = first; i < std::min(peaks_.size(), first + PeaksPerLine); ++i)
            line += (line.empty() ? "" : " ") + number("%.6f", peaks_[i]);
        const std::size_t chunk = first / PeaksPerLine + 1;
        out.push_back({chunk == 1 ? "EcgRPeaks" : "EcgRPeaks" + std::to_string(chunk), line});
    }
    std::size_t statuses = 0, strings = 0;
    for (const auto& [kind, value] : texts_)
        out.push_back({kind + std::to_string(kind == "IgtlStatus" ? ++statuses : ++strings), value});
    samples_.clear(), peaks_.clear(), texts_.clear();
    return out;
}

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
    frame.fields = takeExtras();
    return frame;
}

std::optional<RecordedFrame> TrackedFrameAssembler::add(const LiveMessage& m) {
    std::optional<RecordedFrame> done;
    addExtras(m);
    // Only tracking ends a frame: an ECG sample or a status between an image and its transforms
    // (another device's timing) must not cut them apart.
    const bool tracking = std::holds_alternative<LiveImage>(m.content) || std::holds_alternative<LiveTransforms>(m.content);
    if (tracking && pending_ && !sameTime(m.timestampSeconds, pending_->timestampSeconds)) done = finish();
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
