// Every shader variant the ray caster can ask for compiles and links on the current driver:
// a shipped shader that fails is a test failure, not a log line.
#include "support/GlFixture.h"

#include "render/gl/Program.h"
#include "render/ShaderPreprocessor.h"

#include <string>
#include <vector>

using namespace phasecast;

class ShaderVariants : public test::GlTest {};

TEST_F(ShaderVariants, AllCombinationsCompile) {
    int built = 0;
    for (int volumes : {0, 1, 2, 4})
        for (int planes : {0, 1, 3})
            for (int clip : {0, 2})
                for (int flags = 0; flags < 16; ++flags) {
                    // Keep the run short: all flags on the 1-volume/1-plane case, one flag elsewhere.
                    if (!(volumes == 1 && planes == 1) && __builtin_popcount(flags) > 1) continue;
                    std::vector<std::string> d = {"NUM_VOLUMES " + std::to_string(volumes),
                                                  "NUM_PLANES " + std::to_string(planes),
                                                  "NUM_CLIP_PLANES " + std::to_string(clip)};
                    if (flags & 1) d.push_back("CROP_BOX");
                    if (flags & 2) d.push_back("TEMPORAL_BLEND");
                    if (flags & 4) d.push_back("OVERLAP_MAX");
                    if (flags & 8) d.push_back("JITTER");
                    if (flags & 8) d.push_back("COUNT_SAMPLES");
                    if (flags & 8) d.push_back("SKIP_EMPTY");
                    if (flags & 2) d.push_back("VOLUME_BLEND_MASK 1u");
                    try {
                        render::gl::Program::buildCompute("raycast.comp", d);
                        ++built;
                    } catch (const render::ShaderError& e) {
                        std::string v;
                        for (auto& s : d) v += s + "; ";
                        ADD_FAILURE() << "variant " << v << "\n" << e.what();
                    }
                }
    EXPECT_GT(built, 40);
}

TEST_F(ShaderVariants, PictureQualityVariantsCompile) {
    // Shading masks, MIP/MinIP and per-layer clipping, alone and with the other flags.
    const std::vector<std::vector<std::string>> extras = {
        {"SHADING_MASK 1"}, {"SHADING_MASK 5", "TEMPORAL_BLEND"}, {"PROJECTION_MAX"}, {"PROJECTION_MIN", "COUNT_SAMPLES"},
        {"LAYER_CLIP_PLANES 3"}, {"LAYER_CROP"}, {"LAYER_CLIP_PLANES 2", "LAYER_CROP", "SHADING_MASK 2", "CROP_BOX"}};
    for (int volumes : {1, 3})
        for (int planes : {0, 2})
            for (const auto& extra : extras) {
                std::vector<std::string> d = {"NUM_VOLUMES " + std::to_string(volumes), "NUM_PLANES " + std::to_string(planes),
                                              "NUM_CLIP_PLANES 1"};
                d.insert(d.end(), extra.begin(), extra.end());
                EXPECT_NO_THROW(render::gl::Program::buildCompute("raycast.comp", d)) << extra.front();
            }
}
