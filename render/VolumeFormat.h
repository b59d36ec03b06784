// The texture format of a volume frame for its scalar type (16-bit data stays 16-bit): what the
// resident textures (GpuScene) and the streaming ring (FrameRing) both create and upload.
#pragma once

#include "fusion/VolumeSequence.h"

#include <epoxy/gl.h>

namespace phasecast::render {

struct VolumeTextureFormat {
    GLenum internal, format, type;
};

// Throws std::invalid_argument for an unknown type.
VolumeTextureFormat volumeTextureFormat(fusion::ScalarType type);

}  // namespace phasecast::render
