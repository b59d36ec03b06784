// MNI tag point files (.tag; io/scene/MniTagFile.h): the real RESECT case 3 file gives its 15
// pairs in LPS (x and y of the RAS rows negated), written files read back to the micrometre and
// hold RAS on disk, one-volume files read, and malformed or oversized files are refused naming
// the line.
#include "io/InputError.h"
#include "io/scene/MniTagFile.h"
#include "support/TestData.h"

#include <fstream>
#include <sstream>

using namespace phasecast;

namespace {

std::string errorOf(const std::string& text) {
    try {
        io::parseMniTagFile(text, "bad.tag");
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(MniTagFile, RealResectFileGivesItsFifteenPairsInLps) {
    PHASECAST_REQUIRE_DATA("us-3d-resect/Case3-MRI-beforeUS.tag");
    const auto file = test::dataDir() / "us-3d-resect/Case3-MRI-beforeUS.tag";
    const io::MniTagPoints tag = io::readMniTagFile(file);
    EXPECT_EQ(tag.volumes, 2);
    ASSERT_EQ(tag.first.size(), 15u);
    ASSERT_EQ(tag.second.size(), 15u);
    // The first row on disk: -20.659657 9.478082 31.333002 -29.034549 6.832183 27.751791 "" (RAS).
    EXPECT_NEAR(tag.first[0].x, 20.659657, 1e-9);
    EXPECT_NEAR(tag.first[0].y, -9.478082, 1e-9);
    EXPECT_NEAR(tag.first[0].z, 31.333002, 1e-9);
    EXPECT_NEAR(tag.second[0].x, 29.034549, 1e-9);
    EXPECT_NEAR(tag.second[0].y, -6.832183, 1e-9);
    EXPECT_NEAR(tag.second[0].z, 27.751791, 1e-9);
    // The last row, whose ';' closes the points.
    EXPECT_NEAR(tag.first[14].x, 41.713802, 1e-9);
    EXPECT_NEAR(tag.second[14].y, 1.453664, 1e-9);
    const io::LandmarkFile pairs = io::mniTagPairs(tag, file);
    EXPECT_EQ(pairs.fit.a.size(), 15u);
    EXPECT_TRUE(pairs.heldOut.a.empty());
    // MR and ultrasound landmarks of one brain: the pairs lie within a few mm of each other
    // (tracking error plus brain shift), which only holds with both volumes' points read alike.
    for (std::size_t i = 0; i < 15; ++i) EXPECT_LT(glm::distance(pairs.fit.a[i], pairs.fit.b[i]), 15.0) << i;
}

TEST(MniTagFile, WrittenFilesHoldRasAndReadBack) {
    io::MniTagPoints tag;
    tag.first = {{1.5, -2.25, 3.0}, {-10.0, 20.0, -30.125}, {0.000001, 0.0, 7.0}};
    tag.second = {{4.0, 5.0, 6.0}, {7.0, -8.0, 9.5}, {-1.0, -1.0, -1.0}};
    tag.labels = {"apex", "", "mitral"};
    const std::string text = io::formatMniTagFile(tag, "two lines\nof comment");
    // On disk the first point is RAS: x and y negated.
    EXPECT_NE(text.find("\n -1.500000 2.250000 3.000000 -4.000000 -5.000000 6.000000 \"apex\""), std::string::npos) << text;
    EXPECT_NE(text.find("% of comment\n"), std::string::npos) << text;
    const auto dir = test::scratchDir("mni-tag");
    io::writeMniTagFile(tag, dir / "pairs.tag", io::Overwrite::No);
    const io::MniTagPoints back = io::readMniTagFile(dir / "pairs.tag");
    ASSERT_EQ(back.first.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_LT(glm::distance(back.first[i], tag.first[i]), 1e-6) << i;
        EXPECT_LT(glm::distance(back.second[i], tag.second[i]), 1e-6) << i;
        EXPECT_EQ(back.labels[i], tag.labels[i]);
    }
    // One volume: three numbers a row, optionally weight, structure id and patient id.
    const io::MniTagPoints one =
        io::parseMniTagFile("MNI Tag Point File\nVolumes = 1;\n%c\nPoints =\n 1 2 3 1 0 0 \"a\"\n 4 5 6\n ;\n", "one.tag");
    EXPECT_EQ(one.volumes, 1);
    ASSERT_EQ(one.first.size(), 2u);
    EXPECT_TRUE(one.second.empty());
    EXPECT_EQ(one.first[1], dvec3(-4.0, -5.0, 6.0));
    EXPECT_THROW(io::mniTagPairs(one, "one.tag"), io::InputError);  // pairs need two volumes
    EXPECT_EQ(io::parseMniTagFile(io::formatMniTagFile(one), "one.tag").first, one.first);
}

TEST(MniTagFile, MalformedFilesAreRefusedNamingTheLine) {
    EXPECT_NE(errorOf("MNI Tag Point\nVolumes = 2;\nPoints =\n;\n").find("line 1"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 3;\nPoints =\n;\n").find("line 2"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5 \"\";\n").find("line 4: expected 6 coordinates"),
              std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5 nan \"\";\n").find("line 4"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5 6 \"open\n").find("closing quote"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5 6 \"\"\n").find("closing ';'"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5 6;\n 1 2 3 4 5 6;\n").find("line 5"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nPoints =\n;\n").find("Volumes"), std::string::npos);
    EXPECT_NE(errorOf("MNI Tag Point File\nVolumes = 2;\n").find("no 'Points ='"), std::string::npos);
    // Bounded: more than io::MaxLandmarkPoints (10000) points, or a file over 16 MiB, before anything more is kept.
    std::string many = "MNI Tag Point File\nVolumes = 1;\nPoints =\n";
    for (int i = 0; i <= 10000; ++i) many += "1 2 3\n";
    EXPECT_NE(errorOf(many + ";\n").find("more than 10000 points"), std::string::npos);
    EXPECT_NE(errorOf(std::string(17u << 20, ' ')).find("larger than 16 MiB"), std::string::npos);
    const auto dir = test::scratchDir("mni-tag-bad");
    std::ofstream(dir / "two.tag") << "MNI Tag Point File\nVolumes = 2;\nPoints =\n 1 2 3 4 5 6 \"\"\n 1 2 4 4 5 7 \"\";\n";
    EXPECT_THROW(io::mniTagPairs(io::readMniTagFile(dir / "two.tag"), dir / "two.tag"), io::InputError);  // 2 pairs < 3
}
