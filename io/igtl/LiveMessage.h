// What arrives over OpenIGTLink, decoded into plain data: an image (2D or 3D), named transforms
// (TRANSFORM, and each element of TDATA / QTDATA), a status, a string, a sensor reading (an ECG
// sample block). Each carries the sender's device name and timestamp and the local time it was
// received, so that latency (message timestamp -> display) and rates can be measured.
//
// Device names follow PLUS: an IMAGE named "Image_Reference" is the image in the Reference
// coordinate frame, its matrix the pose of the image there; a TRANSFORM named "ProbeToTracker"
// is trackerFromProbe. The scene's registration maps Reference to the MR.
#pragma once

#include "fusion/Math.h"
#include "fusion/VolumeSequence.h"

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace phasecast::io {

// An IMAGE message's content. `pixels` holds dims.x * dims.y * dims.z * components samples of
// scalarType, x fastest, little-endian as in memory here.
struct LiveImage {
    fusion::ScalarType scalarType = fusion::ScalarType::UInt8;
    int components = 1;
    ivec3 dims{1, 1, 1};
    std::shared_ptr<const std::vector<std::byte>> pixels;
    // As the message carries them: the normalized axes and the translation (the image centre,
    // OpenIGTLink's convention), and the spacing (mm per pixel).
    dmat4 messageMatrix{1.0};
    dvec3 spacing{1.0};
    // frameFromIndex: where pixel (i, j, k) lies in the coordinate frame the device name says
    // ("Image_Reference": Reference), through imageCentreIndex below.
    dmat4 frameFromIndex{1.0};
};

// The index of the point an IMAGE matrix's translation names, as PLUS packs it
// (vtkPlusIgtlMessageCommon::PackImageMessage): a 2D frame's centre is (w/2, h/2, 0); a volume's
// (vtkIGTLToMRMLImage, Slicer, and PLUS for volumes) is ((w-1)/2, (h-1)/2, (d-1)/2).
dvec3 imageCentreIndex(const ivec3& dims);
// frameFromIndex from a message's normalized matrix, spacing and dims, and back.
dmat4 frameFromIndexOf(const dmat4& messageMatrix, const dvec3& spacing, const ivec3& dims);
void messageMatrixOf(const dmat4& frameFromIndex, const ivec3& dims, dmat4& messageMatrix, dvec3& spacing);

struct LiveTransform {
    std::string name;  // PLUS name, e.g. "ProbeToTracker"
    dmat4 toFromFrom{1.0};
};
struct LiveTransforms {
    std::vector<LiveTransform> transforms;  // one for TRANSFORM, one per element for TDATA/QTDATA
};
struct LiveStatus {
    int code = 0, subCode = 0;
    std::string errorName, text;
};
struct LiveText {
    std::string text;
};
struct LiveSensor {
    std::vector<double> values;  // one block of samples (an ECG: millivolts)
    std::uint64_t unit = 0;      // the packed OpenIGTLink unit
};

struct LiveMessage {
    std::string type;    // "IMAGE", "TRANSFORM", "TDATA", "QTDATA", "STATUS", "STRING", "SENSOR"
    std::string device;  // the sender's device name
    double timestampSeconds = 0.0;  // the sender's timestamp
    double receivedSeconds = 0.0;   // steady-clock time here when it was decoded
    std::variant<LiveImage, LiveTransforms, LiveStatus, LiveText, LiveSensor> content;
};

// Seconds on the steady clock (what receivedSeconds is measured in).
double liveClockSeconds();

}  // namespace phasecast::io
