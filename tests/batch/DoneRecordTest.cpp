// done.json and what --resume trusts: a record made over an item's folder verifies as long as
// nothing changed, and names the reason once a setting, an input or an output differs (files it
// does not list are the user's); record paths are confined to the item's folder; publishing into
// an existing item folder replaces only recorded files. SHA-256 against the FIPS 180-2 vector.
#include "BatchSupport.h"

#include "batch/BatchOutput.h"
#include "batch/DoneRecord.h"
#include "batch/ItemFolder.h"

#include "fusion/DefaultScene.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sys/stat.h>
#include <unistd.h>
#include <utime.h>

using namespace phasecast;
using namespace phasecast::app::batch;
namespace fs = std::filesystem;

TEST(DoneRecord, Sha256OfAKnownText) {
    const fs::path dir = test::scratchDir("batch-sha");
    std::ofstream(dir / "abc") << "abc";
    EXPECT_EQ(sha256File(dir / "abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    std::ofstream(dir / "empty");
    EXPECT_EQ(sha256File(dir / "empty"), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(DoneRecord, VerifiesUntilSomethingChanges) {
    const fs::path dir = test::scratchDir("batch-done");
    const fs::path input = dir / "in" / "p_4d.nii.gz";
    fs::create_directories(input.parent_path());
    std::ofstream(input) << "voxels";
    std::ofstream(input.parent_path() / "Info.cfg") << "ED: 1\n";
    CohortItem item;
    item.id = "p";
    item.input = input;
    const fs::path itemDir = dir / "out" / "p";
    fs::create_directories(itemDir);
    std::ofstream(itemDir / "phase_000.png") << "picture 0";
    std::ofstream(itemDir / "phase_001.png") << "picture 1";
    const fusion::Scene scene;  // a volume file's scene names no other source
    const auto inputs = inputStamps(item, scene);
    ASSERT_EQ(inputs.size(), 2u);  // the file and the Info.cfg the reader applies
    writeJsonFile(itemDir / "done.json", makeDoneRecord(item, inputs, itemDir, RenderProvenance{"llvmpipe", "4.5", "test"}));
    EXPECT_EQ(whyNotDone(item, itemDir), std::nullopt);

    CohortItem bigger = item;
    bigger.size = {512, 512};
    EXPECT_EQ(whyNotDone(bigger, itemDir).value_or(""), "the item's settings changed");

    std::ofstream(itemDir / "phase_001.png") << "picture X";  // same size, other bytes
    EXPECT_EQ(whyNotDone(item, itemDir).value_or(""), "output phase_001.png does not match its SHA-256");
    std::ofstream(itemDir / "phase_001.png") << "picture 1";
    EXPECT_EQ(whyNotDone(item, itemDir), std::nullopt);

    // A file the record does not list is the user's (issue 24): it does not undo the item.
    std::ofstream(itemDir / "notes.txt") << "?";
    EXPECT_EQ(whyNotDone(item, itemDir), std::nullopt);
    fs::remove(itemDir / "notes.txt");

    fs::remove(itemDir / "phase_000.png");
    EXPECT_EQ(whyNotDone(item, itemDir).value_or(""), "output phase_000.png is missing");
    std::ofstream(itemDir / "phase_000.png") << "picture 0";
    EXPECT_EQ(whyNotDone(item, itemDir), std::nullopt);

    // The same bytes, touched later: the input counts as changed.
    struct ::stat st {};
    ASSERT_EQ(::stat(input.c_str(), &st), 0);
    struct utimbuf times {st.st_atime, st.st_mtime + 10};
    ASSERT_EQ(::utime(input.c_str(), &times), 0);
    EXPECT_EQ(whyNotDone(item, itemDir).value_or(""), "input " + input.string() + " changed");

    std::ofstream(itemDir / "done.json") << "{ truncated";
    EXPECT_EQ(whyNotDone(item, itemDir).value_or(""), "no finished record (done.json)");
}

TEST(DoneRecord, RecordPathsMustStayBelowTheFolder) {
    for (const char* good : {"phase_000.png", "3d/phase_000.png", "movie_frames/frame_0001.png"}) EXPECT_TRUE(isPathBelowFolder(good)) << good;
    for (const std::string& bad : std::vector<std::string>{"", "/etc/passwd", "../victim.txt", "a/../../victim.txt", "./x.png", "a//b", "a/", "a\\..\\b",
                                  std::string("x.png\0.txt", 9)})
        EXPECT_FALSE(isPathBelowFolder(bad)) << bad;
    // Only regular files, reached without a link, are opened.
    const fs::path dir = test::scratchDir("batch-open-below");
    fs::create_directories(dir / "item" / "sub");
    std::ofstream(dir / "item" / "sub" / "a.png") << "a";
    std::ofstream(dir / "outside.png") << "b";
    fs::create_symlink(dir / "outside.png", dir / "item" / "link.png");
    fs::create_symlink(dir, dir / "item" / "up");
    ASSERT_EQ(::mkfifo((dir / "item" / "fifo.png").c_str(), 0600), 0);
    const int fd = openBelow(dir / "item", "sub/a.png");
    EXPECT_GE(fd, 0);
    ::close(fd);
    for (const char* refused : {"link.png", "up/outside.png", "fifo.png", "sub", "missing.png"}) EXPECT_LT(openBelow(dir / "item", refused), 0) << refused;
}

// Publishing into an item's own folder (issue 24): the new outputs replace the recorded ones, a
// recorded output no longer made goes only when it still hashes as recorded, the user's files
// stay, and an update cut short leaves a record that still owns every file but never verifies.
TEST(DoneRecord, PublishingReplacesOnlyRecordedFiles) {
    const fs::path dir = test::scratchDir("batch-publish");
    const fs::path input = dir / "p_4d.nii.gz";
    std::ofstream(input) << "voxels";
    CohortItem item;
    item.id = "p";
    item.input = input;
    const fs::path itemDir = dir / "out" / "p", staging = dir / "out" / ".partial" / "p";
    fs::create_directories(itemDir);
    fs::create_directories(staging);
    const auto record = [&](const fs::path& folder) {
        writeJsonFile(folder / "done.json", makeDoneRecord(item, inputStamps(item, fusion::Scene{}), folder, RenderProvenance{"llvmpipe", "4.5", "test"}));
    };
    for (const char* name : {"phase_000.png", "phase_001.png", "phase_002.png"}) std::ofstream(itemDir / name) << "old " << name;
    record(itemDir);
    std::ofstream(itemDir / "phase_002.png") << "edited by the user";  // recorded, but changed since
    std::ofstream(itemDir / "notes.txt") << "mine";
    std::ofstream(staging / "phase_001.png") << "new picture";
    record(staging);

    publishItem(staging, itemDir, "p", false);
    EXPECT_EQ(test::filesUnder(itemDir), (std::vector<std::string>{"done.json", "notes.txt", "phase_001.png", "phase_002.png"}));
    EXPECT_EQ(test::fileBytes(itemDir / "phase_001.png"), "new picture");
    EXPECT_EQ(test::fileBytes(itemDir / "phase_002.png"), "edited by the user") << "changed since recorded: the user's now";
    EXPECT_EQ(whyNotDone(item, itemDir), std::nullopt);
    EXPECT_EQ(recordedOutputs(itemDir, "p"), (std::set<std::string>{"phase_001.png"}));
    EXPECT_EQ(recordedOutputs(itemDir, "q"), std::nullopt) << "another item's folder is not this one's";

    // The interim record of an update that was killed half-way.
    std::ofstream(itemDir / "done.json") << R"({"item": "p", "updating": true, "outputs": [{"path": "phase_001.png"}, {"path": "3d/phase_000.png"}]})";
    EXPECT_EQ(recordedOutputs(itemDir, "p"), (std::set<std::string>{"3d/phase_000.png", "phase_001.png"}));
    EXPECT_EQ(whyNotDone(item, itemDir).value_or(""), "an update of its folder was interrupted");
    // A record naming a path outside the folder owns nothing: the folder is not batch's.
    std::ofstream(itemDir / "done.json") << R"({"item": "p", "outputs": [{"path": "../notes.txt"}]})";
    EXPECT_EQ(recordedOutputs(itemDir, "p"), std::nullopt);
}
