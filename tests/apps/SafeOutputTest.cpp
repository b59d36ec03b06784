// Fault injection on the phasecast command (issue 10): a full disk (an LD_PRELOAD shim, as
// containers may not mount a tmpfs), a file size limit, SIGINT/SIGTERM in the middle of a movie
// and of a multi-phase render, folders that cannot be written, links and folders where a file
// goes, an output that is the command's own input. Each must end with exit 5 (or the signal),
// the final path as it was before, and no temporary file left behind.
#include "ChildProcess.h"

#include "support/TestData.h"

#include "io/video/PngWriter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <sys/stat.h>

using namespace phasecast;
using namespace std::chrono_literals;
using test::ChildProcess;
using test::ChildResult;

namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
std::string binary() { return quoted(PHASECAST_BINARY); }

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeAll(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// Temporary files the output module leaves while it writes: ".tmpPID-N.NAME".
std::vector<fs::path> temporariesIn(const fs::path& dir) {
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind(".tmp", 0) == 0) found.push_back(e.path());
    return found;
}

std::string list(const std::vector<fs::path>& paths) {
    std::string s;
    for (const auto& p : paths) s += p.string() + " ";
    return s;
}

// The prefix that runs a command as an unprivileged user: root ignores permissions, so as root
// the command runs as nobody; otherwise as ourselves.
std::string unprivileged() { return ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : ""; }

class SafeOutput : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // One folder per process: ctest runs each test as its own process, several at once.
        root() = test::scratchDir("safe-output-" + std::to_string(::getpid()));
        fs::permissions(root(), fs::perms::all & ~(fs::perms::group_write | fs::perms::others_write));
        // The phantom at 60 bpm (one beat a second); 16 phases of 24^3 voxels.
        const ChildResult r = ChildProcess(binary() + " phantom --out " + quoted(root() / "ph") + " --size 24 --phases 16",
                                           (root() / "phantom.log").string())
                                  .wait(120s);
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    static void TearDownTestSuite() {
        std::error_code ec;
        for (const auto& e : fs::recursive_directory_iterator(root(), ec)) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(root(), ec);
    }
    static fs::path& root() {
        static fs::path r;
        return r;
    }
    static fs::path scene() { return root() / "ph" / "scene.json"; }
    static fs::path mr() { return root() / "ph" / "mr.nii.gz"; }

    // A fresh, empty folder for one test.
    fs::path folder(const std::string& name) {
        const fs::path d = root() / name;
        std::error_code ec;
        fs::permissions(d, fs::perms::all, ec);
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }

    ChildResult run(const std::string& arguments, const std::map<std::string, std::string>& env = {},
                    const std::string& prefix = "", std::chrono::seconds deadline = 120s) {
        return ChildProcess(prefix + binary() + " " + arguments, (root() / "run.log").string(), env).wait(deadline);
    }

    static std::map<std::string, std::string> fullDiskUnder(const fs::path& dir) {
        return {{"LD_PRELOAD", PHASECAST_WRITE_FAILURE_SHIM}, {"PHASECAST_FAIL_WRITES_UNDER", fs::absolute(dir).string()}};
    }
};

TEST_F(SafeOutput, FullDiskRefusesPicturesWithExit5AndLeavesNothing) {
    const fs::path out = folder("full-png");
    const ChildResult r = run("render " + quoted(scene()) + " --out " + quoted(out) + " --size 64x48 --phases 0-2 --quiet",
                              fullDiskUnder(out));
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("phase_000.png"), std::string::npos) << "names the path: " << r.output;
    EXPECT_TRUE(fs::is_empty(out)) << "no picture, no temporary: " << list(temporariesIn(out));
}

TEST_F(SafeOutput, FullDiskRefusesMovieAndNiftiWithExit5AndLeavesNothing) {
    // First every write and sync fails; then only the writes, which OpenCV's and VTK's writers
    // do not report: the movie's frame count and the NIfTI length checks must catch it.
    for (const char* syncsFail : {"1", "0"}) {
        SCOPED_TRACE(std::string("PHASECAST_FAIL_SYNCS=") + syncsFail);
        const fs::path out = folder("full-movie");
        auto env = fullDiskUnder(out);
        env["PHASECAST_FAIL_SYNCS"] = syncsFail;
        const ChildResult movie = run("render " + quoted(scene()) + " --movie " + quoted(out / "beat.avi") +
                                          " --size 64x48 --fps 10 --quiet",
                                      env);
        EXPECT_EQ(movie.exitCode, 5) << movie.output;
        EXPECT_NE(movie.output.find("beat.avi"), std::string::npos) << movie.output;
        EXPECT_TRUE(fs::is_empty(out)) << list(temporariesIn(out));
        // Both NIfTI versions (one header writer, zlib for the voxels).
        for (const char* version : {"1", "2"}) {
            const ChildResult phantom = run("phantom --out " + quoted(out) + " --size 16 --phases 2 --nifti-version " + version, env);
            EXPECT_EQ(phantom.exitCode, 5) << "NIfTI-" << version << ": " << phantom.output;
            EXPECT_NE(phantom.output.find("mr.nii.gz"), std::string::npos) << phantom.output;
            EXPECT_TRUE(fs::is_empty(out)) << list(temporariesIn(out));
        }
    }
}

TEST_F(SafeOutput, FileSizeLimitRefusesWithExit5InsteadOfATruncatedFile) {
    const fs::path out = folder("ulimit");
    // sh's ulimit -f counts 512-byte blocks: 16 KiB, less than 40 Motion-JPEG frames of 160x120.
    const ChildResult movie = run("render " + quoted(scene()) + " --movie " + quoted(out / "beat.avi") +
                                      " --size 160x120 --fps 40 --quiet",
                                  {}, "sh -c 'ulimit -f 32; exec \"$0\" \"$@\"' ");
    EXPECT_EQ(movie.exitCode, 5) << movie.output;
    EXPECT_FALSE(fs::exists(out / "beat.avi")) << "never a truncated movie at the final path";
    EXPECT_TRUE(temporariesIn(out).empty()) << list(temporariesIn(out));
    const ChildResult png = run("render " + quoted(scene()) + " --out " + quoted(out) + " --size 256x256 --phases 0 --quiet", {},
                                "sh -c 'ulimit -f 1; exec \"$0\" \"$@\"' ");
    EXPECT_EQ(png.exitCode, 5) << png.output;
    EXPECT_NE(png.output.find("File too large"), std::string::npos) << png.output;
    EXPECT_TRUE(fs::is_empty(out));
}

// The last percentage a progress line "WHAT   N%" shows in a log (ConsoleProgress), or -1.
int progressOf(const std::string& log, const std::string& what) {
    const std::size_t at = log.rfind(what);
    if (at == std::string::npos || log.size() < at + 45) return -1;
    return std::atoi(log.substr(at + 40, 5).c_str());  // the text fills 40 columns, then " NNN%"
}

// Interrupts a run once `started` holds, and checks how it ended.
ChildResult interrupt(ChildProcess& child, int signal, const std::function<bool()>& started) {
    const auto until = std::chrono::steady_clock::now() + 120s;
    while (!started() && child.running() && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(2ms);
    child.signal(signal);
    return child.wait(60s);
}

TEST_F(SafeOutput, SignalsMidMovieLeaveTheOldMovieAndNoTemporary) {
    for (const int sig : {SIGINT, SIGTERM}) {
        SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
        const fs::path out = folder("signal-movie");
        const fs::path movie = out / "beat.avi";
        writeAll(movie, "the movie the user had");
        // 20 beats at 25 fps: 500 frames, long enough to be interrupted while it writes them.
        const fs::path log = root() / "signal.log";
        ChildProcess child(binary() + " render " + quoted(scene()) + " --movie " + quoted(movie) +
                               " --size 96x64 --cycles 20 --overwrite",
                           log.string());
        // Interrupted once its progress line says frames are being rendered, into a temporary.
        const ChildResult r = interrupt(child, sig, [&] {
            return progressOf(readAll(log), "rendering the movie") >= 3 && !temporariesIn(out).empty();
        });
        EXPECT_EQ(r.signal, sig) << "ends by the signal's default action: " << r.output;
        EXPECT_EQ(readAll(movie), "the movie the user had");
        EXPECT_TRUE(temporariesIn(out).empty()) << list(temporariesIn(out));
    }
}

TEST_F(SafeOutput, SignalsMidRenderLeaveEachPictureOldOrWholeAndNoTemporary) {
    for (const int sig : {SIGTERM, SIGINT}) {
        SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGTERM");
        const fs::path out = folder("signal-render");
        const std::string old = "the picture the user had";
        for (int k = 0; k < 16; ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "phase_%03d.png", k);
            writeAll(out / name, old);
        }
        ChildProcess child(binary() + " render " + quoted(scene()) + " --out " + quoted(out) + " --size 320x320 --quiet --overwrite",
                           (root() / "signal.log").string());
        const ChildResult r = interrupt(child, sig, [&] { return readAll(out / "phase_001.png") != old; });
        EXPECT_EQ(r.signal, sig) << r.output;
        int replaced = 0, kept = 0;
        for (const auto& e : fs::directory_iterator(out)) {
            const std::string bytes = readAll(e.path());
            if (bytes == old) {
                ++kept;
                continue;
            }
            ++replaced;
            const fusion::RgbaImage image = io::readPng(e.path());  // a whole PNG, never a part of one
            EXPECT_EQ(image.width, 320) << e.path();
        }
        EXPECT_GE(replaced, 1);
        EXPECT_GE(kept, 1) << "interrupted before the end";
        EXPECT_EQ(replaced + kept, 16);
        EXPECT_TRUE(temporariesIn(out).empty()) << list(temporariesIn(out));
    }
}

TEST_F(SafeOutput, FoldersThatCannotBeWrittenGiveExit5WithTheReason) {
    const fs::path readOnly = folder("read-only");
    fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                  fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    const ChildResult ro = run("render " + quoted(scene()) + " --out " + quoted(readOnly) + " --size 32x32 --phases 0 --quiet",
                               {}, unprivileged());
    EXPECT_EQ(ro.exitCode, 5) << ro.output;
    EXPECT_NE(ro.output.find("Permission denied"), std::string::npos) << ro.output;
    EXPECT_NE(ro.output.find("read-only"), std::string::npos) << "names the path: " << ro.output;
    EXPECT_TRUE(fs::is_empty(readOnly));

    const fs::path closed = folder("no-permission");
    fs::permissions(closed, fs::perms::owner_all);  // nobody else may even look inside
    for (const std::string& args : {"render " + quoted(scene()) + " --movie " + quoted(closed / "m.avi") + " --quiet",
                                    "render " + quoted(scene()) + " --out " + quoted(closed / "pictures") + " --quiet"}) {
        const ChildResult r = run(args, {}, unprivileged());
        EXPECT_EQ(r.exitCode, 5) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("Permission denied"), std::string::npos) << r.output;
    }
    EXPECT_TRUE(fs::is_empty(closed));
}

TEST_F(SafeOutput, LinksAndFoldersAtTheOutputAreNeverReplaced) {
    const fs::path out = folder("links");
    const fs::path dangling = out / "beat.avi";
    fs::create_symlink(out / "nowhere.avi", dangling);
    for (const char* overwrite : {"", " --overwrite"}) {
        const ChildResult r = run("render " + quoted(scene()) + " --movie " + quoted(dangling) + " --quiet" + overwrite);
        EXPECT_EQ(r.exitCode, 5) << r.output;
        EXPECT_NE(r.output.find("symbolic link"), std::string::npos) << r.output;
        EXPECT_TRUE(fs::is_symlink(dangling));
        EXPECT_EQ(fs::read_symlink(dangling), out / "nowhere.avi");
        EXPECT_FALSE(fs::exists(out / "nowhere.avi")) << "the link was not followed";
    }
    // --overwrite onto a folder: refused, the folder and what it holds intact.
    const fs::path folderMovie = out / "folder.avi";
    fs::create_directory(folderMovie);
    writeAll(folderMovie / "keep.txt", "precious");
    const ChildResult movie = run("render " + quoted(scene()) + " --movie " + quoted(folderMovie) + " --quiet --overwrite");
    EXPECT_EQ(movie.exitCode, 5) << movie.output;
    EXPECT_NE(movie.output.find("is a folder"), std::string::npos) << movie.output;
    EXPECT_EQ(readAll(folderMovie / "keep.txt"), "precious");
    const fs::path pictures = folder("links-pictures");
    fs::create_directory(pictures / "phase_000.png");
    const ChildResult png = run("render " + quoted(scene()) + " --out " + quoted(pictures) + " --phases 0-1 --quiet --overwrite");
    EXPECT_EQ(png.exitCode, 5) << png.output;
    EXPECT_TRUE(fs::is_directory(pictures / "phase_000.png"));
    EXPECT_FALSE(fs::exists(pictures / "phase_001.png")) << "refused before the first picture was written";
}

TEST_F(SafeOutput, AnOutputThatIsAnInputIsRefusedEvenWithOverwrite) {
    const fs::path out = folder("same-file");
    // simulate-us writes DIR/us-slice.nii.gz: make that the MR it reads.
    fs::copy_file(mr(), out / "us-slice.nii.gz");
    const std::string before = readAll(out / "us-slice.nii.gz");
    const ChildResult r = run("simulate-us " + quoted(out / "us-slice.nii.gz") + " --out " + quoted(out) + " --overwrite");
    EXPECT_EQ(r.exitCode, 5) << r.output;
    EXPECT_NE(r.output.find("is an input"), std::string::npos) << r.output;
    EXPECT_EQ(readAll(out / "us-slice.nii.gz"), before);
    // Through a link: the same file under another name.
    fs::create_symlink(out / "us-slice.nii.gz", out / "mr-link.nii.gz");
    const ChildResult linked = run("simulate-us " + quoted(out / "mr-link.nii.gz") + " --out " + quoted(out) + " --overwrite");
    EXPECT_EQ(linked.exitCode, 5) << linked.output;
    EXPECT_EQ(readAll(out / "us-slice.nii.gz"), before);
}

TEST_F(SafeOutput, OverwriteReplacesARegularFileAtomically) {
    const fs::path out = folder("replace");
    const fs::path movie = out / "beat.avi";
    writeAll(movie, "old");
    struct stat before {};
    ::stat(movie.c_str(), &before);
    const ChildResult r = run("render " + quoted(scene()) + " --movie " + quoted(movie) + " --size 32x32 --fps 4 --quiet --overwrite");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    struct stat after {};
    ::stat(movie.c_str(), &after);
    EXPECT_NE(after.st_ino, before.st_ino) << "a new file renamed over the old one, not the old one rewritten";
    EXPECT_GT(after.st_size, 3);
    EXPECT_TRUE(temporariesIn(out).empty());
}

TEST_F(SafeOutput, CaptureAndBenchJsonRefuseToOverwriteUnlessAsked) {
    const fs::path out = folder("capture");
    writeAll(out / "view.png", "mine");
    const ChildResult view = run("view " + quoted(scene()) + " --capture " + quoted(out / "view.png"));
    EXPECT_EQ(view.exitCode, 5) << view.output;
    EXPECT_EQ(readAll(out / "view.png"), "mine");
    writeAll(out / "bench.json", "mine");
    const ChildResult bench = run("bench --volume 16 --phases 2 --frames 10 --size 32x32 --json " + quoted(out / "bench.json"));
    EXPECT_EQ(bench.exitCode, 5) << bench.output;
    EXPECT_LT(bench.seconds, 20.0) << "refused before timing";
    EXPECT_EQ(readAll(out / "bench.json"), "mine");
}

// `phasecast export` (issue 12) writes through the same output module: every target is checked
// before the first file is written, a refused or failed one ends with exit 5, and the files an
// export reads (an exported scene's own sequences and transforms) are never replaced.
TEST_F(SafeOutput, ExportRefusesExistingFilesAndItsOwnInputsWithExit5) {
    const fs::path out = folder("export");
    const ChildResult first = run("export " + quoted(scene()) + " --out " + quoted(out));
    ASSERT_EQ(first.exitCode, 0) << first.output;
    std::map<fs::path, std::string> written;
    for (const auto& e : fs::directory_iterator(out)) written[e.path()] = readAll(e.path());
    std::size_t sequences = 0, planes = 0, transforms = 0;
    for (const auto& [path, bytes] : written) {
        const std::string name = path.filename().string();
        sequences += name.find(".seq.nrrd") != std::string::npos;
        planes += name.find(".igs.mha") != std::string::npos;
        transforms += path.extension() == ".tfm";
    }
    ASSERT_EQ(sequences, 2u) << "the phantom's MR and 3D ultrasound";
    ASSERT_EQ(planes, 2u) << "the phantom's two planes";
    ASSERT_GE(transforms, 1u) << "the 3D ultrasound's registration";
    ASSERT_TRUE(written.count(out / "scene.json"));
    const auto unchanged = [&] {
        std::size_t files = 0;
        for (const auto& e : fs::directory_iterator(out)) {
            ++files;
            const auto before = written.find(e.path());
            if (before == written.end()) {
                ADD_FAILURE() << "a file that was not there: " << e.path();
                continue;
            }
            EXPECT_EQ(readAll(e.path()), before->second) << e.path();
        }
        EXPECT_EQ(files, written.size());
    };

    const ChildResult again = run("export " + quoted(scene()) + " --out " + quoted(out));
    EXPECT_EQ(again.exitCode, 5) << again.output;
    EXPECT_NE(again.output.find("exists already"), std::string::npos) << again.output;
    unchanged();

    // The exported scene into its own folder, --overwrite: its sources and the scene file are
    // inputs of this run, so the first target (a sequence it read) is refused and nothing changes.
    const ChildResult self = run("export " + quoted(out / "scene.json") + " --out " + quoted(out) + " --overwrite");
    EXPECT_EQ(self.exitCode, 5) << self.output;
    EXPECT_NE(self.output.find("is an input"), std::string::npos) << self.output;
    unchanged();
    EXPECT_TRUE(temporariesIn(out).empty()) << list(temporariesIn(out));

    // A full disk: exit 5 naming the file, nothing left in the folder.
    const fs::path full = folder("export-full");
    const ChildResult disk = run("export " + quoted(scene()) + " --out " + quoted(full), fullDiskUnder(full));
    EXPECT_EQ(disk.exitCode, 5) << disk.output;
    EXPECT_NE(disk.output.find("No space left on device"), std::string::npos) << disk.output;
    EXPECT_NE(disk.output.find(".seq.nrrd"), std::string::npos) << "names the file: " << disk.output;
    EXPECT_TRUE(fs::is_empty(full)) << list(temporariesIn(full));
}

// Issue 24: a full disk during a movie or simulate-us said only that the file came out short.
// With only the writes failing (what OpenCV and zlib do not report), the message must still
// name the reason: the file system's ENOSPC.
TEST_F(SafeOutput, AFullDiskIsNamedForMoviesAndSimulatedUltrasound) {
    const fs::path out = folder("full-named");
    auto env = fullDiskUnder(out);
    env["PHASECAST_FAIL_SYNCS"] = "0";
    const ChildResult movie = run("render " + quoted(scene()) + " --movie " + quoted(out / "beat.avi") + " --size 32x32 --fps 4 --quiet", env);
    EXPECT_EQ(movie.exitCode, 5) << movie.output;
    EXPECT_NE(movie.output.find("No space left on device"), std::string::npos) << movie.output;
    EXPECT_NE(movie.output.find("beat.avi"), std::string::npos) << movie.output;
    const ChildResult us = run("simulate-us " + quoted(mr()) + " --out " + quoted(out) + " --no-speckle", env);
    EXPECT_EQ(us.exitCode, 5) << us.output;
    EXPECT_NE(us.output.find("No space left on device"), std::string::npos) << us.output;
    EXPECT_TRUE(fs::is_empty(out)) << list(temporariesIn(out));
}

}  // namespace
