// Cohort manifests: JSON items over the cohort's defaults, CSV rows (quoted fields, the same
// field names), a JSON manifest that takes its items from a CSV, and the errors that name the
// file, the item and the field.
#include "batch/Cohort.h"
#include "batch/CsvTable.h"

#include "io/InputError.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace phasecast;
using namespace phasecast::app::batch;
namespace fs = std::filesystem;

namespace {
fs::path write(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
    return file;
}

std::string errorOf(const fs::path& manifest) {
    try {
        readCohort(manifest);
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST(Cohort, JsonItemsTakeTheDefaults) {
    const fs::path dir = test::scratchDir("cohort-json");
    const fs::path m = write(dir / "c.json", R"({
      "version": 1,
      "defaults": {"size": "64x48", "phases": "ed,es", "view": "anterior", "movie": {"fps": 10}},
      "items": [
        {"input": "data/p1_4d.nii.gz"},
        {"id": "second", "input": "/abs/scene.json", "phases": "0-3", "size": "32x32", "movie": {"cycles": 2}},
        {"input": "dicom/series/", "movie": false, "layout": "1", "views": ["3d"], "annotations": false, "jitter": true}
      ]})");
    const Cohort c = readCohort(m);
    ASSERT_EQ(c.items.size(), 3u);
    EXPECT_EQ(c.items[0].id, "p1_4d");  // the file name without .nii.gz
    EXPECT_EQ(c.items[0].input, fs::absolute(dir) / "data/p1_4d.nii.gz");
    EXPECT_EQ(c.items[0].size, ivec2(64, 48));
    EXPECT_EQ(c.items[0].phases, "ed,es");
    EXPECT_EQ(c.items[0].view, "anterior");
    ASSERT_TRUE(c.items[0].movie);
    EXPECT_EQ(c.items[0].movie->fps, 10.0);
    EXPECT_EQ(c.items[0].movie->cycles, 1.0);
    EXPECT_FALSE(c.items[0].jitter.has_value());

    EXPECT_EQ(c.items[1].id, "second");
    EXPECT_EQ(c.items[1].input, fs::path("/abs/scene.json"));
    EXPECT_EQ(c.items[1].size, ivec2(32, 32));
    ASSERT_TRUE(c.items[1].movie);
    EXPECT_EQ(c.items[1].movie->cycles, 2.0);  // merged over the default movie
    EXPECT_EQ(c.items[1].movie->fps, 10.0);

    EXPECT_EQ(c.items[2].id, "series");  // a folder's name
    EXPECT_FALSE(c.items[2].movie);
    EXPECT_EQ(c.items[2].layout, "1");
    EXPECT_EQ(c.items[2].views, std::vector<std::string>{"3d"});
    EXPECT_EQ(c.items[2].jitter, std::optional<bool>(true));
    // The recorded settings differ when a setting does.
    EXPECT_NE(c.items[0].settings().dump(), c.items[1].settings().dump());
}

TEST(Cohort, CsvWithQuotedFieldsAndJsonDefaults) {
    const fs::path dir = test::scratchDir("cohort-csv");
    write(dir / "items.csv",
          "id,input,phases,size,views,movie,movie_fps\r\n"
          "a,a.nii.gz,\"ed,es\",,,,\r\n"
          "\n"
          "b,\"dir with, comma/b.nii.gz\",0-2,16x16,3d;axial,yes,12\r\n"
          "c,c.nii.gz,,,,no,\r\n");
    const Cohort plain = readCohort(dir / "items.csv");
    ASSERT_EQ(plain.items.size(), 3u);
    EXPECT_EQ(plain.items[0].phases, "ed,es");
    EXPECT_EQ(plain.items[0].size, ivec2(256, 256));  // the built-in default
    EXPECT_EQ(plain.items[1].input, fs::absolute(dir) / "dir with, comma/b.nii.gz");
    EXPECT_EQ(plain.items[1].views, (std::vector<std::string>{"3d", "axial"}));
    ASSERT_TRUE(plain.items[1].movie);
    EXPECT_EQ(plain.items[1].movie->fps, 12.0);
    EXPECT_FALSE(plain.items[2].movie);

    write(dir / "c.json", R"({"defaults": {"size": "40x30", "phases": "all"}, "items": "items.csv"})");
    const Cohort withDefaults = readCohort(dir / "c.json");
    EXPECT_EQ(withDefaults.items[0].size, ivec2(40, 30));
    EXPECT_EQ(withDefaults.items[0].phases, "ed,es");  // the row's own value wins
    EXPECT_EQ(withDefaults.items[2].phases, "all");
}

TEST(Cohort, ErrorsNameTheFieldAndTheItem) {
    const fs::path dir = test::scratchDir("cohort-errors");
    EXPECT_NE(errorOf(write(dir / "dup.json", R"([{"input": "x/p.nii.gz"}, {"input": "y/p.nii"}])")).find("used twice"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "key.json", R"([{"input": "a", "szie": "3x3"}])")).find("szie"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "size.json", R"({"items": [{"input": "a"}, {"input": "b", "size": "0x3"}]})")).find("/items/1/size"),
              std::string::npos);
    EXPECT_NE(errorOf(write(dir / "def.json", R"({"defaults": {"phases": "sometimes"}, "items": [{"input": "a"}]})")).find("/defaults/phases"),
              std::string::npos);
    EXPECT_NE(errorOf(write(dir / "layout.json", R"([{"input": "a", "layout": "3x3"}])")).find("/0/layout"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "view.json", R"([{"input": "a", "views": ["3d", "plane:x"]}])")).find("plane:x"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "id.json", R"([{"input": "a", "id": "../escape"}])")).find("/0/id"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "none.json", R"([{"input": "a", "phases": "none"}])")).find("needs a movie"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "reserved.json", R"([{"input": "x/shards.nii"}])")).find("/0/id"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "empty.json", R"({"items": []})")).find("no items"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "quote.csv", "id,input\na,\"unclosed\n")).find("never closed"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "wide.csv", "id,input\na,b,c\n")).find("line 2"), std::string::npos);
    EXPECT_NE(errorOf(write(dir / "bool.csv", "input,annotations\na,maybe\n")).find("annotations"), std::string::npos);
    EXPECT_NE(errorOf(dir / "absent.json").find("absent.json"), std::string::npos);
}

// Issue 24: the manifest's faults that misled or crashed.
TEST(Cohort, HostileNestingIsRefusedNotACrash) {
    const fs::path dir = test::scratchDir("cohort-deep");
    // 150 000 levels inside an item: a segmentation fault in merge_patch before the depth bound.
    const std::string deep = std::string(150000, '[') + std::string(150000, ']');
    const std::string e = errorOf(write(dir / "c.json", R"({"items": [{"input": "a.nii", "movie": {"cycles": )" + deep + "}}]}"));
    EXPECT_NE(e.find("nested more than 64 levels"), std::string::npos) << e;
    EXPECT_NE(errorOf(write(dir / "top.json", deep)).find("nested more than"), std::string::npos);
}

TEST(Cohort, ASpreadsheetsByteOrderMarkIsAccepted) {
    const fs::path dir = test::scratchDir("cohort-bom");
    const Cohort c = readCohort(write(dir / "c.csv", "\xEF\xBB\xBFid,input\r\np1,a.nii.gz\r\n"));
    ASSERT_EQ(c.items.size(), 1u);
    EXPECT_EQ(c.items[0].id, "p1");
}

TEST(Cohort, AManifestThatIncludesItselfIsNamedAsSuch) {
    const fs::path dir = test::scratchDir("cohort-self");
    const std::string e = errorOf(write(dir / "c.json", R"({"items": "c.json"})"));
    EXPECT_NE(e.find("names the manifest itself"), std::string::npos) << e;
    write(dir / "h.json", R"({"items": "h.csv"})");
    write(dir / "h.csv", "id,input\n");
    EXPECT_NE(errorOf(dir / "h.json").find("h.csv: a header row but no item rows"), std::string::npos) << errorOf(dir / "h.json");
}

TEST(Cohort, FrameNumbersAreLeftToTheDataNotToAnInventedCount) {
    const fs::path dir = test::scratchDir("cohort-frames");
    // The manifest knows no frame count: a large frame number is the item's to refuse, against
    // its data ("the sequence has 4 frames"), never against a made-up 100000.
    const Cohort c = readCohort(write(dir / "c.json", R"({"items": [{"input": "a.nii", "phases": "0,150000"}]})"));
    EXPECT_EQ(c.items[0].phases, "0,150000");
    for (const char* bad : {"3-1", "x", "1,,2", "-2"})
        EXPECT_NE(errorOf(write(dir / "b.json", std::string(R"({"items": [{"input": "a.nii", "phases": ")") + bad + "\"}]}")).find("/items/0/phases"),
                  std::string::npos) << bad;
}
