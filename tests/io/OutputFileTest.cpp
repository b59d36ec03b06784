// The output module (io/output): written beside the target and renamed into place; existing
// paths refused unless overwrite, and then only a regular file replaced, by a rename; inputs
// never replaced; nothing left behind by a failed writer, a refused verification or a signal.
#include "support/TestData.h"

#include "io/output/InputRegistry.h"
#include "io/output/OutputFile.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iterator>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::size_t entries(const fs::path& dir) {
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

ino_t inodeOf(const fs::path& p) {
    struct stat st {};
    ::lstat(p.c_str(), &st);
    return st.st_ino;
}

TEST(OutputFile, WritesBesideTheTargetAndRenamesIntoPlace) {
    const fs::path dir = test::scratchDir("output-file");
    {
        io::OutputFile out(dir / "a.json", io::Overwrite::No);
        out.write("{\"x\": ");
        out.write("1}\n");
        EXPECT_FALSE(fs::exists(dir / "a.json")) << "nothing at the final path before the commit";
        EXPECT_EQ(out.temporary().parent_path(), dir);
        EXPECT_EQ(out.temporary().filename().string().substr(out.temporary().filename().string().size() - 7), ".a.json")
            << "the target's name stays last, for libraries that choose a format by it";
        EXPECT_EQ(io::registeredTemporaryCount(), 1);
        out.commit();
    }
    EXPECT_EQ(readAll(dir / "a.json"), "{\"x\": 1}\n");
    EXPECT_EQ(entries(dir), 1u) << "no temporary left";
    EXPECT_EQ(io::registeredTemporaryCount(), 0);
}

TEST(OutputFile, ExistingPathsAreRefusedAndOnlyARegularFileIsReplacedByARename) {
    const fs::path dir = test::scratchDir("output-overwrite");
    io::writeOutputFile(dir / "f.txt", io::Overwrite::No, "old");
    EXPECT_THROW(io::writeOutputFile(dir / "f.txt", io::Overwrite::No, "new"), io::OutputError);
    EXPECT_EQ(readAll(dir / "f.txt"), "old");
    // A hard link keeps the old inode: a rename leaves it as it was, a rewrite would not.
    fs::create_hard_link(dir / "f.txt", dir / "old-inode");
    const ino_t before = inodeOf(dir / "f.txt");
    io::writeOutputFile(dir / "f.txt", io::Overwrite::Yes, "new");
    EXPECT_EQ(readAll(dir / "f.txt"), "new");
    EXPECT_NE(inodeOf(dir / "f.txt"), before);
    EXPECT_EQ(readAll(dir / "old-inode"), "old");

    fs::create_directory(dir / "folder.txt");
    std::ofstream(dir / "folder.txt" / "inside") << "kept";
    fs::create_symlink(dir / "f.txt", dir / "link.txt");
    fs::create_symlink(dir / "nowhere", dir / "dangling.txt");
    ASSERT_EQ(::mkfifo((dir / "fifo.txt").c_str(), 0644), 0);
    for (const char* name : {"folder.txt", "link.txt", "dangling.txt", "fifo.txt"})
        for (const io::Overwrite o : {io::Overwrite::No, io::Overwrite::Yes}) {
            SCOPED_TRACE(name);
            try {
                io::writeOutputFile(dir / name, o, "x");
                ADD_FAILURE() << "replaced " << name;
            } catch (const io::OutputError& e) {
                EXPECT_EQ(e.file(), dir / name);
                EXPECT_NE(std::string(e.what()).find(o == io::Overwrite::No ? "exists already" : "replaces only a regular file"),
                          std::string::npos)
                    << e.what();
            }
        }
    EXPECT_EQ(readAll(dir / "folder.txt" / "inside"), "kept");
    EXPECT_EQ(readAll(dir / "f.txt"), "new") << "the link was not followed";
    EXPECT_FALSE(fs::exists(dir / "nowhere"));
    EXPECT_TRUE(fs::is_symlink(dir / "dangling.txt"));
}

TEST(OutputFile, AFailedOrRefusedWriteLeavesTheTargetAsItWas) {
    const fs::path dir = test::scratchDir("output-failure");
    io::writeOutputFile(dir / "m.bin", io::Overwrite::No, "before");
    {
        io::OutputFile out(dir / "m.bin", io::Overwrite::Yes);
        out.write("half");
    }  // dropped without commit: an exception in the writer
    EXPECT_EQ(readAll(dir / "m.bin"), "before");
    EXPECT_THROW(io::writeOutputWithLibrary(
                     dir / "m.bin", io::Overwrite::Yes, [](const fs::path& tmp) { std::ofstream(tmp) << "cut sho"; },
                     [&](const fs::path&) { throw io::OutputError(dir / "m.bin", "frames missing"); }),
                 io::OutputError);
    EXPECT_EQ(readAll(dir / "m.bin"), "before");
    EXPECT_THROW(io::writeOutputWithLibrary(dir / "m.bin", io::Overwrite::Yes, [](const fs::path&) {}), io::OutputError)
        << "a library that wrote nothing";
    EXPECT_EQ(entries(dir), 1u);
    EXPECT_EQ(io::registeredTemporaryCount(), 0);
    EXPECT_THROW(io::OutputFile(dir / "missing" / "x.bin", io::Overwrite::No), io::OutputError);
}

TEST(OutputFile, TheErrorKeepsTheOperatingSystemsReason) {
    const io::OutputError e = io::systemOutputError("out/x.png", "cannot move the written file into place", ENOSPC);
    EXPECT_STREQ(e.what(), "out/x.png: cannot move the written file into place: No space left on device");
}

TEST(OutputFile, AnInputOfTheCommandIsNeverReplaced) {
    const fs::path dir = test::scratchDir("output-input");
    io::writeOutputFile(dir / "mr.nii", io::Overwrite::No, "voxels");
    fs::create_hard_link(dir / "mr.nii", dir / "same-inode.nii");
    fs::create_symlink(dir / "mr.nii", dir / "link.nii");
    io::registerInput(dir / "link.nii");  // read through a link
    for (const char* name : {"mr.nii", "same-inode.nii"}) {
        SCOPED_TRACE(name);
        try {
            io::writeOutputFile(dir / name, io::Overwrite::Yes, "simulated");
            ADD_FAILURE() << "replaced an input";
        } catch (const io::OutputError& e) {
            EXPECT_NE(std::string(e.what()).find("is an input of this command"), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(readAll(dir / "mr.nii"), "voxels");
    io::forgetInputs();
    io::writeOutputFile(dir / "mr.nii", io::Overwrite::Yes, "simulated");
    EXPECT_EQ(readAll(dir / "mr.nii"), "simulated");
}

TEST(OutputFolder, IsWrittenWholeAndNeverReplacesAFolder) {
    const fs::path dir = test::scratchDir("output-folder");
    {
        io::OutputFolder frames(dir / "beat_frames");
        frames.writeFile("frame_00000.png", "a");
        frames.writeFile("frame_00001.png", "bb");
        EXPECT_FALSE(fs::exists(dir / "beat_frames"));
        frames.commit();
    }
    EXPECT_EQ(readAll(dir / "beat_frames" / "frame_00001.png"), "bb");
    EXPECT_EQ(entries(dir), 1u);
    EXPECT_THROW(io::OutputFolder(dir / "beat_frames"), io::OutputError);
    {
        io::OutputFolder cancelled(dir / "other_frames");
        cancelled.writeFile("frame_00000.png", "a");
    }
    EXPECT_EQ(entries(dir), 1u) << "a cancelled folder is removed";
}

// A child writes a file and a folder of frames, then is killed: the handler must remove both
// temporaries and the child must still die of the signal.
TEST(OutputFile, SignalsRemoveTheTemporariesAndKeepTheirDefaultAction) {
    for (const int sig : {SIGINT, SIGTERM}) {
        const fs::path dir = test::scratchDir("output-signal");
        std::ofstream(dir / "movie.avi") << "old";
        const pid_t child = ::fork();
        if (child == 0) {
            io::OutputFile movie(dir / "movie.avi", io::Overwrite::Yes);
            movie.write(std::string(1 << 16, 'x'));
            io::OutputFolder frames(dir / "movie_frames");
            for (int i = 0; i < 3; ++i) frames.writeFile("frame_0000" + std::to_string(i) + ".png", "png");
            ::raise(sig);
            ::_exit(0);  // not reached
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << status;
        EXPECT_EQ(WTERMSIG(status), sig);
        EXPECT_EQ(readAll(dir / "movie.avi"), "old");
        EXPECT_EQ(entries(dir), 1u) << "no temporary file or folder left";
    }
}

}  // namespace
