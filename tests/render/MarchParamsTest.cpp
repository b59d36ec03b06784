// The march's parameter block (shaders/march_params.glsl, read as C++ by render/MarchParams.h):
// every member sits where the driver's std140 layout puts it, the block is uploaded once per
// change and not per redraw, and a misspelt uniform or block name is an error that names it and
// the program instead of a silent no-op.
#include "support/GlFixture.h"
#include "support/PhantomScene.h"

#include "fusion/SceneFrame.h"
#include "render/Bindings.h"
#include "render/GpuScene.h"
#include "render/MarchParams.h"
#include "render/MarchVariant.h"
#include "render/RayCaster.h"
#include "render/ShaderPreprocessor.h"
#include "render/gl/Program.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

using namespace phasecast;
using render::MarchParams;
using render::march::MarchPlane;
using render::march::MarchVolume;

namespace {

class MarchParamsTest : public test::GlTest {};

render::gl::Program marchProgram() {
    render::MarchVariant v;
    v.volumes = 2;
    v.planes = 1;
    return render::gl::Program::buildCompute("raycast.comp", v.defines());
}

GLint driverOffset(const render::gl::Program& p, const std::string& member) {
    const GLuint index = glGetProgramResourceIndex(p.id(), GL_UNIFORM, member.c_str());
    if (index == GL_INVALID_INDEX) return -1;
    const GLenum prop = GL_OFFSET;
    GLint offset = -1;
    glGetProgramResourceiv(p.id(), GL_UNIFORM, index, 1, &prop, 1, nullptr, &offset);
    return offset;
}

std::size_t volume(std::size_t i, std::size_t member) { return offsetof(MarchParams, uVolumes) + i * sizeof(MarchVolume) + member; }
std::size_t plane(std::size_t j, std::size_t member) { return offsetof(MarchParams, uPlanes) + j * sizeof(MarchPlane) + member; }

}  // namespace

TEST_F(MarchParamsTest, EveryMemberSitsWhereTheDriverPutsIt) {
    const render::gl::Program p = marchProgram();
    EXPECT_NO_THROW(p.requireBlock("MarchParams", PC_UNIFORM_MARCH, sizeof(MarchParams)));
    const std::vector<std::pair<std::string, std::size_t>> members = {
        {"uEye", offsetof(MarchParams, uEye)},
        {"uStep", offsetof(MarchParams, uStep)},
        {"uTermination", offsetof(MarchParams, uTermination)},
        {"uJitterSeed", offsetof(MarchParams, uJitterSeed)},
        {"uMaxSteps", offsetof(MarchParams, uMaxSteps)},
        {"uBackground", offsetof(MarchParams, uBackground)},
        {"uLightDirection", offsetof(MarchParams, uLightDirection)},
        {"uViewport", offsetof(MarchParams, uViewport)},
        {"uViewportOrigin", offsetof(MarchParams, uViewportOrigin)},
        {"uCropLo", offsetof(MarchParams, uCropLo)},
        {"uCropHi", offsetof(MarchParams, uCropHi)},
        {"uClipPlanes[0]", offsetof(MarchParams, uClipPlanes)},
        {"uVolumes[0].textureFromWorld", volume(0, offsetof(MarchVolume, textureFromWorld))},
        {"uVolumes[1].gradientFromDifferences", volume(1, offsetof(MarchVolume, gradientFromDifferences))},
        {"uVolumes[1].shading", volume(1, offsetof(MarchVolume, shading))},
        {"uVolumes[1].gradientDelta", volume(1, offsetof(MarchVolume, gradientDelta))},
        {"uVolumes[1].transferRow", volume(1, offsetof(MarchVolume, transferRow))},
        {"uVolumes[1].brickScale", volume(1, offsetof(MarchVolume, brickScale))},
        {"uVolumes[1].blend", volume(1, offsetof(MarchVolume, blend))},
        {"uVolumes[1].brickOffset", volume(1, offsetof(MarchVolume, brickOffset))},
        {"uVolumes[1].unitStepsPerStep", volume(1, offsetof(MarchVolume, unitStepsPerStep))},
        {"uVolumes[1].occupiedLo", volume(1, offsetof(MarchVolume, occupiedLo))},
        {"uVolumes[1].occupiedHi", volume(1, offsetof(MarchVolume, occupiedHi))},
        {"uVolumes[1].bricks", volume(1, offsetof(MarchVolume, bricks))},
        {"uVolumes[1].tfFromTexel", volume(1, offsetof(MarchVolume, tfFromTexel))},
        {"uVolumes[3].occupancyZ", volume(3, offsetof(MarchVolume, occupancyZ))},
        {"uPlanes[0].planeFromWorld", plane(0, offsetof(MarchPlane, planeFromWorld))},
        {"uPlanes[1].window", plane(1, offsetof(MarchPlane, window))},
        {"uPlanes[1].opacity", plane(1, offsetof(MarchPlane, opacity))},
        {"uPlanes[1].blend", plane(1, offsetof(MarchPlane, blend))},
        {"uPlanes[7].colourMap", plane(7, offsetof(MarchPlane, colourMap))},
        {"uLayerClips[1].plane", offsetof(MarchParams, uLayerClips) + sizeof(render::march::MarchLayerClip)},
        {"uLayerClips[1].owner", offsetof(MarchParams, uLayerClips) + sizeof(render::march::MarchLayerClip) + 16},
        {"uLayerCrops[2].lo", offsetof(MarchParams, uLayerCrops) + 2 * sizeof(render::march::MarchCrop)},
        {"uLayerCrops[2].hi", offsetof(MarchParams, uLayerCrops) + 2 * sizeof(render::march::MarchCrop) + 16},
    };
    for (const auto& [name, offset] : members) EXPECT_EQ(driverOffset(p, name), GLint(offset)) << name;
}

TEST_F(MarchParamsTest, AMisspeltNameIsReportedWithTheProgram) {
    const render::gl::Program p = marchProgram();
    EXPECT_GE(p.location("uVolumeA[1]"), 0) << "a sampler the variant reads";
    EXPECT_EQ(p.location("uVolumeB[0]"), -1) << "declared, but not in a variant without temporal blending";
    try {
        p.location("uVolumA[0]");
        ADD_FAILURE() << "a misspelt sampler is accepted";
    } catch (const render::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("\"uVolumA[0]\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("raycast.comp"), std::string::npos) << e.what();
    }
    const render::gl::Program fill = render::gl::Program::buildCompute("fill.comp", {});
    EXPECT_THROW(fill.set("uColor", glm::vec4(1.0f)), render::ShaderError);
    EXPECT_NO_THROW(fill.set("uColour", glm::vec4(1.0f)));

    try {
        p.requireBlock("MarchParameters", PC_UNIFORM_MARCH, sizeof(MarchParams));
        ADD_FAILURE() << "a misspelt block is accepted";
    } catch (const render::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("\"MarchParameters\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("raycast.comp"), std::string::npos) << e.what();
    }
    EXPECT_THROW(p.requireBlock("MarchParams", PC_UNIFORM_MARCH + 1, sizeof(MarchParams)), render::ShaderError);
    EXPECT_THROW(p.requireBlock("MarchParams", PC_UNIFORM_MARCH, sizeof(MarchParams) - 16), render::ShaderError);

    render::MarchVariant counting;
    counting.volumes = 1;
    counting.countSamples = true;
    const render::gl::Program c = render::gl::Program::buildCompute("raycast.comp", counting.defines());
    EXPECT_NO_THROW(c.requireBlock("Counters", PC_BUFFER_COUNTERS, 5 * sizeof(std::uint32_t), GL_SHADER_STORAGE_BLOCK));
    EXPECT_THROW(c.requireBlock("Counter", PC_BUFFER_COUNTERS, 5 * sizeof(std::uint32_t), GL_SHADER_STORAGE_BLOCK),
                 render::ShaderError);
    EXPECT_THROW(p.requireBlock("Counters", PC_BUFFER_COUNTERS, 5 * sizeof(std::uint32_t), GL_SHADER_STORAGE_BLOCK),
                 render::ShaderError)
        << "a variant that counts nothing has no counters";
}

TEST_F(MarchParamsTest, UploadedOncePerChangeNotPerRedraw) {
    const fusion::Scene scene = test::phantomScene(32, 2);
    render::GpuScene gpu;
    gpu.sync(scene);
    const fusion::SceneFrame frame = fusion::frameAt(scene, 0.0);
    render::RayCaster caster;
    const fusion::RgbaImage first = caster.render(scene, frame, gpu, {40, 32});
    EXPECT_EQ(caster.paramUploads(), 1u);
    const fusion::RgbaImage again = caster.render(scene, frame, gpu, {40, 32});
    caster.countMarch(scene, frame, gpu, {40, 32});
    EXPECT_EQ(caster.paramUploads(), 1u) << "a redraw, and a counted march of the same view, upload nothing";
    EXPECT_EQ(first.pixels, again.pixels);
    fusion::Scene turned = scene;
    turned.camera.zoom(1.3);
    const fusion::RgbaImage zoomed = caster.render(turned, frame, gpu, {40, 32});
    EXPECT_EQ(caster.paramUploads(), 2u);
    EXPECT_NE(zoomed.pixels, first.pixels) << "the new parameters reach the shader";
}
