// A corpus of broken files, generated from good ones: truncated and corrupted data and
// compressed streams, sizes that disagree with the data, absurd sizes, bad spacing, unknown
// types, missing data files, malformed or non-invertible transforms, broken XML and JSON.
// Every one must be refused with an InputError naming the file and a field, not a crash, a
// hang or a giant allocation (scripts/sanitize.sh runs this under ASan/UBSan).
#include "TestImages.h"

// GCC 12 warns when designated initializers leave members to their defaults, which is the point here.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

#include "io/AcdcInfo.h"
#include "io/InputError.h"
#include "io/nifti/NiftiWriter.h"
#include "io/scene/PhaseTransformList.h"
#include "io/tracked/PlusConfig.h"
#include "io/tracked/TrackedSequenceReader.h"
#include "io/VolumeReader.h"
#include "support/TestData.h"

#include <cstring>
#include <functional>

using namespace phasecast;
using namespace phasecast::test;

namespace {

struct Case {
    std::string name;
    std::filesystem::path file;
    std::function<void(const std::filesystem::path&)> read;
};

void readVolume(const std::filesystem::path& f) { io::readVolumeSequence(f); }
void readTracked(const std::filesystem::path& f) { io::readTrackedSequence(f); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto p = text.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) text.replace(p, from.size(), to);
    return text;
}

// Header text and data of a file written by the test writers, split at the data offset.
std::pair<std::string, std::string> split(const std::string& bytes, const std::string& afterLine) {
    const auto p = bytes.find(afterLine);
    const auto end = bytes.find('\n', p) + 1;
    return {bytes.substr(0, end), bytes.substr(end)};
}

std::vector<Case> corpus(const std::filesystem::path& dir) {
    std::vector<Case> cases;
    const auto add = [&](const std::string& name, const std::string& bytes, auto read) {
        const auto file = dir / name;
        writeBytes(file, bytes);
        cases.push_back({name, file, read});
    };
    const auto grid = markedGrid({6, 5, 4}, {0.5, 0.8, 2.0}, {1, 2, 3}, rotation(0.1, 0.2, 0.3), 2);

    // MetaImage.
    writeTestMetaImage(grid, dir / "good.mha");
    writeTestMetaImage(grid, dir / "goodz.mha", {.compressed = true});
    const auto [mh, md] = split(readBytes(dir / "good.mha"), "ElementDataFile");
    const auto [zh, zd] = split(readBytes(dir / "goodz.mha"), "ElementDataFile");
    add("mha-truncated.mha", mh + md.substr(0, md.size() / 2), readVolume);
    // Data longer than the header needs is read, with a note (tests/io/NiftiConventionsTest.cpp).
    add("mha-compressed-cut.mha", replaced(zh, "CompressedDataSize = " + std::to_string(zd.size()), "CompressedDataSize = " + std::to_string(zd.size() / 2)) + zd.substr(0, zd.size() / 2), readVolume);
    add("mha-compressed-cut-nosize.mha", replaced(zh, "CompressedDataSize = " + std::to_string(zd.size()) + "\n", "") + zd.substr(0, zd.size() / 2), readVolume);
    std::string corrupt = zd;
    for (std::size_t i = 2; i < corrupt.size(); i += 7) corrupt[i] = char(corrupt[i] ^ 0x5a);
    add("mha-compressed-corrupt.mha", zh + corrupt, readVolume);
    add("mha-compressed-size-beyond-file.mha", replaced(zh, "CompressedDataSize = " + std::to_string(zd.size()), "CompressedDataSize = 999999999") + zd, readVolume);
    add("mha-dims-disagree.mha", replaced(mh, "DimSize = 6 5 4 2", "DimSize = 6 5 5 2") + md, readVolume);
    add("mha-dims-terabytes.mha", replaced(mh, "DimSize = 6 5 4 2", "DimSize = 100000 100000 100000 2") + md, readVolume);
    add("mha-dims-terabytes-compressed.mha", replaced(zh, "DimSize = 6 5 4 2", "DimSize = 10000 10000 1000 2") + zd, readVolume);
    add("mha-dims-zero.mha", replaced(mh, "DimSize = 6 5 4 2", "DimSize = 6 0 4 2") + md, readVolume);
    add("mha-dims-negative.mha", replaced(mh, "DimSize = 6 5 4 2", "DimSize = 6 -5 4 2") + md, readVolume);
    add("mha-dims-count.mha", replaced(mh, "DimSize = 6 5 4 2", "DimSize = 6 5") + md, readVolume);
    add("mha-spacing-zero.mha", replaced(mh, "ElementSpacing = 0.5", "ElementSpacing = 0") + md, readVolume);
    add("mha-spacing-negative.mha", replaced(mh, "ElementSpacing = 0.5", "ElementSpacing = -0.5") + md, readVolume);
    add("mha-spacing-nan.mha", replaced(mh, "ElementSpacing = 0.5", "ElementSpacing = nan") + md, readVolume);
    add("mha-type-unknown.mha", replaced(mh, "MET_SHORT", "MET_QUATERNION") + md, readVolume);
    add("mha-ndims.mha", replaced(mh, "NDims = 4", "NDims = 7") + md, readVolume);
    add("mha-matrix-degenerate.mha", replaced(mh, "TransformMatrix =", "TransformMatrix = 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 #") + md, readVolume);
    add("mha-matrix-count.mha", replaced(mh, "TransformMatrix =", "TransformMatrix = 1 0 0 #") + md, readVolume);
    add("mha-no-data-line.mha", replaced(mh, "ElementDataFile = LOCAL\n", ""), readVolume);
    add("mha-missing-raw.mhd", replaced(mh, "ElementDataFile = LOCAL", "ElementDataFile = nowhere.raw"), readVolume);
    add("mha-empty.mha", "", readVolume);
    add("mha-binary.mha", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11) + md, readVolume);
    add("mha-channels.mha", replaced(mh, "ElementType", "ElementNumberOfChannels = 3\nElementType") + md, readVolume);

    // NRRD.
    writeTestNrrd(grid, dir / "good.nrrd");
    writeTestNrrd(grid, dir / "goodz.nrrd", {.gzip = true});
    const auto [nh, nd] = split(readBytes(dir / "good.nrrd"), "test key:=test value");
    const auto [gh, gd] = split(readBytes(dir / "goodz.nrrd"), "test key:=test value");
    add("nrrd-magic.nrrd", "NRRX0004\n" + nh.substr(9) + nd, readVolume);
    add("nrrd-truncated.nrrd", nh + nd.substr(0, nd.size() - 10), readVolume);
    add("nrrd-gzip-cut.nrrd", gh + gd.substr(0, gd.size() / 3), readVolume);
    std::string gcorrupt = gd;
    for (std::size_t i = 12; i < gcorrupt.size(); i += 5) gcorrupt[i] = char(~gcorrupt[i]);
    add("nrrd-gzip-corrupt.nrrd", gh + gcorrupt, readVolume);
    add("nrrd-sizes-terabytes.nrrd", replaced(nh, "sizes: 6 5 4 2", "sizes: 60000 50000 40000 2") + nd, readVolume);
    add("nrrd-sizes-zero.nrrd", replaced(nh, "sizes: 6 5 4 2", "sizes: 6 5 0 2") + nd, readVolume);
    add("nrrd-direction-zero.nrrd", replaced(nh, "space directions: (", "space directions: (0,0,0) (") + nd, readVolume);
    add("nrrd-direction-nan.nrrd", replaced(nh, "space directions: (", "space directions: (nan,") + nd, readVolume);
    add("nrrd-direction-count.nrrd", replaced(nh, " none\n", "\n") + nd, readVolume);
    add("nrrd-type.nrrd", replaced(nh, "type: short", "type: complex") + nd, readVolume);
    add("nrrd-encoding.nrrd", replaced(nh, "encoding: raw", "encoding: bzip2") + nd, readVolume);
    add("nrrd-kinds.nrrd", replaced(nh, "kinds: domain domain domain list", "kinds: domain domain") + nd, readVolume);
    add("nrrd-space.nrrd", replaced(nh, "space: left-posterior-superior", "space: scanner-xyz") + nd, readVolume);
    add("nrrd-no-end.nrrd", nh.substr(0, nh.size()), readVolume);
    add("nrrd-missing-data.nhdr", replaced(nh, "test key:=test value\n", "data file: absent.raw\n"), readVolume);
    add("nrrd-line.nrrd", replaced(nh, "endian: little", "endian little") + nd, readVolume);

    // VTK XML image data.
    writeTestVti(markedGrid({4, 3, 2}, {1, 1, 1}, {0, 0, 0}, dmat3(1.0)), dir / "good.vti");
    const std::string vti = readBytes(dir / "good.vti");
    add("vti-broken-xml.vti", vti.substr(0, vti.size() / 2), readVolume);
    add("vti-extent-absurd.vti", replaced(vti, "WholeExtent=\"0 3", "WholeExtent=\"0 2000000000"), readVolume);
    add("vti-not-xml.vti", "this is not xml at all", readVolume);

    // NIfTI.
    io::writeNifti(grid, dir / "good.nii");
    io::writeNifti(grid, dir / "goodz.nii.gz");
    const std::string nii = readBytes(dir / "good.nii"), niz = readBytes(dir / "goodz.nii.gz");
    add("nifti-truncated.nii", nii.substr(0, nii.size() - 100), readVolume);
    add("nifti-gz-cut.nii.gz", niz.substr(0, niz.size() / 2), readVolume);
    std::string absurd = nii;
    const short big = 32000;
    for (int i = 1; i <= 3; ++i) std::memcpy(absurd.data() + 40 + 2 * i, &big, 2);
    add("nifti-dims-absurd.nii", absurd, readVolume);
    std::string nanSpacing = nii;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(nanSpacing.data() + 80, &nan, 4);
    add("nifti-pixdim-nan.nii", nanSpacing, readVolume);
    std::string badType = nii;
    const short type = 1792;  // complex128
    std::memcpy(badType.data() + 70, &type, 2);
    add("nifti-datatype.nii", badType, readVolume);

    // PLUS sequences and configurations.
    const std::string plus = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 1\nKinds = domain domain list\nElementType = MET_UCHAR\n";
    add("plus-singular.igs.mha", plus + "Seq_Frame0000_ProbeToTrackerTransform = 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1\n"
                                        "Seq_Frame0000_ProbeToTrackerTransformStatus = OK\nElementDataFile = LOCAL\n" + std::string(4, '\0'), readTracked);
    add("plus-matrix-short.igs.mha", plus + "Seq_Frame0000_ProbeToTrackerTransform = 1 0 0 0 1 0\nElementDataFile = LOCAL\n" + std::string(4, '\0'), readTracked);
    add("plus-frame-number.igs.mha", plus + "Seq_Framexx_Timestamp = 1\nElementDataFile = LOCAL\n" + std::string(4, '\0'), readTracked);
    add("plus-name.igs.mha", plus + "Seq_Frame0000_ProbeTransform = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nElementDataFile = LOCAL\n" + std::string(4, '\0'), readTracked);
    add("plus-3d.igs.mha", replaced(mh, "ElementType", "Seq_Frame0000_Timestamp = 1\nElementType") + md, readTracked);
    const auto readConfig = [](const std::filesystem::path& f) { io::readPlusCoordinateDefinitions(f); };
    add("config-broken.xml", "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Image\"", readConfig);
    add("config-no-definitions.xml", "<PlusConfiguration version=\"2.0\"/>", readConfig);
    add("config-singular.xml", "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Image\" To=\"Probe\" "
                               "Matrix=\"1 0 0 0 1 0 0 0 0 0 0 0 0 0 0 1\"/></CoordinateDefinitions></PlusConfiguration>", readConfig);
    add("config-no-to.xml", "<PlusConfiguration><CoordinateDefinitions><Transform From=\"Image\" "
                            "Matrix=\"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\"/></CoordinateDefinitions></PlusConfiguration>", readConfig);

    // Per-phase transform lists and ACDC Info.cfg.
    const auto readList = [](const std::filesystem::path& f) { io::readPhaseTransformList(f); };
    add("phases-broken.json", "{\"format\": \"phasecast-phase-transforms\", \"version\": 1, \"transforms\": [", readList);
    add("phases-singular.json", R"({"format": "phasecast-phase-transforms", "version": 1, "transforms": [{"phase": 0, "referenceFromModality": [[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,1]]}]})", readList);
    add("phases-missing-itk.json", R"({"format": "phasecast-phase-transforms", "version": 1, "transforms": [{"phase": 0, "itk": "none.tfm"}]})", readList);
    const auto readInfo = [](const std::filesystem::path& f) { io::readAcdcInfo(f); };
    add("acdc-ed.cfg", "ED: one\nES: 5\nNbFrame: 20\n", readInfo);
    add("acdc-range.cfg", "ED: 1\nES: 50\nNbFrame: 20\n", readInfo);
    return cases;
}

}  // namespace

TEST(BadInput, EveryBrokenFileIsAnInputErrorNamingFileAndField) {
    const auto dir = scratchDir("bad-input-corpus");
    const auto cases = corpus(dir);
    EXPECT_GE(cases.size(), 60u);
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        try {
            c.read(c.file);
            ADD_FAILURE() << c.name << " was accepted";
        } catch (const io::InputError& e) {
            const std::string message = e.what();
            EXPECT_FALSE(e.field().empty()) << message;
            // It names the broken file (or, for a missing data file, the header that names it).
            EXPECT_NE(message.find(c.file.filename().string()), std::string::npos) << message;
        } catch (const std::exception& e) {
            ADD_FAILURE() << c.name << ": not an InputError: " << e.what();
        }
    }
}

TEST(BadInput, GoodFilesOfTheCorpusAreRead) {
    // The corpus is made from these: they must read, or the broken ones prove nothing.
    const auto dir = scratchDir("bad-input-good");
    corpus(dir);
    for (const char* good : {"good.mha", "goodz.mha", "good.nrrd", "goodz.nrrd", "good.vti", "good.nii", "goodz.nii.gz"}) {
        SCOPED_TRACE(good);
        EXPECT_NO_THROW(io::readVolumeSequence(dir / good));
    }
    EXPECT_EQ(io::readVolumeSequence(dir / "goodz.mha").frameCount(), 2u);
}
