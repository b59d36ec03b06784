#include "io/igtl/IgtlReceive.h"

#include <igtlImageMessage.h>
#include <igtlMath.h>
#include <igtlMessageHeader.h>
#include <igtlQuaternionTrackingDataMessage.h>
#include <igtlSensorMessage.h>
#include <igtlSocket.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTrackingDataMessage.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>
#include <igtl_image.h>
#include <igtl_qtdata.h>
#include <igtl_sensor.h>
#include <igtl_string.h>
#include <igtl_tdata.h>
#include <igtl_transform.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace phasecast::io {

namespace {

// STATUS body: code (2), sub-code (8), error name (20), then the NUL-terminated status text.
constexpr std::size_t StatusFixedBytes = 30;

IgtlRead fail(IgtlProblem problem, std::string detail) {
    IgtlRead r;
    r.problem = problem;
    r.detail = std::move(detail);
    return r;
}

dmat4 toDmat4(const igtl::Matrix4x4& m) {
    dmat4 out(1.0);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) out[col][row] = m[row][col];  // glm is column-major
    return out;
}

// A fixed-size, NUL-padded text field of a header: printable ASCII, then only NULs.
bool printableField(const char* field, std::size_t size) {
    std::size_t n = 0;
    while (n < size && field[n] != '\0') {
        if (field[n] < 0x20 || field[n] > 0x7e) return false;
        ++n;
    }
    for (std::size_t k = n; k < size; ++k)
        if (field[k] != '\0') return false;
    return true;
}

struct ImageLayout {
    fusion::ScalarType type = fusion::ScalarType::UInt8;
    std::size_t scalarBytes = 1;
    bool bigEndian = false;
};

// The IMAGE body's own header against the body's length, before the library reads it.
IgtlProblem checkImageBody(const unsigned char* body, std::uint64_t bytes, const IgtlLimits& limits, ImageLayout& layout,
                           std::string& detail) {
    if (bytes < IGTL_IMAGE_HEADER_SIZE) return detail = "an IMAGE body shorter than its header", IgtlProblem::Malformed;
    igtl_image_header h;
    std::memcpy(&h, body, sizeof h);
    igtl_image_convert_byte_order(&h);
    switch (h.scalar_type) {
        case IGTL_IMAGE_STYPE_TYPE_UINT8: layout.type = fusion::ScalarType::UInt8; break;
        case IGTL_IMAGE_STYPE_TYPE_INT8: layout.type = fusion::ScalarType::Int8; break;
        case IGTL_IMAGE_STYPE_TYPE_UINT16: layout.type = fusion::ScalarType::UInt16; break;
        case IGTL_IMAGE_STYPE_TYPE_INT16: layout.type = fusion::ScalarType::Int16; break;
        case IGTL_IMAGE_STYPE_TYPE_FLOAT32: layout.type = fusion::ScalarType::Float32; break;
        default:
            return detail = "IMAGE scalar type " + std::to_string(int(h.scalar_type)) + " (expected uint8, int8, uint16, int16 or float32)",
                   IgtlProblem::Unsupported;
    }
    layout.scalarBytes = fusion::bytesPerScalar(layout.type);
    const bool colour = h.num_components == 3 || h.num_components == 4;
    if (h.num_components != 1 && !(colour && layout.type == fusion::ScalarType::UInt8))
        return detail = "IMAGE with " + std::to_string(int(h.num_components)) + " components (expected 1, or 3/4 of uint8)",
               IgtlProblem::Unsupported;
    if (h.endian != IGTL_IMAGE_ENDIAN_BIG && h.endian != IGTL_IMAGE_ENDIAN_LITTLE)
        return detail = "IMAGE endian " + std::to_string(int(h.endian)), IgtlProblem::Malformed;
    layout.bigEndian = h.endian == IGTL_IMAGE_ENDIAN_BIG;
    std::uint64_t samples = h.num_components;
    for (int a = 0; a < 3; ++a) {
        if (h.size[a] == 0) return detail = "an IMAGE with a zero dimension", IgtlProblem::Malformed;
        if (h.subvol_offset[a] != 0 || h.subvol_size[a] != h.size[a])
            return detail = "an IMAGE sub-volume (only whole images are taken)", IgtlProblem::Unsupported;
        samples *= h.size[a];  // at most 65535^3 * 4: no overflow in 64 bits
    }
    const std::uint64_t data = samples * layout.scalarBytes;
    if (data > limits.maxMessageBytes) return detail = "an IMAGE of " + std::to_string(data) + " bytes", IgtlProblem::Oversized;
    if (bytes != IGTL_IMAGE_HEADER_SIZE + data)
        return detail = "an IMAGE body of " + std::to_string(bytes) + " bytes for " + std::to_string(h.size[0]) + "x" +
                        std::to_string(h.size[1]) + "x" + std::to_string(h.size[2]) + " pixels",
               IgtlProblem::Malformed;
    return IgtlProblem::None;
}

// Each type's body layout against its length, read through the library's own structs.
IgtlProblem checkBody(const std::string& type, const unsigned char* body, std::uint64_t bytes, const IgtlLimits& limits,
                      ImageLayout& image, std::string& detail) {
    if (type == "IMAGE") return checkImageBody(body, bytes, limits, image, detail);
    if (type == "TRANSFORM" && bytes != IGTL_TRANSFORM_SIZE) return detail = "a TRANSFORM body not of 48 bytes", IgtlProblem::Malformed;
    if (type == "TDATA" && bytes % IGTL_TDATA_ELEMENT_SIZE != 0) return detail = "a TDATA body not of whole elements", IgtlProblem::Malformed;
    if (type == "QTDATA" && bytes % IGTL_QTDATA_ELEMENT_SIZE != 0) return detail = "a QTDATA body not of whole elements", IgtlProblem::Malformed;
    if (type == "STATUS" && (bytes <= StatusFixedBytes || body[bytes - 1] != '\0'))
        return detail = "a STATUS body without its NUL-terminated text", IgtlProblem::Malformed;
    if (type == "STRING") {
        if (bytes < IGTL_STRING_HEADER_SIZE) return detail = "a STRING body shorter than its header", IgtlProblem::Malformed;
        igtl_string_header h;
        std::memcpy(&h, body, sizeof h);
        igtl_string_convert_byte_order(&h);
        if (bytes != IGTL_STRING_HEADER_SIZE + std::uint64_t(h.length)) return detail = "a STRING length beyond its body", IgtlProblem::Malformed;
    }
    if (type == "SENSOR") {
        if (bytes < IGTL_SENSOR_HEADER_SIZE) return detail = "a SENSOR body shorter than its header", IgtlProblem::Malformed;
        const std::uint8_t length = body[0];  // larray: the first byte, no byte order
        if (bytes != IGTL_SENSOR_HEADER_SIZE + 8ull * length) return detail = "a SENSOR array length beyond its body", IgtlProblem::Malformed;
    }
    return IgtlProblem::None;
}

igtl::MessageBase::Pointer messageFor(const std::string& type) {
    if (type == "IMAGE") return igtl::ImageMessage::New().GetPointer();
    if (type == "TRANSFORM") return igtl::TransformMessage::New().GetPointer();
    if (type == "TDATA") return igtl::TrackingDataMessage::New().GetPointer();
    if (type == "QTDATA") return igtl::QuaternionTrackingDataMessage::New().GetPointer();
    if (type == "STATUS") return igtl::StatusMessage::New().GetPointer();
    if (type == "STRING") return igtl::StringMessage::New().GetPointer();
    if (type == "SENSOR") return igtl::SensorMessage::New().GetPointer();
    return nullptr;
}

void swapSamples(std::vector<std::byte>& bytes, std::size_t scalarBytes) {
    for (std::size_t i = 0; i + scalarBytes <= bytes.size(); i += scalarBytes) std::reverse(bytes.begin() + long(i), bytes.begin() + long(i + scalarBytes));
}

LiveImage decodeImage(igtl::ImageMessage& m, const ImageLayout& layout) {
    LiveImage image;
    image.scalarType = layout.type;
    image.components = m.GetNumComponents();
    int size[3];
    float spacing[3];
    m.GetDimensions(size);
    m.GetSpacing(spacing);
    image.dims = {size[0], size[1], size[2]};
    image.spacing = {spacing[0], spacing[1], spacing[2]};
    igtl::Matrix4x4 matrix;
    m.GetMatrix(matrix);
    image.messageMatrix = toDmat4(matrix);
    image.frameFromIndex = frameFromIndexOf(image.messageMatrix, image.spacing, image.dims);
    const std::size_t bytes = std::size_t(size[0]) * size[1] * size[2] * image.components * layout.scalarBytes;
    auto pixels = std::make_shared<std::vector<std::byte>>(bytes);
    std::memcpy(pixels->data(), m.GetScalarPointer(), bytes);
    if (layout.bigEndian && layout.scalarBytes > 1) swapSamples(*pixels, layout.scalarBytes);
    image.pixels = std::move(pixels);
    return image;
}

LiveTransforms decodeTransforms(const std::string& type, const std::string& device, igtl::MessageBase& m) {
    LiveTransforms out;
    igtl::Matrix4x4 matrix;
    if (type == "TRANSFORM") {
        static_cast<igtl::TransformMessage&>(m).GetMatrix(matrix);
        out.transforms.push_back({device, toDmat4(matrix)});
    } else if (type == "TDATA") {
        auto& t = static_cast<igtl::TrackingDataMessage&>(m);
        for (int i = 0; i < t.GetNumberOfTrackingDataElements(); ++i) {
            igtl::TrackingDataElement::Pointer e;
            t.GetTrackingDataElement(i, e);
            e->GetMatrix(matrix);
            out.transforms.push_back({e->GetName(), toDmat4(matrix)});
        }
    } else {
        auto& q = static_cast<igtl::QuaternionTrackingDataMessage&>(m);
        for (int i = 0; i < q.GetNumberOfQuaternionTrackingDataElements(); ++i) {
            igtl::QuaternionTrackingDataElement::Pointer e;
            q.GetQuaternionTrackingDataElement(i, e);
            float position[3], quaternion[4];
            e->GetPosition(position);
            e->GetQuaternion(quaternion);
            igtl::QuaternionToMatrix(quaternion, matrix);
            for (int r = 0; r < 3; ++r) matrix[r][3] = position[r];
            out.transforms.push_back({e->GetName(), toDmat4(matrix)});
        }
    }
    return out;
}

LiveMessage decode(const std::string& type, igtl::MessageHeader& header, igtl::MessageBase& m, const ImageLayout& layout) {
    LiveMessage out;
    out.type = type;
    out.device = header.GetDeviceName();
    unsigned int sec = 0, nanosec = 0;
    igtl::TimeStamp::Pointer ts = igtl::TimeStamp::New();
    header.GetTimeStamp(ts);
    ts->GetTimeStamp(&sec, &nanosec);
    out.timestampSeconds = double(sec) + double(nanosec) * 1e-9;
    if (type == "IMAGE") out.content = decodeImage(static_cast<igtl::ImageMessage&>(m), layout);
    else if (type == "TRANSFORM" || type == "TDATA" || type == "QTDATA") out.content = decodeTransforms(type, out.device, m);
    else if (type == "STATUS") {
        auto& s = static_cast<igtl::StatusMessage&>(m);
        out.content = LiveStatus{s.GetCode(), int(s.GetSubCode()), s.GetErrorName(), s.GetStatusString()};
    } else if (type == "STRING") {
        out.content = LiveText{static_cast<igtl::StringMessage&>(m).GetString()};
    } else {
        auto& s = static_cast<igtl::SensorMessage&>(m);
        LiveSensor sensor;
        for (unsigned int i = 0; i < s.GetLength(); ++i) sensor.values.push_back(s.GetValue(i));
        sensor.unit = s.GetUnit();
        out.content = std::move(sensor);
    }
    out.receivedSeconds = liveClockSeconds();
    return out;
}

// Reads and discards a body of a type phasecast does not take, in bounded pieces.
bool skipBody(igtl::Socket& socket, std::uint64_t bytes) {
    std::vector<char> piece(std::size_t(std::min<std::uint64_t>(bytes, 1 << 16)));
    while (bytes > 0) {
        const int want = int(std::min<std::uint64_t>(bytes, piece.size()));
        if (socket.Receive(piece.data(), want) != want) return false;
        bytes -= std::uint64_t(want);
    }
    return true;
}

}  // namespace

const char* igtlProblemName(IgtlProblem problem) {
    switch (problem) {
        case IgtlProblem::None: return "ok";
        case IgtlProblem::Ignored: return "ignored type";
        case IgtlProblem::BadCrc: return "bad CRC";
        case IgtlProblem::Malformed: return "malformed";
        case IgtlProblem::Unsupported: return "unsupported";
        case IgtlProblem::Garbage: return "garbage";
        case IgtlProblem::Oversized: return "oversized";
        case IgtlProblem::Truncated: return "truncated";
        case IgtlProblem::Closed: return "closed";
    }
    return "?";
}

bool igtlStreamFramed(IgtlProblem problem) {
    return problem == IgtlProblem::None || problem == IgtlProblem::Ignored || problem == IgtlProblem::BadCrc ||
           problem == IgtlProblem::Malformed || problem == IgtlProblem::Unsupported;
}

IgtlRead readIgtlMessage(igtl::Socket& socket, const IgtlLimits& limits) {
    igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
    header->InitPack();
    const int got = socket.Receive(header->GetPackPointer(), header->GetPackSize());
    if (got == 0) return fail(IgtlProblem::Closed, "the peer closed the connection");
    if (got != header->GetPackSize()) return fail(IgtlProblem::Truncated, "a header cut short");
    igtl_header raw;
    std::memcpy(&raw, header->GetPackPointer(), IGTL_HEADER_SIZE);
    igtl_header_convert_byte_order(&raw);
    if (raw.version != IGTL_HEADER_VERSION || !printableField(raw.name, IGTL_HEADER_TYPE_SIZE) || raw.name[0] == '\0' ||
        !printableField(raw.device_name, IGTL_HEADER_NAME_SIZE))
        return fail(IgtlProblem::Garbage, "not an OpenIGTLink version 1 header");
    if (raw.body_size > limits.maxMessageBytes)
        return fail(IgtlProblem::Oversized, "a body of " + std::to_string(raw.body_size) + " bytes (limit " +
                                                std::to_string(limits.maxMessageBytes) + ")");
    header->Unpack();
    const std::string type(raw.name, strnlen(raw.name, IGTL_HEADER_TYPE_SIZE));
    igtl::MessageBase::Pointer message = messageFor(type);
    if (message.IsNull()) {
        if (!skipBody(socket, raw.body_size)) return fail(IgtlProblem::Truncated, type + " body cut short");
        return fail(IgtlProblem::Ignored, type);
    }
    message->SetMessageHeader(header);
    message->AllocatePack();
    const int body = message->GetPackBodySize();
    if (body > 0 && socket.Receive(message->GetPackBodyPointer(), body) != body)
        return fail(IgtlProblem::Truncated, type + " body cut short");
    ImageLayout layout;
    std::string detail;
    const IgtlProblem shape = checkBody(type, static_cast<const unsigned char*>(message->GetPackBodyPointer()), std::uint64_t(body), limits, layout, detail);
    // An oversized image inside a body within the limit cannot be: its data would be the body.
    if (shape != IgtlProblem::None) return fail(shape == IgtlProblem::Oversized ? IgtlProblem::Malformed : shape, detail);
    if (!(message->Unpack(1) & igtl::MessageHeader::UNPACK_BODY)) return fail(IgtlProblem::BadCrc, type + " from " + header->GetDeviceName());
    IgtlRead r;
    r.message = decode(type, *header, *message, layout);
    return r;
}

}  // namespace phasecast::io
