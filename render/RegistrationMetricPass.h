// The MIND-SSC registration metric in compute passes (shaders/registration_mind.comp), for
// registerFrame's evaluations (fusion::MindEvaluator): per level, the MR smoothed to the level
// goes up once as an R32F 3D texture (kept per MR sequence, frame and smoothing: the sequences must outlive the pass)
// and the grid's mask and the ultrasound's descriptors as storage buffers; per pose, four
// dispatches (reslice, patch distances, reduction of their mean, comparison) and a final
// reduction leave four numbers to read back. Sampled as the reslice pass samples: hardware
// trilinear, clamp to edge, outside beyond the outer half voxel. Needs a current GL 4.5 context.
#pragma once

#include "fusion/registration/MindEvaluator.h"
#include "render/gl/Buffer.h"
#include "render/gl/Program.h"
#include "render/gl/Texture.h"

#include <map>
#include <tuple>
#include <vector>

namespace phasecast::render {

class RegistrationMetricPass : public fusion::MindEvaluator {
public:
    RegistrationMetricPass();
    void setLevel(const fusion::FixedVolume& fixed, const fusion::MovingGrid& grid, const std::vector<float>& usDescriptors,
                  int channels) override;
    double similarity(const dmat4& referenceFromModality, double* overlap) override;

private:
    void dispatch(const gl::Program& p) const;
    void reduceInto(int slot) const;
    const gl::Texture& mrTexture(const fusion::FixedVolume& fixed, double sigmaMm);

    gl::Program resample_, distance_, compare_, reduce_;
    std::map<std::tuple<const fusion::VolumeSequence*, std::size_t, double>, gl::Texture> mrLevels_;
    const gl::Texture* mr_ = nullptr;
    dmat4 textureFromWorld_{1.0}, modalityFromGrid_{1.0};
    ivec3 dims_{0};
    int channels_ = 0;
    int groups_ = 0;
    gl::Buffer mask_, image_, valid_, distances_, us_, partials_, result_;
};

}  // namespace phasecast::render
