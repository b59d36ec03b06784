// Packing OpenIGTLink messages through the library, as PLUS Server sends them: an IMAGE whose
// matrix is the image's pose (the centre convention of LiveMessage.h), a TRANSFORM per named
// transform, a SENSOR block per ECG chunk, STATUS and STRING. Each carries its timestamp (the
// header holds a 32-bit fraction of a second; the library converts it to within about 20 ns).
#pragma once

#include "io/igtl/LiveMessage.h"

#include <string>
#include <vector>

namespace phasecast::io {

// A packed message: the bytes Socket::Send sends.
struct IgtlPacked {
    std::vector<unsigned char> bytes;
};

IgtlPacked packImage(const std::string& device, double timestampSeconds, const LiveImage& image);
IgtlPacked packTransform(const std::string& device, double timestampSeconds, const dmat4& toFromFrom);
IgtlPacked packSensor(const std::string& device, double timestampSeconds, const std::vector<double>& values, std::uint64_t unit = 0);
IgtlPacked packStatus(const std::string& device, double timestampSeconds, const LiveStatus& status);
IgtlPacked packString(const std::string& device, double timestampSeconds, const std::string& text);

// The largest SENSOR block: its array length is one byte.
constexpr std::size_t MaxSensorValues = 255;

}  // namespace phasecast::io
