// Where a live stream comes from, as a scene names it: "igtl://HOST:PORT/DEVICE" (phasecast
// connects to HOST:PORT, as 3D Slicer connects to PLUS Server; DEVICE, optional, is the device
// name to take, e.g. "Image_Reference"), and whether a source string is one at all.
#pragma once

#include <filesystem>
#include <string>

namespace phasecast::io {

struct IgtlAddress {
    std::string host;
    int port = 18944;    // OpenIGTLink's registered port, PLUS Server's default
    std::string device;  // empty: every device
};

bool isIgtlSource(const std::string& source);
// Throws InputError(file, field, ...) naming what is wrong.
IgtlAddress parseIgtlAddress(const std::string& source, const std::filesystem::path& file, const std::string& field);

}  // namespace phasecast::io
