// Progressive loading (issue 10): a 4D NIfTI stores frame after frame, so phase 0 is uploaded
// and drawn as soon as its bytes are inflated while the others still come. Checked by the order
// of events, never by a timing: frame 0 is uploaded (and its picture drawn) before the last frame
// is inflated; the pictures of a progressively loaded sequence equal the resident ones phase for
// phase; and `phasecast render` holds one copy of the data (host frames dropped after upload:
// on llvmpipe the textures are host memory too) plus a fixed overhead measured on a tiny file.
#include "ChildProcess.h"

#include "ConsoleProgress.h"
#include "ProgressiveLoad.h"
#include "RenderJob.h"
#include "SceneLoading.h"

#include "support/GlFixture.h"
#include "support/GzipMember.h"
#include "support/ImageCompare.h"
#include "support/SyntheticVolumes.h"
#include "support/TestData.h"
#include "support/TestNifti.h"

#include "fusion/SceneFrame.h"
#include "io/InputError.h"
#include "io/VolumeReader.h"
#include "render/GpuScene.h"
#include "render/RayCaster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

using namespace phasecast;
namespace fs = std::filesystem;

namespace {

// A ball beating about the centre of a `side`^3 grid at 2 mm, `phases` frames, as a .nii.gz.
fs::path beatingNifti(const fs::path& dir, const std::string& name, int side, int phases) {
    fusion::VolumeGeometry g;
    g.dims = ivec3(side);
    g.spacing = dvec3(2.0);
    g.origin = -dvec3(g.dims - 1) * g.spacing * 0.5;
    const double r0 = side * 0.5;
    const auto seq = test::sampleOnGrid(g, phases, [&](const dvec3& p, double phi) {
        const double r = r0 * (0.55 + 0.25 * std::cos(6.2832 * phi));
        return 0.1 + 0.8 * std::clamp((r - glm::length(p)) / 4.0 + 0.5, 0.0, 1.0);
    });
    const fs::path file = dir / name;
    std::ofstream(file, std::ios::binary) << test::gzipMember(test::niftiBytes(*seq));
    return file;
}

std::string contents(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

class ProgressiveLoading : public test::GlTest {
protected:
    void SetUp() override { dir = test::scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
    fs::path dir;
};

TEST_F(ProgressiveLoading, FrameZeroIsUploadedAndDrawnBeforeTheLastFrameIsInflated) {
    constexpr int Phases = 6;
    const fs::path file = beatingNifti(dir, "beating.nii.gz", 24, Phases);
    const ivec2 size(48, 48);

    // The reader's callbacks on this thread, the GPU scene fed from them: the order of what
    // happens is the order of the events.
    std::vector<std::string> events;
    std::shared_ptr<fusion::VolumeSequence> sequence;
    std::optional<fusion::Scene> scene;
    render::GpuScene gpu;
    gpu.onFrameUploaded([&](const fusion::VolumeSequence&, std::size_t k) { events.push_back("uploaded " + std::to_string(k)); });
    render::RayCaster caster;
    fusion::RgbaImage whileArriving;
    io::FrameByFrame to;
    to.onHeader = [&](const fusion::VolumeSequence& header) {
        EXPECT_EQ(header.frameCount(), std::size_t(Phases));
        EXPECT_TRUE(std::none_of(header.frames.begin(), header.frames.end(), [](const auto& f) { return bool(f); }))
            << "the header comes before any voxel";
        sequence = std::make_shared<fusion::VolumeSequence>(header);
        events.push_back("header");
    };
    to.onFrame = [&](std::size_t k, fusion::FrameData data) {
        events.push_back("inflated " + std::to_string(k));
        sequence->frames.at(k) = std::move(data);
        if (!scene) scene = app::sceneOfSequence(sequence, file);
        gpu.sync(*scene);
        if (k == 0) {
            whileArriving = caster.render(*scene, fusion::frameAt(*scene, 0.0), gpu, size);
            events.push_back("drew phase 0");
        }
    };
    io::readVolumeFrameByFrame(file, to);

    std::vector<std::string> expected{"header"};
    for (int k = 0; k < Phases; ++k) {
        expected.push_back("inflated " + std::to_string(k));
        expected.push_back("uploaded " + std::to_string(k));
        if (k == 0) expected.push_back("drew phase 0");
    }
    EXPECT_EQ(events, expected);
    EXPECT_TRUE(gpu.volumesComplete(*scene));

    // Phase 0 drawn while five frames were still to come equals phase 0 of the resident scene.
    const fusion::Scene resident = app::loadScene(file);
    render::GpuScene residentGpu;
    residentGpu.sync(resident);
    const fusion::RgbaImage expectedPicture = caster.render(resident, fusion::frameAt(resident, 0.0), residentGpu, size);
    const test::ImageDifference d = test::compareImages(whileArriving, expectedPicture);
    EXPECT_EQ(d.maxDifference, 0);
    EXPECT_GT(test::compareImages(whileArriving, caster.render(resident, fusion::frameAt(resident, 0.5), residentGpu, size)).maxDifference, 0)
        << "the phases differ, so equality above means something";
}

// A frame read into a buffer given back for reuse (ProgressiveLoad hands the reader a frame
// whose texture is made) is the same frame, byte for byte, as one read into a new buffer: every
// byte is written, stored as it is or byte-swapped (a big-endian file).
TEST_F(ProgressiveLoading, FramesReadIntoGivenBackBuffersEqualFreshOnes) {
    fusion::VolumeGeometry g;
    g.dims = {11, 9, 7};
    g.spacing = dvec3(2.0);
    const auto seq = test::sampleOnGrid(g, 3, [](const dvec3& p, double phi) { return 0.2 + 0.1 * std::sin(p.x + 5.0 * phi) + 0.002 * p.y; });
    for (const bool bigEndian : {false, true}) {
        test::NiftiWriteOptions o;
        o.bigEndian = bigEndian;
        const fs::path file = dir / (bigEndian ? "big-endian.nii.gz" : "little-endian.nii.gz");
        std::ofstream(file, std::ios::binary) << test::gzipMember(test::niftiBytes(*seq, o));
        const fusion::VolumeSequence fresh = io::readVolumeSequence(file);
        std::vector<const std::vector<std::byte>*> given;
        std::vector<fusion::FrameData> frames;
        io::FrameByFrame to;
        to.buffers = [&](std::size_t bytes) {
            auto b = std::make_shared<std::vector<std::byte>>(bytes, std::byte{0xAB});  // what a used frame leaves
            given.push_back(b.get());
            return b;
        };
        to.onFrame = [&](std::size_t, fusion::FrameData d) { frames.push_back(std::move(d)); };
        io::readVolumeFrameByFrame(file, to);
        ASSERT_EQ(frames.size(), 3u);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            EXPECT_EQ(frames[k].get(), given.at(k)) << "frame " << k << " was read into the buffer given";
            EXPECT_EQ(*frames[k], *fresh.frames[k]) << "frame " << k << (bigEndian ? " (big-endian)" : "");
        }
    }
}

TEST_F(ProgressiveLoading, RenderedPhasesEqualTheResidentOnesAndHostCopiesAreDropped) {
    constexpr int Phases = 8;
    const fs::path file = beatingNifti(dir, "beating.nii.gz", 24, Phases);
    app::RenderRequest request;
    request.size = {48, 48};
    app::ConsoleProgress quiet(false);

    app::ProgressiveLoad load(file);
    const fusion::Scene arriving = load.firstScene();
    EXPECT_GE(load.joined(), 1u);
    const app::RenderResult progressive = app::renderScene(arriving, request, dir / "progressive", quiet, &load);
    const app::RenderResult resident = app::renderScene(app::loadScene(file), request, dir / "resident", quiet);

    ASSERT_EQ(progressive.written.size(), std::size_t(Phases));
    ASSERT_EQ(resident.written.size(), std::size_t(Phases));
    for (int k = 0; k < Phases; ++k) {
        const std::string a = contents(progressive.written[std::size_t(k)]), b = contents(resident.written[std::size_t(k)]);
        ASSERT_FALSE(a.empty());
        EXPECT_EQ(a, b) << "phase " << k << ": the same PNG bytes (same pixels through the same encoder)";
    }
    EXPECT_NE(contents(resident.written[0]), contents(resident.written[Phases / 2])) << "the phases differ";
    EXPECT_TRUE(load.complete());
    EXPECT_EQ(progressive.uploadedFrames, std::size_t(Phases));
    // Every host copy went once its texture was made, frame 0's too (what is fitted to it, the
    // transfer function and the slice views' automatic window, was taken before).
    EXPECT_EQ(load.hostFramesReleased(), std::size_t(Phases));
    const fusion::VolumeSequence& seq = *arriving.volumes[0].sequence;
    for (int k = 0; k < Phases; ++k) EXPECT_FALSE(bool(seq.frames[std::size_t(k)])) << "frame " << k;
}

// Slice views window the data by frame 0's percentiles: taken before its host copy went, so a
// layout of slices and the 3D view is drawn as the resident load draws it.
TEST_F(ProgressiveLoading, SliceViewsEqualTheResidentOnesThoughFrameZerosHostCopyWent) {
    constexpr int Phases = 4;
    const fs::path file = beatingNifti(dir, "beating.nii.gz", 24, Phases);
    app::RenderRequest request;
    request.size = {96, 96};
    request.layout = "2x2";
    app::ConsoleProgress quiet(false);
    app::ProgressiveLoad load(file);
    const fusion::Scene arriving = load.firstScene();
    const app::RenderResult progressive = app::renderScene(arriving, request, dir / "progressive", quiet, &load);
    const app::RenderResult resident = app::renderScene(app::loadScene(file), request, dir / "resident", quiet);
    EXPECT_FALSE(bool(arriving.volumes[0].sequence->frames[0])) << "frame 0's host copy went";
    ASSERT_EQ(progressive.written.size(), std::size_t(Phases));
    ASSERT_EQ(resident.written.size(), std::size_t(Phases));
    for (int k = 0; k < Phases; ++k)
        EXPECT_EQ(contents(progressive.written[std::size_t(k)]), contents(resident.written[std::size_t(k)])) << "phase " << k;
}

// Over the GPU budget the sequence streams from its host frames: rendered while they arrive
// (not read whole first), every host copy kept, the pictures those of the resident load.
TEST_F(ProgressiveLoading, ASequenceOverTheGpuBudgetStreamsWhileItArrives) {
    constexpr int Phases = 8;
    const fs::path file = beatingNifti(dir, "beating.nii.gz", 24, Phases);
    app::RenderRequest request;
    request.size = {48, 48};
    request.gpuBudgetBytes = 3 * 24 * 24 * 24 * 2 + 64 * 1024;  // three frames and the small textures
    app::ConsoleProgress quiet(false);
    app::ProgressiveLoad load(file);
    const fusion::Scene arriving = load.firstScene();
    const app::RenderResult progressive = app::renderScene(arriving, request, dir / "progressive", quiet, &load);
    app::RenderRequest whole = request;
    whole.gpuBudgetBytes = 0;
    const app::RenderResult resident = app::renderScene(app::loadScene(file), whole, dir / "resident", quiet);
    EXPECT_TRUE(load.complete());
    EXPECT_EQ(load.hostFramesReleased(), 0u) << "the ring streams from the host frames";
    EXPECT_LE(progressive.gpuMiB * 1048576.0, double(request.gpuBudgetBytes));
    ASSERT_EQ(progressive.written.size(), std::size_t(Phases));
    for (int k = 0; k < Phases; ++k)
        EXPECT_EQ(contents(progressive.written[std::size_t(k)]), contents(resident.written[std::size_t(k)])) << "phase " << k;
}

TEST_F(ProgressiveLoading, AFileCutAfterItsFirstFramesLeavesNoPictureOfTheFailedRun) {
    constexpr int Phases = 6;
    const fs::path good = beatingNifti(dir, "good.nii.gz", 24, Phases);
    std::string packed = contents(good);
    const fs::path cut = dir / "cut.nii.gz";
    std::ofstream(cut, std::ios::binary) << packed.substr(0, packed.size() * 2 / 3);  // frames 0-2 or so, then nothing
    app::RenderRequest request;
    request.size = {32, 32};
    app::ConsoleProgress quiet(false);
    app::ProgressiveLoad load(cut);
    const fusion::Scene arriving = load.firstScene();  // frame 0 is whole
    EXPECT_THROW(app::renderScene(arriving, request, dir / "out", quiet, &load), io::InputError);
    std::size_t pictures = 0;
    for (const auto& e : fs::directory_iterator(dir / "out")) pictures += e.path().extension() == ".png" ? 1 : 0;
    EXPECT_EQ(pictures, 0u) << "the phases rendered before the cut went with the failed run";
}

// Peak RSS of `phasecast render FILE --phases 0`, in KiB, as GNU time reports it. Not wait4's
// own figure: a child forked from this test process (a GL context, ~180 MiB) starts its
// high-water mark there, exec or not; time(1) is small, so the phasecast it forks is measured
// alone. Mesa's shader cache is off so that both runs compile their shaders alike (a cache hit
// skips LLVM's compile, a transient of tens of MiB).
long peakRenderKiB(const fs::path& file, const fs::path& out) {
    const std::string command = "/usr/bin/time -f 'peak-kib %M' '" + std::string(PHASECAST_BINARY) + "' render '" + file.string() +
                                "' --phases 0 --size 64x64 --quiet --out '" + out.string() + "'";
    const test::ChildResult r =
        test::ChildProcess(command, (out.string() + ".log"), {{"MESA_SHADER_CACHE_DISABLE", "true"}}).wait(std::chrono::seconds(120));
    EXPECT_TRUE(r.finished && r.exitCode == 0) << r.output;
    const auto at = r.output.rfind("peak-kib ");
    return at == std::string::npos ? 0 : std::stol(r.output.substr(at + 9));
}

TEST_F(ProgressiveLoading, RenderHoldsOneCopyOfTheDataPlusAFixedOverhead) {
    // 20 x 96^3 int16-sized samples: 35.4 MB decoded. The fixed overhead (VTK, GL, Mesa, the
    // command itself) is what the same render of a 2 x 8^3 file peaks at.
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "under AddressSanitizer the quarantine keeps freed frames: the peak is not the program's";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    GTEST_SKIP() << "under AddressSanitizer the quarantine keeps freed frames: the peak is not the program's";
#endif
#endif
    if (!fs::exists("/usr/bin/time")) GTEST_SKIP() << "needs GNU time (Debian package time) to measure a child's peak alone";
    const fs::path big = beatingNifti(dir, "big.nii.gz", 96, 20);
    const fs::path tiny = beatingNifti(dir, "tiny.nii.gz", 8, 2);
    const double decodedKiB = 20.0 * 96 * 96 * 96 * 2 / 1024.0;
    const long overhead = peakRenderKiB(tiny, dir / "tiny");
    const long peak = peakRenderKiB(big, dir / "big");
    std::printf("[ RSS      ] fixed overhead %.1f MiB, 20 x 96^3 peak %.1f MiB: %.3f x the %.1f MiB decoded above it\n",
                overhead / 1024.0, peak / 1024.0, (peak - overhead) / decodedKiB, decodedKiB / 1024.0);
    // Textures (host memory on llvmpipe) + a frame or two in flight is 1.05-1.1 x (1.07-1.08 x
    // measured; 1.13 x while frame 0's host copy was kept); before this work it was 2.05 x here
    // (the frames and the textures; at 256^3 also the inflated stream), and 1.6 x without giving
    // the freed frames' pages back (ProgressiveLoad).
    ASSERT_GT(overhead, 0);
    ASSERT_GT(peak, 0);
    EXPECT_LE(double(peak - overhead), 1.15 * decodedKiB);
}

}  // namespace
