// Live messages -> tracked frames -> a PLUS sequence streamed to disk, read back by phasecast's
// own PLUS reader: equal pixels, transforms, statuses and timestamps; a transform that did not
// come with a frame is INVALID there; only synced frames are named by the header (a crash after
// sync loses nothing it said it had).
#include "LiveTestSupport.h"

#include "io/igtl/TrackedFrameAssembler.h"
#include "io/output/OutputError.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/tracked/TrackedSequenceRecorder.h"
#include "support/TestData.h"

#include <cstring>

namespace phasecast {
namespace {

io::LiveMessage imageMessage(double t, std::uint8_t fill, const dmat4& frameFromIndex) {
    io::LiveImage image;
    image.dims = {6, 4, 1};
    image.frameFromIndex = frameFromIndex;
    auto px = std::make_shared<std::vector<std::byte>>(24);
    for (std::size_t i = 0; i < px->size(); ++i) (*px)[i] = std::byte(fill + i);
    image.pixels = px;
    io::LiveMessage m;
    m.type = "IMAGE";
    m.device = "Image_Reference";
    m.timestampSeconds = t;
    m.content = image;
    return m;
}

io::LiveMessage transformMessage(double t, const std::string& name, double x) {
    dmat4 m(1.0);
    m[3] = dvec4(x, 2.0 * x, -x, 1.0);
    io::LiveMessage out;
    out.type = "TRANSFORM";
    out.device = name;
    out.timestampSeconds = t;
    out.content = io::LiveTransforms{{{name, m}}};
    return out;
}

TEST(TrackedFrameAssembler, AnImageAndTheTransformsOfItsTimeMakeOneFrame) {
    io::TrackedFrameAssembler a;
    dmat4 pose(1.0);
    pose[3] = dvec4(1, 2, 3, 1);
    EXPECT_FALSE(a.add(imageMessage(10.0, 0, pose)));
    EXPECT_FALSE(a.add(transformMessage(10.0, "ProbeToTracker", 5.0)));
    EXPECT_FALSE(a.add(transformMessage(10.0, "ReferenceToTracker", 6.0)));
    // The next frame's image completes the first; its ReferenceToTracker does not come.
    std::optional<io::RecordedFrame> first = a.add(imageMessage(10.1, 50, pose));
    ASSERT_TRUE(first);
    EXPECT_DOUBLE_EQ(first->timestampSeconds, 10.0);
    ASSERT_EQ(first->transforms.size(), 3u);  // ImageToReference (its matrix), and the two
    EXPECT_FALSE(a.add(transformMessage(10.1, "ProbeToTracker", 7.0)));
    std::optional<io::RecordedFrame> second = a.flush(1e9);
    ASSERT_TRUE(second);
    std::map<std::string, io::RecordedTransform> byName;
    for (const auto& t : second->transforms) byName[t.name] = t;
    EXPECT_TRUE(byName.at("ImageToReference").ok);
    EXPECT_TRUE(byName.at("ProbeToTracker").ok);
    EXPECT_DOUBLE_EQ(byName.at("ProbeToTracker").toFromFrom[3][0], 7.0);
    EXPECT_FALSE(byName.at("ReferenceToTracker").ok);  // seen before, not with this frame
    EXPECT_EQ(io::imagePoseTransformName("Image_Reference"), "ImageToReference");
    EXPECT_EQ(io::imagePoseTransformName("ImagerClient"), "");
}

TEST(TrackedSequenceRecorder, StreamsFramesThatThePlusReaderReadsBack) {
    const auto dir = test::scratchDir("recorder");
    const auto file = dir / "live.igs.mha";
    io::TrackedFrameAssembler a;
    io::TrackedSequenceRecorder rec(file, io::Overwrite::No);
    dmat4 pose(1.0);
    pose[0] = dvec4(0.08, 0, 0, 0);
    pose[1] = dvec4(0, 0.08, 0, 0);
    pose[3] = dvec4(-12.5, 3.25, 40.0, 1.0);
    const double times[] = {215.102186, 215.135519, 215.168852, 215.202185, 215.235518};
    for (int f = 0; f < 5; ++f) {
        if (auto done = a.add(imageMessage(times[f], std::uint8_t(f * 40), pose))) ASSERT_TRUE(rec.add(*done));
        if (f != 2)
            if (auto done = a.add(transformMessage(times[f], "ProbeToTracker", 100.0 + f))) ASSERT_TRUE(rec.add(*done));
        if (f == 2) {
            // Three frames complete by now (the third waits for its transforms): make them durable.
            if (auto done = a.flush(1e9)) ASSERT_TRUE(rec.add(*done));
            rec.sync();
        }
    }
    // Two more frames added but not synced: a crash now keeps the three the header names.
    if (auto done = a.flush(1e9)) ASSERT_TRUE(rec.add(*done));
    {
        // What a crash now leaves on disk (copied: reading the recording itself would make it
        // an input of this process, which no output may then replace).
        const auto crashed = test::scratchDir("recorder-crash");
        std::filesystem::copy_file(file, crashed / file.filename());
        std::filesystem::copy_file(rec.dataFile(), crashed / rec.dataFile().filename());
        EXPECT_EQ(io::readTrackedSequence(crashed / file.filename()).frames.size(), 3u);
    }
    rec.sync();
    const fusion::TrackedSequence seq = io::readTrackedSequence(file);
    ASSERT_EQ(seq.frames.size(), 5u);
    EXPECT_EQ(seq.images.geometry.dims, ivec3(6, 4, 1));
    for (int f = 0; f < 5; ++f) {
        SCOPED_TRACE(f);
        EXPECT_NEAR(seq.frames[f].timestampSeconds, times[f], 1e-9);
        const auto& px = *seq.images.frames[f];
        for (std::size_t i = 0; i < px.size(); ++i) ASSERT_EQ(px[i], std::byte(f * 40 + i));
        bool ok = false;
        const auto image = seq.transform(f, "Image", "Reference", &ok);
        ASSERT_TRUE(image);
        EXPECT_TRUE(ok);
        EXPECT_NEAR((*image)[3][0], -12.5, 1e-6);
        EXPECT_NEAR((*image)[0][0], 0.08, 1e-9);
        const auto& probe = seq.frames[f].transforms.at("ProbeToTracker");
        EXPECT_EQ(probe.ok, f != 2);  // the third frame's did not come
        if (f != 2) EXPECT_DOUBLE_EQ(probe.toFromFrom[3][0], 100.0 + f);
    }
    // A second recording to the same name is refused unless told to overwrite.
    EXPECT_THROW(io::TrackedSequenceRecorder(file, io::Overwrite::No), io::OutputError);
}

}  // namespace
}  // namespace phasecast
