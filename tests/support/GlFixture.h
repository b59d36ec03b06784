// One headless OpenGL 4.5 context for a whole GL test binary (llvmpipe in CI, the GPU on a
// lent machine). Tests that need GL derive from GlTest; without a context they fail loudly.
#pragma once

#include "render/GlContext.h"

#include <gtest/gtest.h>

#include <memory>

namespace phasecast::test {

class GlTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!context()) {
            context() = render::HeadlessContext::create();
            render::requireGl45();
            std::printf("[ GL       ] %s via %s\n", render::glRendererString().c_str(), context()->description().c_str());
        }
    }
    static std::unique_ptr<render::HeadlessContext>& context() {
        static std::unique_ptr<render::HeadlessContext> c;
        return c;
    }
};

}  // namespace phasecast::test
