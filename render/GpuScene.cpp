#include "render/GpuScene.h"

#include "fusion/PlaneTexels.h"
#include "fusion/VolumeTexels.h"
#include "render/Bindings.h"
#include "render/GlContext.h"
#include "render/SceneLimits.h"
#include "render/VolumeFormat.h"

#include <algorithm>
#include <set>

#include <unistd.h>
#include <stdexcept>

namespace phasecast::render {

using namespace fusion;

ResidentSequence ResidentSequence::emptyVolume(const VolumeSequence& s) {
    ResidentSequence r;
    r.frames_.resize(s.frameCount());
    return r;
}

std::vector<std::size_t> ResidentSequence::uploadArrived(const VolumeSequence& s) {
    const VolumeTextureFormat f = volumeTextureFormat(s.scalarType);
    const ivec3 d = s.geometry.dims;
    std::vector<std::size_t> uploaded;
    for (std::size_t k = 0; k < frames_.size(); ++k) {
        if (frames_[k] || !s.frames[k]) continue;
        gl::Texture t = gl::Texture::create3D(f.internal, d.x, d.y, d.z);
        t.upload3D(f.format, f.type, s.frames[k]->data());
        t.setLinearClamp();
        frames_[k] = std::move(t);
        uploaded.push_back(k);
    }
    return uploaded;
}

bool ResidentSequence::complete() const {
    return std::all_of(frames_.begin(), frames_.end(), [](const gl::Texture& t) { return bool(t); });
}

ResidentSequence ResidentSequence::plane(const PlaneLayer& layer) {
    const VolumeSequence& images = *layer.images;
    ResidentSequence r;
    for (std::size_t k = 0; k < images.frameCount(); ++k) {
        const PlaneTexels texels = planeTexels(images, k, layer.sector, layer.fan);
        // Gray frames at 16 bits with the sector mask beside (RG16), colour frames RGBA8.
        gl::Texture t = gl::Texture::create2D(texels.colour ? GL_RGBA8 : GL_RG16, texels.width, texels.height);
        if (texels.colour) t.upload2D(GL_RGBA, GL_UNSIGNED_BYTE, texels.rgba.data());
        else t.upload2D(GL_RG, GL_UNSIGNED_SHORT, texels.valueMask.data());
        t.setLinearClamp();
        r.frames_.push_back(std::move(t));
    }
    return r;
}

std::size_t ResidentSequence::bytes() const {
    std::size_t b = 0;
    for (const auto& t : frames_) b += t.bytes();
    return b;
}

std::size_t GpuScene::reportedFreeBytes() {
    constexpr GLenum AvailableNvx = 0x9049;  // GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, KiB
    constexpr GLenum FreeTextureAti = 0x87FC; // GL_TEXTURE_FREE_MEMORY_ATI, KiB (4 values)
    GLint kib[4] = {0, 0, 0, 0};
    if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) glGetIntegerv(AvailableNvx, kib);
    else if (epoxy_has_gl_extension("GL_ATI_meminfo")) glGetIntegerv(FreeTextureAti, kib);
    return kib[0] > 0 ? std::size_t(kib[0]) * 1024u : 0;
}

std::size_t GpuScene::defaultBudget() {
    if (const std::size_t free = reportedFreeBytes()) return std::size_t(double(free) * 0.9);
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && pageSize > 0 ? std::size_t(pages) * std::size_t(pageSize) / 2 : std::size_t(4) << 30;
}

GpuScene::GpuScene(std::size_t budgetBytes) : budget_(budgetBytes ? budgetBytes : defaultBudget()) {
    transfer_ = gl::Texture::create2D(GL_RGBA16F, PC_TF_SIZE, PC_MAX_VOLUMES);
    transfer_.setLinearClamp();
}

void GpuScene::sync(const Scene& scene, const UploadProgress& progress) {
    checkLayerCounts(scene.volumes.size(), scene.planes.size());
    std::vector<PlaneTexelKey> planeKeys;
    planeKeys.reserve(scene.planes.size());
    for (const auto& p : scene.planes) planeKeys.push_back(planeTexelKey(p));
    std::size_t total = 0, done = 0;
    for (const auto& v : scene.volumes)
        if (v.sequence && !volumes_.count(v.sequence.get())) total += v.sequence->frameCount();
    for (std::size_t i = 0; i < scene.planes.size(); ++i)
        if (scene.planes[i].images && !livePlane(scene.planes[i].images.get()) && !findPlane(planeKeys[i]))
            total += scene.planes[i].images->frameCount();

    for (auto& [key, r] : volumes_)
        if (!r.complete) uploadArrivedFrames(r);
    std::size_t budgetLeft = budget_ > gpuBytes() ? budget_ - gpuBytes() : 0;
    std::set<const VolumeSequence*> keepVolumes;
    std::vector<PlaneTexelKey> keepPlanes;
    for (const auto& v : scene.volumes) {
        if (!v.sequence) continue;
        keepVolumes.insert(v.sequence.get());
        if (volumes_.count(v.sequence.get())) continue;
        volumes_.emplace(v.sequence.get(), makeResidentVolume(v.sequence, budgetLeft));
        done += v.sequence->frameCount();
        if (progress) progress(done, total);
    }
    for (std::size_t i = 0; i < scene.planes.size(); ++i) {
        const PlaneLayer& p = scene.planes[i];
        if (!p.images || livePlane(p.images.get())) continue;
        keepPlanes.push_back(planeKeys[i]);
        if (findPlane(planeKeys[i])) continue;
        planes_.emplace_back(planeKeys[i], Resident{p.images, ResidentSequence::plane(p), {}, nullptr, true});
        uploads_ += p.images->frameCount();
        done += p.images->frameCount();
        if (progress) progress(done, total);
    }
    std::erase_if(volumes_, [&](const auto& e) {
        const bool gone = !keepVolumes.count(e.first);
        if (gone && e.second.ring) uploads_ += e.second.ring->uploads();  // the count outlives the ring
        return gone;
    });
    std::erase_if(planes_, [&](const auto& e) { return std::find(keepPlanes.begin(), keepPlanes.end(), e.first) == keepPlanes.end(); });

    // Only when a transfer function, a layer opacity or the step changed (the march tables are
    // made anew): playback itself evaluates and uploads nothing.
    if (marchTables_.update(scene) || transferRows_.empty()) {
        std::vector<glm::vec4> rows(std::size_t(PC_TF_SIZE) * PC_MAX_VOLUMES, glm::vec4(0.0f));
        for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
            const std::vector<glm::vec4>& table = marchTables_.table(i);
            std::copy(table.begin(), table.end(), rows.begin() + std::ptrdiff_t(i * PC_TF_SIZE));
        }
        if (rows != transferRows_) {
            transfer_.upload2D(GL_RGBA, GL_FLOAT, rows.data());
            transferRows_ = std::move(rows);
        }
    }
    syncOccupancy(scene);
}

const GpuScene::Resident* GpuScene::findPlane(const PlaneTexelKey& key) const {
    for (const auto& [k, r] : planes_)
        if (k == key) return &r;
    return nullptr;
}

namespace {
// The texture-coordinate box of a frame's occupied bricks (lo > hi where none is), widened by a
// thousandth of a voxel so that rounding in the ray's box test never drops a sample at its face.
std::pair<glm::vec3, glm::vec3> textureBoxOf(const BrickGrid& grid, const BrickGrid::BrickBox& box, const VolumeSequence& s) {
    if (box.empty()) return {glm::vec3(1.0f), glm::vec3(0.0f)};
    const glm::vec3 margin = 1e-3f / glm::vec3(s.geometry.dims);
    const auto [lo, hi] = grid.textureBox(box);
    return {glm::vec3(lo) - margin, glm::vec3(hi) + margin};
}
}  // namespace

void GpuScene::syncOccupancy(const Scene& scene) {
    occupancy_.resize(scene.volumes.size());
    GLint maxSide = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSide);
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        const VolumeLayer& layer = scene.volumes[i];
        LayerOccupancy& o = occupancy_[i];
        if (!layer.sequence) {
            o = LayerOccupancy{};
            continue;
        }
        const dvec2 tf = transferFromTexel(layer);
        const std::uint64_t generation = marchTables_.generation(i);
        const BrickGrid& grid = volumes_.at(layer.sequence.get()).bricks;
        if (o.sequence == layer.sequence && o.tfFromTexel == tf && o.tableGeneration == generation) {
            // A sequence still arriving: only the frames whose bounds came since are classified
            // and uploaded (frames without bounds stay all occupied, BrickGrid::frameOccupancy).
            addArrivedOccupancy(o, grid);
            continue;
        }
        o.frameBounded.assign(grid.frameCount(), false);
        for (std::size_t f = 0; f < grid.frameCount(); ++f) o.frameBounded[f] = grid.hasFrame(f);
        const ivec3 b = grid.bricks();
        const int depth = b.z * int(grid.frameCount());
        o.sequence = layer.sequence;
        o.tfFromTexel = tf;
        o.bricks = b;
        o.brickVoxels = grid.brickVoxels();
        o.texture = gl::Texture{};
        o.boxes.clear();
        o.table = marchTables_.table(i);
        o.tableGeneration = generation;
        if (depth <= maxSide && b.x <= maxSide && b.y <= maxSide) {
            const std::vector<std::uint8_t> occupied = grid.occupancy(tf, o.table);
            ++brickClassifications_;
            o.texture = gl::Texture::create3D(GL_R8, b.x, b.y, depth);
            o.texture.upload3D(GL_RED, GL_UNSIGNED_BYTE, occupied.data());
            o.texture.setNearestClamp();
            for (const BrickGrid::BrickBox& box : grid.occupiedBoxes(occupied)) o.boxes.push_back(textureBoxOf(grid, box, *o.sequence));
        }
    }
}

void GpuScene::addArrivedOccupancy(LayerOccupancy& o, const BrickGrid& grid) {
    for (std::size_t f = 0; f < grid.frameCount(); ++f) {
        if (o.frameBounded[f] || !grid.hasFrame(f)) continue;
        o.frameBounded[f] = true;
        if (!o.texture) continue;  // the layer cannot skip
        const std::vector<std::uint8_t> occupied = grid.frameOccupancy(o.tfFromTexel, o.table, f);
        ++brickClassifications_;
        o.texture.upload3DSlices(int(f) * o.bricks.z, o.bricks.z, GL_RED, GL_UNSIGNED_BYTE, occupied.data());
        o.boxes.at(f) = textureBoxOf(grid, grid.occupiedBox(occupied.data()), *o.sequence);
    }
}

void GpuScene::boundArrivedFrames(Resident& r) {
    bool all = true;
    for (std::size_t k = 0; k < r.source->frameCount(); ++k) {
        if (!r.source->frames[k]) {
            all = false;
            continue;
        }
        if (!r.bricks.hasFrame(k)) r.bricks.addFrame(*r.source, k);
    }
    r.complete = all;
}

void GpuScene::uploadArrivedFrames(Resident& r) {
    if (r.ring) {  // streamed: the ring uploads frames as playback asks for them
        boundArrivedFrames(r);
        return;
    }
    for (std::size_t k : r.textures.uploadArrived(*r.source)) {
        if (!r.bricks.hasFrame(k)) r.bricks.addFrame(*r.source, k);  // now, while its host copy is surely there
        ++uploads_;
        if (frameUploaded_) frameUploaded_(*r.source, k);
    }
    r.complete = r.textures.complete();
}

std::size_t GpuScene::uploadCount() const {
    std::size_t n = uploads_;
    for (const auto& [key, r] : volumes_)
        if (r.ring) n += r.ring->uploads();
    return n;
}

bool GpuScene::fitsResident(const VolumeSequence& sequence) const {
    const std::size_t all = sequence.bytesPerFrame() * sequence.frameCount();
    return all <= (budget_ > gpuBytes() ? budget_ - gpuBytes() : 0) || sequence.frameCount() <= 2;
}

bool GpuScene::volumesComplete(const Scene& scene) const {
    for (const auto& v : scene.volumes) {
        if (!v.sequence) continue;
        const auto it = volumes_.find(v.sequence.get());
        if (it == volumes_.end() || !it->second.complete) return false;
    }
    return true;
}

GpuScene::Resident GpuScene::makeResidentVolume(const std::shared_ptr<const VolumeSequence>& sequence,
                                                std::size_t& budgetLeft) {
    const std::size_t frameBytes = sequence->bytesPerFrame(), all = frameBytes * sequence->frameCount();
    const bool arriving = std::any_of(sequence->frames.begin(), sequence->frames.end(), [](const FrameData& f) { return !f; });
    if (all <= budgetLeft || sequence->frameCount() <= 2) {
        if (sequence->components != 1) throw std::invalid_argument("volume layers need one scalar component per voxel");
        // Bounds of a whole sequence on worker threads now; of an arriving one frame by frame.
        Resident r{sequence, {}, arriving ? BrickGrid::shaped(*sequence) : BrickGrid::build(*sequence), nullptr, true};
        r.textures = ResidentSequence::emptyVolume(*sequence);
        uploadArrivedFrames(r);
        budgetLeft -= std::min(budgetLeft, all);
        return r;
    }
    // Over the budget: streamed from the host frames, which stay (nothing is told they may go).
    // A sequence still arriving streams the frames that are in; its bounds come frame by frame.
    Resident r{sequence, {}, arriving ? BrickGrid::shaped(*sequence) : BrickGrid::build(*sequence), nullptr, !arriving};
    // As many frame slots as fit (two at least), the first frames there are filled now so that
    // the first picture has its phase.
    const std::size_t slots = std::max<std::size_t>(2, budgetLeft / frameBytes);
    r.ring = std::make_unique<FrameRing>(sequence, slots);
    if (arriving) boundArrivedFrames(r);
    std::vector<std::size_t> first;
    for (std::size_t k = 0; k < sequence->frameCount() && first.size() < r.ring->slotCount(); ++k)
        if (sequence->frames[k]) first.push_back(k);
    r.ring->request(first);
    r.ring->finish();
    budgetLeft -= std::min(budgetLeft, r.ring->bytes());
    return r;
}

const ResidentSequence& GpuScene::volume(const VolumeLayer& layer) const { return volumes_.at(layer.sequence.get()).textures; }

bool GpuScene::streamed(const VolumeLayer& layer) const { return volumes_.at(layer.sequence.get()).ring != nullptr; }

FrameView GpuScene::volumeFrame(const VolumeLayer& layer, std::size_t k) const {
    const Resident& r = volumes_.at(layer.sequence.get());
    if (!r.ring && r.textures.resident(k)) return {&r.textures.frame(k), k, k};
    if (!r.ring) {  // still arriving: the nearest frame in the cycle that is in
        const long n = long(r.textures.frameCount());
        for (long d = 1; d <= n / 2; ++d)
            for (long j : {long(k) - d, long(k) + d}) {
                const std::size_t at = std::size_t(((j % n) + n) % n);
                if (r.textures.resident(at)) return {&r.textures.frame(at), at, k};
            }
        throw ContextError("no frame of an arriving sequence is uploaded yet");
    }
    const auto shown = r.ring->nearest(k);
    if (!shown) throw ContextError("no frame of a streamed sequence is resident");
    return {shown->texture, shown->frame, k};
}

void GpuScene::prefetch(const Scene& scene, const SceneFrame& frame, int direction) {
    for (const auto& v : frame.volumes) {
        const Resident& r = volumes_.at(scene.volumes[v.layer].sequence.get());
        if (!r.ring) continue;
        const long n = long(r.source->frameCount());
        std::vector<std::size_t> wanted{v.frames.a};
        if (v.frames.b != v.frames.a) wanted.push_back(v.frames.b);
        for (long j = 1; long(wanted.size()) < long(r.ring->slotCount()) && j < n; ++j)
            wanted.push_back(std::size_t(((long(v.frames.a) + direction * j) % n + n) % n));
        r.ring->request(wanted);
    }
}

void GpuScene::finishStreaming() {
    for (auto& [k, r] : volumes_)
        if (r.ring) r.ring->finish();
}
const ResidentSequence& GpuScene::plane(const PlaneLayer& layer) const {
    const Resident* r = findPlane(planeTexelKey(layer));
    if (!r) throw std::out_of_range("GpuScene::plane: the layer's texels are not resident (sync first)");
    return r->textures;
}

const gl::Texture* GpuScene::livePlane(const VolumeSequence* images) const {
    for (const LivePlane& l : live_)
        if (l.images == images && l.texture) return l.texture;
    return nullptr;
}

const gl::Texture& GpuScene::planeFrame(const PlaneLayer& layer, std::size_t frame) const {
    if (const gl::Texture* t = livePlane(layer.images.get())) return *t;
    return plane(layer).frame(frame);
}

void GpuScene::overwriteVolumeFrame(const VolumeLayer& layer, std::size_t frame, const void* data) {
    const VolumeTextureFormat f = volumeTextureFormat(layer.sequence->scalarType);
    // The texture object stays; only its storage contents are replaced.
    volumes_.at(layer.sequence.get()).textures.frame(frame).upload3D(f.format, f.type, data);
    ++uploads_;
}

std::size_t GpuScene::gpuBytes() const {
    std::size_t b = transfer_.bytes();
    for (const auto& o : occupancy_) b += o.texture.bytes();
    for (const auto& [k, v] : volumes_) b += v.textures.bytes() + (v.ring ? v.ring->bytes() : 0);
    for (const auto& [k, v] : planes_) b += v.textures.bytes();
    return b;
}

}  // namespace phasecast::render
