// The colour maps' one table (fusion/ColourMap.h): names and spellings, and the ramps giving
// the very bits of the formulas the pictures were made with (hot: 3g, 3g-1, 3g-2 clamped;
// cool: g, 1-g, 1; gray: g), so that moving the maps into data changed no picture.
#include "fusion/ColourMap.h"

#include <gtest/gtest.h>

using namespace phasecast;
using namespace phasecast::fusion;

TEST(ColourMap, NamesAndSpellings) {
    EXPECT_STREQ(colourMapName(ColorMap::Gray), "gray");
    EXPECT_STREQ(colourMapLabel(ColorMap::Gray), "grey");  // the legend's word, as before
    EXPECT_STREQ(colourMapName(ColorMap::Hot), "hot");
    EXPECT_STREQ(colourMapName(ColorMap::Cool), "cool");
    EXPECT_EQ(parseColourMap("gray"), ColorMap::Gray);
    EXPECT_EQ(parseColourMap("grey"), ColorMap::Gray);
    EXPECT_EQ(parseColourMap("hot"), ColorMap::Hot);
    EXPECT_EQ(parseColourMap("cool"), ColorMap::Cool);
    EXPECT_FALSE(parseColourMap("Gray"));
    EXPECT_FALSE(parseColourMap(""));
    EXPECT_EQ(colourMapSpellings(), (std::vector<std::string>{"gray", "hot", "cool", "grey"}));
    for (std::size_t i = 0; i < std::size(ColourMaps); ++i) EXPECT_EQ(std::size_t(ColourMaps[i].map), i) << "the enum indexes the table";
}

TEST(ColourMap, RampsAreTheFormulasBitForBit) {
    for (int k = 0; k <= 4096; ++k) {
        const double g = k / 4096.0;
        const dvec3 hot = glm::clamp(dvec3(3.0 * g, 3.0 * g - 1.0, 3.0 * g - 2.0), 0.0, 1.0);
        const dvec3 cool(g, 1.0 - g, 1.0);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(colourMapRgb(ColorMap::Hot, g)[c], hot[c]) << g;
            EXPECT_EQ(colourMapRgb(ColorMap::Cool, g)[c], cool[c]) << g;
            EXPECT_EQ(colourMapRgb(ColorMap::Gray, g)[c], g) << g;
        }
    }
    // Known colours: hot runs black, red, yellow, white; cool cyan to magenta.
    EXPECT_EQ(colourMapRgb(ColorMap::Hot, 0.5), dvec3(1.0, 0.5, 0.0));
    EXPECT_EQ(colourMapRgb(ColorMap::Cool, 0.0), dvec3(0.0, 1.0, 1.0));
    EXPECT_EQ(colourMapRgb(ColorMap::Cool, 1.0), dvec3(1.0, 0.0, 1.0));
    EXPECT_EQ(colourMapped(ColorMap::Gray, 1.5), dvec3(1.0)) << "colourMapped clamps g";
}
