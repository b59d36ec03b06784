// The renderer's layer limits, checked in one place (render/SceneLimits.h), without GL: the
// numbers are bindings.glsl's, and the refusal says which limit and how many were found.
#include "render/SceneLimits.h"

#include "bindings.glsl"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace phasecast::render;

TEST(SceneLimits, TheLimitsAreTheShadersAndRefusalsSayWhy) {
    EXPECT_EQ(maxVolumeLayers(), std::size_t(PC_MAX_VOLUMES));
    EXPECT_EQ(maxPlaneLayers(), std::size_t(PC_MAX_PLANES));
    EXPECT_NO_THROW(checkLayerCounts(PC_MAX_VOLUMES, PC_MAX_PLANES));
    EXPECT_NO_THROW(checkLayerCounts(0, 0));
    try {
        checkLayerCounts(40, 0);
        ADD_FAILURE() << "40 volumes accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "at most 4 volume modalities, found 40");
    }
    try {
        checkLayerCounts(1, PC_MAX_PLANES + 1);
        ADD_FAILURE() << "too many planes accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "at most 8 plane modalities, found 9");
    }
}
