// Multi-frame DICOM objects whose frames are slices: an enhanced MR cine written here with GDCM
// (shared and per-frame functional groups, two slice positions x 5 phases, frames stored out
// of order) must read as 4D with its positions and trigger times; an enhanced volume, frames
// ordered by Temporal Position Index, and a classic multi-frame with a Grid Frame Offset Vector
// read as volumes; inconsistent ones are refused naming the tag.
#include "DicomFixtures.h"

#include "io/InputError.h"
#include "io/dicom/DicomPreflight.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <gdcmReader.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

using namespace phasecast;
using namespace phasecast::test;

namespace {

// Pixel value of slice s, phase p, pixel i: recognisable after any reordering.
std::int16_t marker(int slice, int phase, int pixel) { return std::int16_t(1000 * slice + 100 * phase + pixel); }

EnhancedMr cine(int slices, int phases, bool triggers) {
    EnhancedMr m;
    m.rowDirection = glm::normalize(dvec3(1.0, 0.2, 0.0));
    m.columnDirection = glm::normalize(glm::cross(dvec3(0.0, 0.0, 1.0), m.rowDirection));
    m.pixelSpacing = {1.4, 1.6};
    m.rrIntervalMs = 800.0;
    const dvec3 normal = glm::cross(m.rowDirection, m.columnDirection);
    // Stored phase-major with the slices in reverse order: the reader must sort both.
    for (int p = 0; p < phases; ++p)
        for (int s = slices - 1; s >= 0; --s) {
            EnhancedFrame f;
            f.position = dvec3(-30.0, 12.0, 5.0) + normal * (7.5 * s);
            if (triggers) f.triggerDelayMs = 160.0 * p + 3.0 * s;  // each slice its own breath-hold
            f.temporalIndex = unsigned(p + 1);
            f.dimensionIndex = {unsigned(s + 1), unsigned(p + 1)};
            for (int i = 0; i < m.columns * m.rows; ++i) f.pixels.push_back(marker(s, p, i));
            m.frames.push_back(f);
        }
    return m;
}

void expectVoxels(const fusion::VolumeSequence& seq, int slices, int phases) {
    const std::size_t plane = std::size_t(seq.geometry.dims.x) * seq.geometry.dims.y;
    for (int p = 0; p < phases; ++p)
        for (int s = 0; s < slices; ++s)
            for (std::size_t i : {std::size_t(0), plane - 1})
                ASSERT_EQ(seq.value(std::size_t(p), std::size_t(s) * plane + i), marker(s, p, int(i))) << "slice " << s << " phase " << p;
}

void expectRefused(const std::filesystem::path& file, const std::string& fieldStart) {
    try {
        io::readVolumeSequence(file);
        ADD_FAILURE() << file << " was accepted";
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field().rfind(fieldStart, 0), 0u) << e.what();
    }
}

}  // namespace

TEST(DicomMultiFrame, EnhancedMrCineIsFourDWithPositionsAndTriggerTimes) {
    const auto dir = scratchDir("dicom-enhanced-cine");
    const EnhancedMr m = cine(2, 5, true);
    writeEnhancedMr(m, dir / "cine.dcm");
    const auto seq = io::readVolumeSequence(dir / "cine.dcm");
    EXPECT_EQ(seq.geometry.dims, ivec3(6, 5, 2));
    ASSERT_EQ(seq.frameCount(), 5u);
    const dvec3 normal = glm::cross(m.rowDirection, m.columnDirection);
    EXPECT_LT(glm::distance(seq.geometry.origin, dvec3(-30.0, 12.0, 5.0)), 1e-6);
    EXPECT_LT(glm::distance(seq.geometry.direction[0], m.rowDirection), 1e-6);
    EXPECT_LT(glm::distance(seq.geometry.direction[1], m.columnDirection), 1e-6);
    EXPECT_LT(glm::distance(seq.geometry.direction[2], normal), 1e-6);
    EXPECT_NEAR(seq.geometry.spacing.x, 1.4, 1e-9);
    EXPECT_NEAR(seq.geometry.spacing.y, 1.6, 1e-9);
    EXPECT_NEAR(seq.geometry.spacing.z, 7.5, 1e-6);  // the pitch of the positions, not Slice Thickness (8)
    EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::TriggerTime);
    for (int p = 0; p < 5; ++p) EXPECT_NEAR(seq.framePhases[std::size_t(p)], (160.0 * p + 1.5) / 800.0, 1e-9) << "phase " << p;
    EXPECT_NEAR(seq.frameTimeMs, 160.0, 1e-9);
    EXPECT_DOUBLE_EQ(seq.cycleMs, 800.0);  // R-R Interval Time Nominal
    EXPECT_FALSE(seq.cycleAssumed);
    expectVoxels(seq, 2, 5);
    EXPECT_EQ(seq.readReport.sopClassUid, "1.2.840.10008.5.1.4.1.1.4.1");
    EXPECT_NE(seq.readReport.path.find("2 slice(s) x 5 phase(s), phases by trigger delay"), std::string::npos) << seq.readReport.path;
}

TEST(DicomMultiFrame, EnhancedVolumeAndTemporalIndexOrdering) {
    const auto dir = scratchDir("dicom-enhanced-volume");
    writeEnhancedMr(cine(4, 1, false), dir / "volume.dcm");
    const auto volume = io::readVolumeSequence(dir / "volume.dcm");
    EXPECT_EQ(volume.geometry.dims, ivec3(6, 5, 4));
    EXPECT_EQ(volume.frameCount(), 1u);
    expectVoxels(volume, 4, 1);

    writeEnhancedMr(cine(3, 4, false), dir / "temporal.dcm");
    const auto timed = io::readVolumeSequence(dir / "temporal.dcm");
    EXPECT_EQ(timed.geometry.dims.z, 3);
    ASSERT_EQ(timed.frameCount(), 4u);
    EXPECT_EQ(timed.phaseSource, fusion::PhaseSource::EvenlySpaced);
    expectVoxels(timed, 3, 4);
    EXPECT_NE(timed.readReport.path.find("temporal position index"), std::string::npos) << timed.readReport.path;

    // Dimension Index Values alone (slice, phase) order the phases when nothing else does.
    EnhancedMr byDimension = cine(2, 3, false);
    for (auto& f : byDimension.frames) f.temporalIndex.reset();
    std::swap(byDimension.frames[0], byDimension.frames[4]);
    writeEnhancedMr(byDimension, dir / "dimension.dcm");
    const auto dimensioned = io::readVolumeSequence(dir / "dimension.dcm");
    ASSERT_EQ(dimensioned.frameCount(), 3u);
    expectVoxels(dimensioned, 2, 3);
}

TEST(DicomMultiFrame, EnhancedUltrasoundVolumeByItsVolumeMacros) {
    const auto dir = scratchDir("dicom-enhanced-us-volume");
    EnhancedMr m = cine(3, 2, true);
    m.volumeMacros = true;
    writeEnhancedMr(m, dir / "us.dcm");
    const auto seq = io::readVolumeSequence(dir / "us.dcm");
    EXPECT_EQ(seq.geometry.dims, ivec3(6, 5, 3));
    ASSERT_EQ(seq.frameCount(), 2u);
    EXPECT_LT(glm::distance(seq.geometry.origin, dvec3(-30.0, 12.0, 5.0)), 1e-9);
    EXPECT_LT(glm::distance(seq.geometry.direction[0], m.rowDirection), 1e-9);
    EXPECT_NEAR(seq.geometry.spacing.z, 7.5, 1e-9);
    expectVoxels(seq, 3, 2);
    EXPECT_EQ(seq.readReport.sopClassUid, "1.2.840.10008.5.1.4.1.1.6.2");
    ASSERT_EQ(seq.readReport.notes.size(), 1u);
    EXPECT_NE(seq.readReport.notes[0].find("Volume Frame of Reference"), std::string::npos);
}

TEST(DicomMultiFrame, InconsistentEnhancedObjectsAreRefused) {
    const auto dir = scratchDir("dicom-enhanced-bad");
    EnhancedMr missing = cine(2, 3, true);
    missing.frames.pop_back();  // one position holds 2 frames, the other 3
    writeEnhancedMr(missing, dir / "missing.dcm");
    expectRefused(dir / "missing.dcm", "(5200,9230)");

    EnhancedMr duplicate = cine(2, 3, true);
    duplicate.frames[2].triggerDelayMs = duplicate.frames[0].triggerDelayMs;  // same slice, same trigger
    writeEnhancedMr(duplicate, dir / "duplicate.dcm");
    expectRefused(dir / "duplicate.dcm", "(5200,9230)");

    // Number of Frames that disagrees with the per-frame items.
    writeEnhancedMr(cine(2, 2, true), dir / "count.dcm");
    {
        gdcm::Reader reader;
        reader.SetFileName((dir / "count.dcm").string().c_str());
        ASSERT_TRUE(reader.Read());
        reader.GetFile().GetDataSet().Replace(gdcm::Attribute<0x0028, 0x0008>{3}.GetAsDataElement());
        gdcm::Writer writer;
        writer.SetFile(reader.GetFile());
        writer.SetFileName((dir / "count.dcm").string().c_str());
        ASSERT_TRUE(writer.Write());
    }
    expectRefused(dir / "count.dcm", "(5200,9230)");

    EnhancedMr gap = cine(4, 1, false);
    gap.frames[1].position += glm::cross(gap.rowDirection, gap.columnDirection) * 3.0;  // uneven pitch
    writeEnhancedMr(gap, dir / "gap.dcm");
    expectRefused(dir / "gap.dcm", "(0020,0032)");
}

TEST(DicomMultiFrame, EmptyPerFrameFunctionalGroupsAreRefusedNotReadAsACineAtTheOrigin) {
    // Issue 24: per-frame groups with nothing in them (or none at all) place no frame; they were
    // read as a cine at the origin without a word.
    const auto dir = scratchDir("dicom-enhanced-empty");
    for (const std::size_t items : {std::size_t(4), std::size_t(0)}) {
        SCOPED_TRACE(std::to_string(items) + " items");
        const auto file = dir / ("empty-" + std::to_string(items) + ".dcm");
        writeEnhancedMr(cine(2, 2, true), file);
        gdcm::Reader reader;
        reader.SetFileName(file.string().c_str());
        ASSERT_TRUE(reader.Read());
        reader.GetFile().GetDataSet().Replace(detail::sequenceOf(gdcm::Tag(0x5200, 0x9230), std::vector<gdcm::DataSet>(items)));
        gdcm::Writer writer;
        writer.SetFile(reader.GetFile());
        writer.SetFileName(file.string().c_str());
        ASSERT_TRUE(writer.Write());
        expectRefused(file, "(5200,9230)");
    }
}

TEST(DicomMultiFrame, ClassicMultiFrameWithGridFrameOffsetsIsAVolume) {
    const auto dir = scratchDir("dicom-grid-offsets");
    MrSlice s;
    s.position = dvec3(10.0, -20.0, 30.0);
    for (int i = 0; i < s.columns * s.rows; ++i) s.pixels.push_back(0);
    writeMrSlice(s, dir / "single.dcm");
    gdcm::Reader reader;
    reader.SetFileName((dir / "single.dcm").string().c_str());
    ASSERT_TRUE(reader.Read());
    gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    // Frames stored top slice first: offsets 0, -4, -8 (relative to Image Position, along the normal).
    ds.Replace(gdcm::Attribute<0x0028, 0x0008>{3}.GetAsDataElement());
    gdcm::DataElement offsets(gdcm::Tag(0x3004, 0x000c));
    offsets.SetVR(gdcm::VR::DS);
    offsets.SetByteValue("0\\-4\\-8 ", 7);
    ds.Replace(offsets);
    std::vector<std::int16_t> pixels;
    for (int f = 0; f < 3; ++f)
        for (int i = 0; i < s.columns * s.rows; ++i) pixels.push_back(marker(2 - f, 0, i));  // slice 2 - f
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetVR(gdcm::VR::OW);
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), std::uint32_t(pixels.size() * 2));
    ds.Replace(pixelData);
    gdcm::Writer writer;
    writer.SetFile(reader.GetFile());
    writer.SetFileName((dir / "grid.dcm").string().c_str());
    ASSERT_TRUE(writer.Write());

    const auto seq = io::readVolumeSequence(dir / "grid.dcm");
    EXPECT_EQ(seq.geometry.dims, ivec3(6, 5, 3));
    EXPECT_EQ(seq.frameCount(), 1u);
    EXPECT_LT(glm::distance(seq.geometry.origin, dvec3(10.0, -20.0, 22.0)), 1e-9);  // the lowest slice
    EXPECT_NEAR(seq.geometry.spacing.z, 4.0, 1e-9);
    expectVoxels(seq, 3, 1);
    EXPECT_NE(seq.readReport.path.find("Grid Frame Offset Vector"), std::string::npos) << seq.readReport.path;
}

namespace {

// One enhanced file per slice position (each a cine of that slice) or per phase (each a volume).
void writeSplitCine(const std::filesystem::path& dir, int slices, int phases, bool perSlice) {
    const EnhancedMr whole = cine(slices, phases, true);
    const int files = perSlice ? slices : phases;
    for (int k = 0; k < files; ++k) {
        EnhancedMr part = whole;
        part.frames.clear();
        for (int p = 0; p < phases; ++p)
            for (int s = slices - 1; s >= 0; --s)
                if ((perSlice ? s : p) == k) part.frames.push_back(whole.frames[std::size_t(p * slices + (slices - 1 - s))]);
        writeEnhancedMr(part, dir / ("part" + std::to_string(files - k) + ".dcm"));  // names in no useful order
    }
}

}  // namespace

TEST(DicomMultiFrame, SeveralEnhancedFilesOfOneSeriesFolder) {
    for (const bool perSlice : {true, false}) {
        SCOPED_TRACE(perSlice ? "one file per slice" : "one file per phase");
        const auto dir = scratchDir(perSlice ? "dicom-enhanced-per-slice" : "dicom-enhanced-per-phase");
        writeSplitCine(dir, 3, 4, perSlice);
        const auto seq = io::readVolumeSequence(dir);
        EXPECT_EQ(seq.geometry.dims, ivec3(6, 5, 3));
        ASSERT_EQ(seq.frameCount(), 4u);
        EXPECT_EQ(seq.phaseSource, fusion::PhaseSource::TriggerTime);
        EXPECT_NEAR(seq.framePhases[3], (480.0 + 3.0) / 800.0, 1e-9);
        expectVoxels(seq, 3, 4);
        EXPECT_NE(seq.readReport.path.find(perSlice ? "3 multi-frame files" : "4 multi-frame files"), std::string::npos) << seq.readReport.path;
    }
}

namespace {

// A DICOMDIR whose IMAGE records reference `files` (path components), under one SERIES record
// per entry of `series`.
void writeDicomDir(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::vector<std::string>>>& series) {
    using detail::sequenceOf;
    using detail::with;
    gdcm::Writer writer;
    gdcm::File& f = writer.GetFile();
    f.GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = f.GetDataSet();
    ds.Replace(gdcm::Attribute<0x0008, 0x0016>{"1.2.840.10008.1.3.10"}.GetAsDataElement());  // Media Storage Directory
    gdcm::UIDGenerator uid;
    ds.Replace(gdcm::Attribute<0x0008, 0x0018>{uid.Generate()}.GetAsDataElement());  // GDCM builds the file meta from these
    std::vector<gdcm::DataSet> records;
    records.push_back(with(gdcm::DataSet(), gdcm::Attribute<0x0004, 0x1430>{"PATIENT"}));
    records.push_back(with(gdcm::DataSet(), gdcm::Attribute<0x0004, 0x1430>{"STUDY"}));
    for (const auto& [uid, ids] : series) {
        records.push_back(with(with(gdcm::DataSet(), gdcm::Attribute<0x0004, 0x1430>{"SERIES"}), gdcm::Attribute<0x0020, 0x000e>{uid.c_str()}));
        for (const std::string& id : ids) {
            gdcm::DataSet image = with(gdcm::DataSet(), gdcm::Attribute<0x0004, 0x1430>{"IMAGE"});
            gdcm::DataElement ref(gdcm::Tag(0x0004, 0x1500));
            ref.SetVR(gdcm::VR::CS);
            const std::string padded = id.size() % 2 ? id + " " : id;
            ref.SetByteValue(padded.data(), std::uint32_t(padded.size()));
            image.Replace(ref);
            records.push_back(image);
        }
    }
    ds.Replace(sequenceOf(gdcm::Tag(0x0004, 0x1220), records));
    writer.SetFileName(file.string().c_str());
    if (!writer.Write()) throw std::runtime_error("could not write " + file.string());
}

}  // namespace

TEST(DicomMultiFrame, DicomDirReadsItsSeries) {
    const auto dir = scratchDir("dicom-dir");
    std::filesystem::create_directories(dir / "IMAGES" / "S1");
    std::vector<std::string> ids;
    for (int z = 0; z < 3; ++z) {
        MrSlice s;
        s.position = dvec3(0.0, 0.0, 5.0 * (2 - z));
        s.instanceNumber = z + 1;
        for (int i = 0; i < s.columns * s.rows; ++i) s.pixels.push_back(marker(2 - z, 0, i));
        writeMrSlice(s, dir / "IMAGES" / "S1" / ("IM" + std::to_string(z)));
        ids.push_back("IMAGES\\S1\\IM" + std::to_string(z));
    }
    writeDicomDir(dir / "DICOMDIR", {{"1.2.826.0.1.3680043.2.1125.99.1", ids}});
    for (const auto& input : {dir / "DICOMDIR", dir}) {  // the file, or the folder that holds it
        SCOPED_TRACE(input.string());
        const auto seq = io::readVolumeSequence(input);
        EXPECT_EQ(seq.geometry.dims, ivec3(6, 5, 3));
        EXPECT_NEAR(seq.geometry.spacing.z, 5.0, 1e-9);
        expectVoxels(seq, 3, 1);
        EXPECT_EQ(seq.readReport.path.rfind("DICOMDIR (3 files)", 0), 0u) << seq.readReport.path;
    }

    std::filesystem::create_directories(dir / "escape");
    writeDicomDir(dir / "escape" / "DICOMDIR", {{"1.2.3", {"..\\IMAGES\\S1\\IM0"}}});
    expectRefused(dir / "escape" / "DICOMDIR", "(0004,1500)");
    // The detached-data rule of every header (io/InputFiles.h): a name below the folder that is a
    // link leading out of it is refused too, and so is one that is not a regular file.
    std::filesystem::create_directories(dir / "linked");
    std::filesystem::create_symlink(dir / "IMAGES" / "S1" / "IM0", dir / "linked" / "IM0");
    writeDicomDir(dir / "linked" / "DICOMDIR", {{"1.2.3", {"IM0"}}});
    expectRefused(dir / "linked" / "DICOMDIR", "(0004,1500)");
    std::filesystem::create_directories(dir / "folder" / "IM0");
    writeDicomDir(dir / "folder" / "DICOMDIR", {{"1.2.3", {"IM0"}}});
    expectRefused(dir / "folder" / "DICOMDIR", "(0004,1500)");
    std::filesystem::create_directories(dir / "two");
    writeDicomDir(dir / "two" / "DICOMDIR", {{"1.2.3", {"A"}}, {"1.2.4", {"B"}}});
    expectRefused(dir / "two" / "DICOMDIR", "(0020,000E)");

    // Issue 24: a NUL inside a file ID was cut there ("IM0\0X" opened IM0); it is refused.
    std::filesystem::create_directories(dir / "nul");
    std::filesystem::copy_file(dir / "IMAGES" / "S1" / "IM0", dir / "nul" / "IM0");
    writeDicomDir(dir / "nul" / "DICOMDIR", {{"1.2.3", {std::string("IM0\0X", 5)}}});
    expectRefused(dir / "nul" / "DICOMDIR", "(0004,1500)");
}

TEST(DicomMultiFrame, DicomDirRecordsAreBoundedBeforeGdcmReadsThem) {
    // Issue 24: 100 000 records took 28 s and 275 MB before the refusal. The walk before GDCM
    // counts them and stops at the bound.
    const auto dir = scratchDir("dicom-dir-records");
    std::vector<std::string> ids(io::MaxDicomDirRecords, "IM0");  // with PATIENT, STUDY, SERIES: over the bound
    writeDicomDir(dir / "DICOMDIR", {{"1.2.3", ids}});
    expectRefused(dir / "DICOMDIR", "(0004,1220)");
}

// Found by fuzz_DicomDir: an element whose value runs past the end of its directory record (an
// item of defined length) — within the file, so the file-size bound passed it. GDCM then read a
// length from the wrong bytes and allocated over 1 GiB. The walk before GDCM bounds every value
// by its item, and every item by its sequence.
TEST(DicomMultiFrame, AValueRunningPastItsRecordIsRefusedBeforeGdcmReadsIt) {
    const auto dir = scratchDir("dicom-dir-overrun");
    auto el = [](std::uint16_t g, std::uint16_t e, const char* vr, std::string v) {
        if (v.size() % 2) v += ' ';
        std::string out;
        for (std::uint16_t x : {g, e}) out += {char(x & 0xff), char(x >> 8)};
        out += vr;
        const bool longForm = std::string(vr) == "SQ";
        if (longForm) out += std::string(2, '\0');
        const std::uint32_t n = std::uint32_t(v.size());
        out += {char(n & 0xff), char(n >> 8 & 0xff)};
        if (longForm) out += {char(n >> 16 & 0xff), char(n >> 24)};
        return out + v;
    };
    auto item = [](const std::string& body, std::uint32_t claimed) {
        std::string out = {char(0xfe), char(0xff), char(0x00), char(0xe0)};
        for (int i = 0; i < 4; ++i) out += char(claimed >> (8 * i) & 0xff);
        return out + body;
    };
    const std::string meta = el(0x0002, 0x0002, "UI", std::string("1.2.840.10008.1.3.10\0", 21)) +
                             el(0x0002, 0x0010, "UI", std::string("1.2.840.10008.1.2.1\0", 20));
    std::string groupLength = el(0x0002, 0x0000, "UL", std::string(4, '\0'));
    const std::uint32_t metaSize = std::uint32_t(meta.size());
    for (int i = 0; i < 4; ++i) groupLength[8 + i] = char(metaSize >> (8 * i) & 0xff);
    // The record claims 12 bytes; its Record Type's value (8 bytes) runs 4 bytes past them,
    // into the next record.
    const std::string recordType = el(0x0004, 0x1430, "CS", "IMAGE   ");
    std::string records = item(recordType, std::uint32_t(recordType.size() - 4)) + item(el(0x0004, 0x1430, "CS", "PATIENT"), 16);
    const std::string file = std::string(128, '\0') + "DICM" + groupLength + meta + el(0x0004, 0x1220, "SQ", records);
    std::ofstream(dir / "DICOMDIR", std::ios::binary) << file;
    try {
        io::preflightDicom(dir / "DICOMDIR");
        FAIL() << "a value past the end of its item was not refused";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("its item ends after 4"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("(0004,1430)"), std::string::npos) << e.what();
    }
    expectRefused(dir / "DICOMDIR", "(0004,1430)");
}
