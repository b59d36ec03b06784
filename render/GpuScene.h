// Every frame of every modality of a scene, resident on the GPU: one immutable texture per
// frame (3D for volumes, 16-bit where the data is 16-bit; 2D for planes: RG16 value + sector
// mask for gray frames, RGBA8 for colour ones), uploaded once.
// Playback binds the textures of the current phase; nothing is re-uploaded while playing.
// A volume sequence still being read (io::readVolumeFrameByFrame: some `frames` entries still
// empty) is uploaded as its frames come: each sync() uploads the frames that have arrived since,
// and a frame not yet there is drawn from the nearest one that is (FrameView::substituted), so
// the first picture needs only phase 0. Once a frame is uploaded its host copy is not read again
// (the owner may free it: on llvmpipe textures are host memory too). A sequence over the budget
// streams (FrameRing) the frames that have arrived, and keeps reading their host copies.
// Also the transfer-function texture (one row per volume layer). GPU memory is counted.
#pragma once

#include "fusion/BrickGrid.h"
#include "fusion/MarchTables.h"
#include "fusion/PlaneTexels.h"
#include "fusion/Scene.h"
#include "fusion/SceneFrame.h"
#include "render/FrameRing.h"
#include "render/gl/Texture.h"

#include <cstddef>
#include <cstdint>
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
    // Volumes: one 3D texture per frame, made by uploadArrived() as each frame's data arrives.
    // Planes: 2D texels with the sector mask (PlaneTexels).
    static ResidentSequence emptyVolume(const fusion::VolumeSequence& sequence);  // no texture yet
    // Uploads every frame whose data is present and whose texture is not made yet; returns the
    // frames uploaded, in order.
    std::vector<std::size_t> uploadArrived(const fusion::VolumeSequence& sequence);
    bool resident(std::size_t k) const { return k < frames_.size() && bool(frames_[k]); }
    bool complete() const;
    static ResidentSequence plane(const fusion::PlaneLayer& layer);

    const gl::Texture& frame(std::size_t k) const { return frames_.at(k); }
    gl::Texture& frame(std::size_t k) { return frames_.at(k); }
    std::size_t frameCount() const { return frames_.size(); }
    std::size_t bytes() const;

private:
    std::vector<gl::Texture> frames_;
};

using UploadProgress = std::function<void(std::size_t uploadedFrames, std::size_t totalFrames)>;

// The texture a volume layer's frame k is drawn from: frame k itself when resident, else (a
// streamed sequence whose frame k is still on its way) the nearest resident frame.
struct FrameView {
    const gl::Texture* texture = nullptr;
    std::size_t frame = 0;      // the frame the texture holds
    std::size_t requested = 0;  // the frame asked for
    bool substituted() const { return frame != requested; }
};

class GpuScene {
public:
    // `budgetBytes` of GPU memory for frames (0 = defaultBudget()). Sequences that do not fit
    // stream through a FrameRing; what is reported (gpuBytes) is what is resident.
    explicit GpuScene(std::size_t budgetBytes = 0);
    // 90 % of the memory GL_NVX_gpu_memory_info or GL_ATI_meminfo report free now; without
    // either (Mesa), half of physical RAM, where a software renderer keeps its textures.
    static std::size_t defaultBudget();
    // What GL_NVX_gpu_memory_info or GL_ATI_meminfo report free now, in bytes; 0 when neither.
    static std::size_t reportedFreeBytes();
    std::size_t budget() const { return budget_; }
    // Uploads what the scene holds that is not resident yet, drops what it no longer holds and
    // refreshes the transfer functions (cheap: 256 texels per volume).
    void sync(const fusion::Scene& scene, const UploadProgress& progress = {});

    const ResidentSequence& volume(const fusion::VolumeLayer& layer) const;
    FrameView volumeFrame(const fusion::VolumeLayer& layer, std::size_t frame) const;
    bool streamed(const fusion::VolumeLayer& layer) const;
    // Whether all of `sequence` would be resident under what is left of the budget (else it
    // streams from host frames, which must then all stay on the host).
    bool fitsResident(const fusion::VolumeSequence& sequence) const;
    // Whether every frame of every volume layer is uploaded (a sequence still arriving is not).
    bool volumesComplete(const fusion::Scene& scene) const;
    // Called with (sequence, frame) for each volume frame as it is uploaded: the moment its host
    // copy is no longer needed by the GPU scene.
    using FrameUploaded = std::function<void(const fusion::VolumeSequence& sequence, std::size_t frame)>;
    void onFrameUploaded(FrameUploaded callback) { frameUploaded_ = std::move(callback); }
    // Streamed sequences: start uploading what playback at `frame` needs next, in `direction`
    // (+1 forward, -1 backward); never waits. finishStreaming() waits for started uploads.
    void prefetch(const fusion::Scene& scene, const fusion::SceneFrame& frame, int direction = 1);
    void finishStreaming();
    const ResidentSequence& plane(const fusion::PlaneLayer& layer) const;
    // The texture plane frame k is drawn from: a live plane's (setLivePlanes), else resident.
    const gl::Texture& planeFrame(const fusion::PlaneLayer& layer, std::size_t frame) const;
    // Live planes (a viewer's igtl:// modalities): the texture each shows now, from its
    // LiveTextureRing, keyed by the layer's current images (a one-frame sequence, the newest
    // frame's host copy). sync() uploads nothing for them: their frames arrive through the ring.
    struct LivePlane {
        const fusion::VolumeSequence* images = nullptr;
        const gl::Texture* texture = nullptr;
    };
    void setLivePlanes(std::vector<LivePlane> planes) { live_ = std::move(planes); }
    const gl::Texture& transferFunctions() const { return transfer_; }
    // Brick occupancy of volume layer `index` (every frame, stacked along z) under its current
    // transfer function; empty when the layer cannot skip (its stack exceeds the 3D texture size).
    const gl::Texture& occupancy(std::size_t index) const { return occupancy_.at(index).texture; }
    ivec3 bricks(std::size_t index) const { return occupancy_.at(index).bricks; }
    ivec3 brickVoxels(std::size_t index) const { return occupancy_.at(index).brickVoxels; }
    // Texture-coordinate box around the occupied bricks of one frame of layer `index`, a little
    // widened (lossless to clip rays to); lo > hi where none is occupied.
    std::pair<glm::vec3, glm::vec3> occupiedBox(std::size_t index, std::size_t frame) const {
        return occupancy_.at(index).boxes.at(frame);
    }
    // The CPU work sync() has done since creation: march tables made (fusion::MarchTables) and
    // brick classifications run (a layer's whole stack, or one arrived frame). A frame at rest
    // (nothing in the scene changed) adds to neither.
    struct PreparedCounts {
        std::uint64_t marchTables = 0, brickClassifications = 0;
    };
    PreparedCounts preparedCounts() const { return {marchTables_.evaluations(), brickClassifications_}; }

    // Bytes of texture memory held: frames plus transfer functions.
    std::size_t gpuBytes() const;
    // Frames uploaded since creation (a test checks that playback of resident frames uploads
    // nothing), streamed frames included: those a ring uploads as playback asks for them.
    std::size_t uploadCount() const;

    // Overwrites the texture of one resident frame from host memory: what a renderer without
    // resident phases does every frame. Only the benchmark's `reupload` mode calls it.
    void overwriteVolumeFrame(const fusion::VolumeLayer& layer, std::size_t frame, const void* data);

private:
    // Keyed by address; each entry holds the sequence it was made from, so that no other
    // sequence can be allocated at that address while the entry exists.
    struct Resident {
        std::shared_ptr<const fusion::VolumeSequence> source;
        ResidentSequence textures;
        fusion::BrickGrid bricks;  // volumes only: per-frame min/max, built once at upload
        std::unique_ptr<FrameRing> ring;  // volumes over the budget: streamed, `textures` empty
        bool complete = true;             // false while frames are still arriving
    };
    void uploadArrivedFrames(Resident& r);
    void boundArrivedFrames(Resident& r);  // a streamed sequence still arriving
    FrameUploaded frameUploaded_;
    Resident makeResidentVolume(const std::shared_ptr<const fusion::VolumeSequence>& sequence, std::size_t& budgetLeft);
    std::size_t budget_ = 0;
    // What a layer's occupancy texture was built from: rebuilt only when that changes.
    struct LayerOccupancy {
        std::shared_ptr<const fusion::VolumeSequence> sequence;  // held: its address cannot be reused
        glm::dvec2 tfFromTexel{0.0};
        std::uint64_t tableGeneration = 0;  // of the march table classified with (MarchTables)
        std::vector<glm::vec4> table;
        ivec3 bricks{0}, brickVoxels{1};
        std::vector<std::pair<glm::vec3, glm::vec3>> boxes;  // per frame: occupiedBox
        std::vector<bool> frameBounded;  // of a sequence still arriving: each frame's part is
                                         // filled in as its bounds come
        gl::Texture texture;
    };
    void syncOccupancy(const fusion::Scene& scene);
    void addArrivedOccupancy(LayerOccupancy& o, const fusion::BrickGrid& grid);
    std::vector<LayerOccupancy> occupancy_;
    std::map<const fusion::VolumeSequence*, Resident> volumes_;
    // By fusion::PlaneTexelKey; a handful (at most PC_MAX_PLANES distinct keys), found by ==.
    std::vector<std::pair<fusion::PlaneTexelKey, Resident>> planes_;
    const Resident* findPlane(const fusion::PlaneTexelKey& key) const;
    fusion::MarchTables marchTables_;
    std::uint64_t brickClassifications_ = 0;
    gl::Texture transfer_;
    std::vector<glm::vec4> transferRows_;  // what transfer_ holds
    std::size_t uploads_ = 0;
    std::vector<LivePlane> live_;
    const gl::Texture* livePlane(const fusion::VolumeSequence* images) const;
};

}  // namespace phasecast::render
