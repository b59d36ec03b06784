#include "render/RegistrationMetricPass.h"

#include <epoxy/gl.h>

#include <array>
#include <stdexcept>
#include <string>

namespace phasecast::render {

namespace {

constexpr int Group = 256;      // the shader's GROUP
constexpr int MaxChannels = 12;  // the shader's MAX_CHANNELS

gl::Program stage(const char* name) { return gl::Program::buildCompute("registration_mind.comp", {std::string("STAGE ") + name}); }

// A buffer of at least `bytes` (GL refuses empty storage).
gl::Buffer bufferOf(std::size_t bytes) { return gl::Buffer::create(std::max<std::size_t>(bytes, 16)); }

// `buffer` with room for `bytes`: kept when it has it, so that frame after frame of one size
// (live tracking) allocates nothing.
void ensureRoom(gl::Buffer& buffer, std::size_t bytes) {
    if (!buffer || buffer.bytes() < bytes) buffer = bufferOf(bytes);
}

// The descriptor's channels as mindSscDescriptors builds them: the pairs of non-opposite
// offsets of the six-neighbourhood (four on a plane) at distance 1.
std::vector<std::pair<ivec3, ivec3>> channelOffsets(bool plane) {
    std::vector<ivec3> six{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    if (!plane) six.insert(six.end(), {ivec3(0, 0, 1), ivec3(0, 0, -1)});
    std::vector<std::pair<ivec3, ivec3>> pairs;
    for (int i = 0; i < int(six.size()); ++i)
        for (int j = i + 1; j < int(six.size()); ++j)
            if (i / 2 != j / 2) pairs.emplace_back(six[i], six[j]);
    return pairs;
}

}  // namespace

RegistrationMetricPass::RegistrationMetricPass()
    : resample_(stage("RESAMPLE")), distance_(stage("DISTANCE")), compare_(stage("COMPARE")), reduce_(stage("REDUCE")),
      result_(bufferOf(2 * 4 * sizeof(double))) {}

const gl::Texture& RegistrationMetricPass::mrTexture(const fusion::FixedVolume& fixed, double sigmaMm) {
    const auto key = std::make_tuple(&fixed.volume(), fixed.frame(), sigmaMm);
    auto it = mrLevels_.find(key);
    if (it != mrLevels_.end()) return it->second;
    if (mrLevels_.size() >= 4) mrLevels_.clear();  // a few levels of one key resident, not every key's
    const ivec3 d = fixed.volume().geometry.dims;
    const std::vector<float> values = fixed.smoothedValues(sigmaMm);
    gl::Texture t = gl::Texture::create3D(GL_R32F, d.x, d.y, d.z);
    t.upload3D(GL_RED, GL_FLOAT, values.data());
    t.setLinearClamp();
    return mrLevels_.emplace(key, std::move(t)).first->second;
}

void RegistrationMetricPass::setLevel(const fusion::FixedVolume& fixed, const fusion::MovingGrid& grid,
                                      const std::vector<float>& usDescriptors, int channels) {
    const std::size_t n = grid.mask.size();
    const bool plane = grid.dims.z == 1;
    const auto offsets = channelOffsets(plane);
    if (n != std::size_t(grid.dims.x) * grid.dims.y * grid.dims.z || n == 0 || n > (std::size_t(1) << 27))
        throw std::invalid_argument("registration metric pass: a grid of 1 to 2^27 samples expected");
    if (channels != int(offsets.size()) || usDescriptors.size() != n * std::size_t(channels))
        throw std::invalid_argument("registration metric pass: the ultrasound's descriptors do not match the grid");
    mr_ = &mrTexture(fixed, grid.smoothingMm);
    const ivec3 mrDims = fixed.volume().geometry.dims;
    textureFromWorld_ = glm::scale(dmat4(1.0), 1.0 / dvec3(mrDims)) * glm::translate(dmat4(1.0), dvec3(0.5)) *
                        glm::inverse(fixed.volume().geometry.worldFromIndex());
    modalityFromGrid_ = grid.modalityFromGrid;
    dims_ = grid.dims;
    channels_ = channels;
    groups_ = int((n + Group - 1) / Group);
    std::vector<std::uint32_t> mask(grid.mask.begin(), grid.mask.end());
    ensureRoom(mask_, n * 4);
    mask_.write(mask.data(), n * 4);
    ensureRoom(us_, usDescriptors.size() * sizeof(float));
    us_.write(usDescriptors.data(), usDescriptors.size() * sizeof(float));
    ensureRoom(image_, n * sizeof(float));
    ensureRoom(valid_, n * 4);
    ensureRoom(distances_, n * std::size_t(channels) * sizeof(float));
    ensureRoom(partials_, std::size_t(groups_) * 4 * sizeof(float));
    const ivec3 box(1, 1, plane ? 0 : 1), reach(2, 2, plane ? 0 : 2);  // MindOptions' defaults: distance 1, patch 1
    for (const gl::Program* p : {&resample_, &distance_, &compare_}) {
        glProgramUniform3i(p->id(), p->location("uDims"), dims_.x, dims_.y, dims_.z);
        p->set("uChannels", channels_);
        glProgramUniform3i(p->id(), p->location("uBoxRadius"), box.x, box.y, box.z);
        glProgramUniform3i(p->id(), p->location("uReach"), reach.x, reach.y, reach.z);
        for (int k = 0; k < channels_ && k < MaxChannels; ++k) {
            const auto [a, b] = offsets[std::size_t(k)];
            const std::string i = "[" + std::to_string(k) + "]";
            glProgramUniform3i(p->id(), p->location("uOffsetA" + i), a.x, a.y, a.z);
            glProgramUniform3i(p->id(), p->location("uOffsetB" + i), b.x, b.y, b.z);
        }
    }
    reduce_.set("uPartialCount", groups_);
}

void RegistrationMetricPass::dispatch(const gl::Program& p) const {
    p.use();
    glDispatchCompute(GLuint(groups_), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void RegistrationMetricPass::reduceInto(int slot) const {
    reduce_.set("uSlot", slot);
    reduce_.use();
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

double RegistrationMetricPass::similarity(const dmat4& referenceFromModality, double* overlap) {
    if (!mr_) throw std::logic_error("registration metric pass: no level set");
    resample_.set("uTextureFromGrid", glm::mat4(textureFromWorld_ * referenceFromModality * modalityFromGrid_));
    mask_.bindStorage(0);
    image_.bindStorage(1);
    valid_.bindStorage(2);
    distances_.bindStorage(3);
    us_.bindStorage(4);
    partials_.bindStorage(5);
    result_.bindStorage(6);
    mr_->bind(0);
    dispatch(resample_);
    dispatch(distance_);
    reduceInto(0);
    dispatch(compare_);
    reduceInto(1);
    std::array<double, 4> sums{};
    result_.read(sums.data(), sizeof(sums), 4 * sizeof(double));
    // sums: absolute differences, counted, masked, masked inside the MR.
    *overlap = sums[2] > 0.0 ? sums[3] / sums[2] : 0.0;
    return sums[1] > 0.0 ? 1.0 - sums[0] / sums[1] : 0.0;
}

}  // namespace phasecast::render
