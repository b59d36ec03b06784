// Every frame of every modality of a scene, resident on the GPU: one immutable texture per
// frame (3D for volumes, 16-bit where the data is 16-bit; 2D for planes: RG16 value + sector
// mask for gray frames, RGBA8 for colour ones), uploaded once.
// Playback binds the textures of the current phase; nothing is re-uploaded while playing.
// Also the transfer-function texture (one row per volume layer). GPU memory is counted.
#pragma once

#include "fusion/Scene.h"
#include "render/gl/Texture.h"

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace phasecast::render {

// The frames of one sequence as textures.
class ResidentSequence {
public:
    ResidentSequence() = default;
    // Volumes: one 3D texture per frame. Planes: 2D texels with the sector mask (PlaneTexels).
    static ResidentSequence volume(const fusion::VolumeSequence& sequence);
    static ResidentSequence plane(const fusion::PlaneLayer& layer);

    const gl::Texture& frame(std::size_t k) const { return frames_.at(k); }
    gl::Texture& frame(std::size_t k) { return frames_.at(k); }
    std::size_t frameCount() const { return frames_.size(); }
    std::size_t bytes() const;

    // Internal/pixel format used for a volume sequence's scalar type.
    struct Format { GLenum internal, format, type; };
    static Format volumeFormat(fusion::ScalarType type);

private:
    std::vector<gl::Texture> frames_;
};

using UploadProgress = std::function<void(std::size_t uploadedFrames, std::size_t totalFrames)>;

class GpuScene {
public:
    GpuScene();
    // Uploads what the scene holds that is not resident yet, drops what it no longer holds and
    // refreshes the transfer functions (cheap: 256 texels per volume).
    void sync(const fusion::Scene& scene, const UploadProgress& progress = {});

    const ResidentSequence& volume(const fusion::VolumeLayer& layer) const;
    const ResidentSequence& plane(const fusion::PlaneLayer& layer) const;
    const gl::Texture& transferFunctions() const { return transfer_; }
    // Bytes of texture memory held: frames plus transfer functions.
    std::size_t gpuBytes() const;
    // Frames uploaded since creation (a test checks that playback uploads nothing).
    std::size_t uploadCount() const { return uploads_; }

    // Overwrites the texture of one resident frame from host memory: what a renderer without
    // resident phases does every frame. Only the benchmark's `reupload` mode calls it.
    void overwriteVolumeFrame(const fusion::VolumeLayer& layer, std::size_t frame, const void* data);

private:
    // Keyed by address; each entry holds the sequence it was made from, so that no other
    // sequence can be allocated at that address while the entry exists.
    struct Resident {
        std::shared_ptr<const fusion::VolumeSequence> source;
        ResidentSequence textures;
    };
    std::map<const fusion::VolumeSequence*, Resident> volumes_;
    std::map<std::string, Resident> planes_;  // by fusion::planeTexelKey
    gl::Texture transfer_;
    std::vector<glm::vec4> transferRows_;  // what transfer_ holds
    std::size_t uploads_ = 0;
};

}  // namespace phasecast::render
