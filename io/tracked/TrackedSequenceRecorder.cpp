#include "io/tracked/TrackedSequenceRecorder.h"

#include "io/output/OutputError.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace phasecast::io {

namespace {

const char* metaType(fusion::ScalarType t) {
    switch (t) {
        case fusion::ScalarType::UInt8: return "MET_UCHAR";
        case fusion::ScalarType::Int8: return "MET_CHAR";
        case fusion::ScalarType::UInt16: return "MET_USHORT";
        case fusion::ScalarType::Int16: return "MET_SHORT";
        case fusion::ScalarType::Float32: return "MET_FLOAT";
    }
    return "MET_UCHAR";
}

// FILE.igs.mha -> FILE.igs.raw (MetaIO's name for a detached data file).
std::filesystem::path dataPathOf(const std::filesystem::path& target) {
    std::filesystem::path p = target;
    return p.replace_extension(".raw");
}

// Values sent as float32 keep every digit they have with 9 significant digits.
std::string matrixText(const dmat4& m) {
    std::string out;
    char v[32];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            std::snprintf(v, sizeof v, "%s%.9g", out.empty() ? "" : " ", m[c][r]);
            out += v;
        }
    return out;
}

// A custom field's name: letters and digits only (the prefix and '=' stay unambiguous), not one
// of PLUS's own per-frame names.
bool isCustomFieldName(const std::string& name) {
    if (name.empty() || name == "Timestamp" || name == "ImageStatus" || name == "Status") return false;
    for (char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) return false;
    return name.size() < 9 || name.compare(name.size() - 9, 9, "Transform") != 0;
}

}  // namespace

TrackedSequenceRecorder::TrackedSequenceRecorder(const std::filesystem::path& target, Overwrite overwrite)
    : target_(target), dataPath_(dataPathOf(target)), overwrite_(overwrite) {
    checkOutputTarget(target_, overwrite);
    checkOutputTarget(dataPath_, overwrite);
    // checkOutputTarget allowed only a regular file here (with Overwrite::Yes): truncating it is
    // replacing it. O_NOFOLLOW: a link put there since is refused, never followed.
    const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | (overwrite == Overwrite::Yes ? O_TRUNC : O_EXCL);
    fd_ = ::open(dataPath_.c_str(), flags, 0666);
    if (fd_ < 0) throw systemOutputError(dataPath_, "cannot create the recording's data file", errno);
}

TrackedSequenceRecorder::~TrackedSequenceRecorder() {
    if (fd_ >= 0) ::close(fd_);
    // Nothing recorded: no header names the data file; leave nothing behind.
    if (durable_ == 0) ::unlink(dataPath_.c_str());
}

bool TrackedSequenceRecorder::add(const RecordedFrame& frame) {
    const std::size_t bytes = std::size_t(frame.dims.x) * frame.dims.y * frame.components * fusion::bytesPerScalar(frame.scalarType);
    if (!frame.pixels || frame.pixels->size() != bytes) throw std::invalid_argument("recorded frame: pixels do not match its size");
    if (frames_ == 0) {
        first_ = frame;
        first_.pixels.reset();
        first_.transforms.clear();
        first_.fields.clear();
    } else if (frame.dims != first_.dims || frame.scalarType != first_.scalarType || frame.components != first_.components) {
        return false;
    }
    if (frames_ >= MaxFrames) return false;
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "Seq_Frame%04zu_", frames_);
    std::string lines;
    for (const RecordedTransform& t : frame.transforms) {
        lines += prefix + t.name + "Transform = " + matrixText(t.ok ? t.toFromFrom : dmat4(1.0)) + "\n";
        lines += prefix + t.name + "TransformStatus = " + (t.ok ? "OK" : "INVALID") + "\n";
    }
    char stamp[64];
    std::snprintf(stamp, sizeof stamp, "%.9f", frame.timestampSeconds);
    lines += prefix + std::string("Timestamp = ") + stamp + "\n";
    lines += prefix + std::string("ImageStatus = ") + (frame.imageOk ? "OK" : "INVALID") + "\n";
    for (const auto& [name, value] : frame.fields) {
        if (!isCustomFieldName(name) || value.find_first_of("\r\n") != std::string::npos)
            throw std::invalid_argument("recorded frame: the field '" + name.substr(0, 40) + "' is no custom field of one line");
        lines += prefix + name + " = " + value + "\n";
    }
    if (frameLines_.size() + lines.size() > MaxHeaderBytes) return false;
    const auto* p = reinterpret_cast<const char*>(frame.pixels->data());
    for (std::size_t done = 0; done < bytes;) {
        const ssize_t n = ::write(fd_, p + done, bytes - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw systemOutputError(dataPath_, "cannot write a recorded frame", errno);
        done += std::size_t(n);
    }
    dataBytes_ += bytes;
    frameLines_ += lines;
    ++frames_;
    return true;
}

std::string TrackedSequenceRecorder::headerText() const {
    std::string h = "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                    "CompressedData = False\nDimSize = " +
                    std::to_string(first_.dims.x) + " " + std::to_string(first_.dims.y) + " " + std::to_string(frames_) + "\n";
    if (first_.components > 1) h += "ElementNumberOfChannels = " + std::to_string(first_.components) + "\n";
    h += "ElementSpacing = 1 1 1\nElementType = " + std::string(metaType(first_.scalarType)) +
         "\nKinds = domain domain list\nOffset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\n";
    h += frameLines_;
    h += "ElementDataFile = " + dataPath_.filename().string() + "\n";
    return h;
}

void TrackedSequenceRecorder::sync() {
    if (frames_ == durable_) return;
    if (::fdatasync(fd_) != 0) throw systemOutputError(dataPath_, "cannot make the recorded frames durable", errno);
    // After the first header, the recording's own header is replaced (atomically) each time.
    writeOutputFile(target_, durable_ == 0 ? overwrite_ : Overwrite::Yes, headerText());
    durable_ = frames_;
}

}  // namespace phasecast::io
