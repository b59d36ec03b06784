#include "io/igtl/IgtlSend.h"

#include <igtlImageMessage.h>
#include <igtlSensorMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTransformMessage.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace phasecast::io {

namespace {

void toIgtl(const dmat4& m, igtl::Matrix4x4& out) {
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) out[row][col] = float(m[col][row]);  // glm is column-major
}

// Seconds and nanoseconds exactly as the decimal timestamp says, to the nanosecond.
void stamp(igtl::MessageBase& m, const std::string& device, double seconds) {
    if (!(seconds >= 0.0) || seconds > 4.0e9) throw std::invalid_argument("OpenIGTLink timestamps are 0 to 2^32 s, found " + std::to_string(seconds));
    double whole = std::floor(seconds);
    double nanos = std::round((seconds - whole) * 1e9);
    if (nanos >= 1e9) whole += 1.0, nanos -= 1e9;
    igtl::TimeStamp::Pointer ts = igtl::TimeStamp::New();
    ts->SetTime(igtlUint32(whole), igtlUint32(nanos));
    m.SetDeviceName(device.c_str());
    m.SetTimeStamp(ts);
}

IgtlPacked bytesOf(igtl::MessageBase& m) {
    m.Pack();
    const auto* p = static_cast<const unsigned char*>(m.GetPackPointer());
    return {std::vector<unsigned char>(p, p + m.GetPackSize())};
}

int igtlScalarType(fusion::ScalarType type) {
    switch (type) {
        case fusion::ScalarType::UInt8: return igtl::ImageMessage::TYPE_UINT8;
        case fusion::ScalarType::Int8: return igtl::ImageMessage::TYPE_INT8;
        case fusion::ScalarType::UInt16: return igtl::ImageMessage::TYPE_UINT16;
        case fusion::ScalarType::Int16: return igtl::ImageMessage::TYPE_INT16;
        case fusion::ScalarType::Float32: return igtl::ImageMessage::TYPE_FLOAT32;
    }
    throw std::invalid_argument("no OpenIGTLink scalar type");
}

}  // namespace

IgtlPacked packImage(const std::string& device, double timestampSeconds, const LiveImage& image) {
    igtl::ImageMessage::Pointer m = igtl::ImageMessage::New();
    int size[3] = {image.dims.x, image.dims.y, image.dims.z}, offset[3] = {0, 0, 0};
    for (int s : size)
        if (s < 1 || s > 65535) throw std::invalid_argument("OpenIGTLink image dimensions are 1 to 65535");
    dmat4 matrix;
    dvec3 spacing;
    messageMatrixOf(image.frameFromIndex, image.dims, matrix, spacing);
    float spacingF[3] = {float(spacing.x), float(spacing.y), float(spacing.z)};
    m->SetDimensions(size);
    m->SetSpacing(spacingF);
    m->SetScalarType(igtlScalarType(image.scalarType));
    m->SetNumComponents(image.components);
    m->SetEndian(igtl::ImageMessage::ENDIAN_LITTLE);
    m->SetSubVolume(size, offset);
    m->AllocateScalars();
    const std::size_t bytes = std::size_t(m->GetImageSize());
    if (!image.pixels || image.pixels->size() != bytes) throw std::invalid_argument("image pixels do not match its dimensions");
    std::memcpy(m->GetScalarPointer(), image.pixels->data(), bytes);
    igtl::Matrix4x4 igtlMatrix;
    toIgtl(matrix, igtlMatrix);
    m->SetMatrix(igtlMatrix);
    stamp(*m, device, timestampSeconds);
    return bytesOf(*m);
}

IgtlPacked packTransform(const std::string& device, double timestampSeconds, const dmat4& toFromFrom) {
    igtl::TransformMessage::Pointer m = igtl::TransformMessage::New();
    igtl::Matrix4x4 matrix;
    toIgtl(toFromFrom, matrix);
    m->SetMatrix(matrix);
    stamp(*m, device, timestampSeconds);
    return bytesOf(*m);
}

IgtlPacked packSensor(const std::string& device, double timestampSeconds, const std::vector<double>& values, std::uint64_t unit) {
    if (values.empty() || values.size() > MaxSensorValues) throw std::invalid_argument("a SENSOR block holds 1 to 255 values");
    igtl::SensorMessage::Pointer m = igtl::SensorMessage::New();
    m->SetLength(unsigned(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) m->SetValue(unsigned(i), values[i]);
    m->SetUnit(igtl::igtlUnit(unit));
    stamp(*m, device, timestampSeconds);
    return bytesOf(*m);
}

IgtlPacked packStatus(const std::string& device, double timestampSeconds, const LiveStatus& status) {
    igtl::StatusMessage::Pointer m = igtl::StatusMessage::New();
    m->SetCode(status.code);
    m->SetSubCode(status.subCode);
    m->SetErrorName(status.errorName.c_str());
    m->SetStatusString(status.text.c_str());
    stamp(*m, device, timestampSeconds);
    return bytesOf(*m);
}

IgtlPacked packString(const std::string& device, double timestampSeconds, const std::string& text) {
    igtl::StringMessage::Pointer m = igtl::StringMessage::New();
    m->SetString(text.c_str());
    stamp(*m, device, timestampSeconds);
    return bytesOf(*m);
}

}  // namespace phasecast::io
