// The context's failure messages, without a context: an EGL error is printed as the
// specification writes it, in hexadecimal after "0x" (it once printed the decimal number there).
#include "render/GlContext.h"

#include <gtest/gtest.h>

using phasecast::render::eglErrorText;

TEST(GlContext, EglErrorIsHexadecimalWithItsName) {
    EXPECT_EQ(eglErrorText(0x3003), "0x3003 (EGL_BAD_ALLOC)");  // 12291 in decimal
    EXPECT_EQ(eglErrorText(0x3000), "0x3000 (EGL_SUCCESS)");
    EXPECT_EQ(eglErrorText(0x3009), "0x3009 (EGL_BAD_MATCH)");
    EXPECT_EQ(eglErrorText(0x300C), "0x300C (EGL_BAD_PARAMETER)");
    EXPECT_EQ(eglErrorText(0x300E), "0x300E (EGL_CONTEXT_LOST)");
}

TEST(GlContext, UnknownEglErrorIsTheNumberInHexadecimal) {
    EXPECT_EQ(eglErrorText(0x300F), "0x300F");
    EXPECT_EQ(eglErrorText(0x2FFF), "0x2FFF");
    EXPECT_EQ(eglErrorText(0), "0x0");
}
