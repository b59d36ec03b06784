// The live modality's ring of frame textures (render/LiveTextureRing.h), headless: the newest
// completed upload is what is drawn, an upload never lands in the texture being drawn, and with
// every other slot in use a frame is dropped and counted instead of waiting.
#include "render/LiveTextureRing.h"
#include "support/GlFixture.h"

#include <epoxy/gl.h>

#include <cstdint>
#include <vector>

namespace phasecast {
namespace {

class LiveTextureRingTest : public test::GlTest {};

std::vector<std::uint8_t> frame(std::uint8_t base) {
    std::vector<std::uint8_t> px(5 * 3);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint8_t(base + i);
    return px;
}

std::vector<std::uint8_t> contents(const render::gl::Texture& t) {
    std::vector<std::uint8_t> px(5 * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.id(), 0, GL_RED, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
    return px;
}

TEST_F(LiveTextureRingTest, TheNewestUploadIsShownAndTheShownTextureIsNeverOverwritten) {
    render::LiveTextureRing ring({5, 3, 1}, fusion::ScalarType::UInt8, 3);
    EXPECT_FALSE(ring.newest());
    ASSERT_TRUE(ring.upload(frame(10).data(), 1));
    glFinish();
    auto shown = ring.newest();
    ASSERT_TRUE(shown);
    EXPECT_EQ(shown->tag, 1u);
    EXPECT_EQ(contents(*shown->texture), frame(10));
    // Four more frames while tag 1 is shown: they cycle through the two other slots.
    for (std::uint8_t k = 2; k <= 5; ++k) {
        ASSERT_TRUE(ring.upload(frame(std::uint8_t(10 * k)).data(), k));
        glFinish();
    }
    EXPECT_EQ(contents(*shown->texture), frame(10)) << "the shown texture was overwritten";
    shown = ring.newest();
    ASSERT_TRUE(shown);
    EXPECT_EQ(shown->tag, 5u);
    EXPECT_EQ(contents(*shown->texture), frame(50));
    EXPECT_EQ(ring.dropped(), 0u);
}

TEST_F(LiveTextureRingTest, AVolumeOfUint16GoesUpWhole) {
    render::LiveTextureRing ring({4, 3, 2}, fusion::ScalarType::UInt16, 2);
    std::vector<std::uint16_t> px(24);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint16_t(1000 * i + 7);
    ASSERT_TRUE(ring.upload(px.data(), 9));
    glFinish();
    const auto shown = ring.newest();
    ASSERT_TRUE(shown);
    std::vector<std::uint16_t> back(24);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(shown->texture->id(), 0, GL_RED, GL_UNSIGNED_SHORT, GLsizei(back.size() * 2), back.data());
    EXPECT_EQ(back, px);
}

}  // namespace
}  // namespace phasecast
