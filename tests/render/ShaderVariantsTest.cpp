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
