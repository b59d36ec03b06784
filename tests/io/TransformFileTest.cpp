// Transform files: ITK (Affine, Euler3D, VersorRigid3D with centres), plain matrices, the
// per-phase list, and writing ITK files; directions checked on points with known images.
#include "TestImages.h"

#include "io/FramePhases.h"
#include "io/InputError.h"
#include "io/scene/ItkTransformFile.h"
#include "io/MatrixText.h"
#include "io/scene/PhaseTransformList.h"
#include "support/TestData.h"

#include <cmath>

using namespace phasecast;
using namespace phasecast::test;

namespace {
void expectPoint(const dmat4& m, const dvec3& p, const dvec3& expected) {
    const dvec3 got = transformPoint(m, p);
    EXPECT_LT(glm::distance(got, expected), 1e-9) << got.x << " " << got.y << " " << got.z;
}
const std::string Head = "#Insight Transform File V1.0\n#Transform 0\n";
}  // namespace

TEST(ItkTransform, AffineWithCentreMapsFixedToMoving) {
    // x' = M (x - c) + c + t with M = diag(2,1,1), c = (1,0,0), t = (0,5,0).
    const auto t = io::parseItkTransform(Head + "Transform: AffineTransform_double_3_3\nParameters: 2 0 0 0 1 0 0 0 1 0 5 0\n"
                                                "FixedParameters: 1 0 0\n", "a.tfm");
    expectPoint(t.movingFromFixed, dvec3(1, 0, 0), dvec3(1, 5, 0));
    expectPoint(t.movingFromFixed, dvec3(2, 0, 0), dvec3(3, 5, 0));
    expectPoint(t.fixedFromMoving(), dvec3(3, 5, 0), dvec3(2, 0, 0));
}

TEST(ItkTransform, Euler3DRotatesAboutItsCentre) {
    // 90 degrees about z around (10,0,0): (11,0,0) -> (10,1,0); the centre stays.
    const auto t = io::parseItkTransform(Head + "Transform: Euler3DTransform_double_3_3\nParameters: 0 0 1.5707963267948966 0 0 0\n"
                                                "FixedParameters: 10 0 0 0\n", "e.tfm");
    expectPoint(t.movingFromFixed, dvec3(10, 0, 0), dvec3(10, 0, 0));
    expectPoint(t.movingFromFixed, dvec3(11, 0, 0), dvec3(10, 1, 0));
    // ZXY order (ITK's default): rotate y first, then x, then z.
    const auto u = io::parseItkTransform(Head + "Transform: Euler3DTransform_double_3_3\nParameters: 1.5707963267948966 1.5707963267948966 0 0 0 0\n"
                                                "FixedParameters: 0 0 0\n", "e.tfm");
    // y-rotation takes x to -z, then x-rotation takes -z to y.
    EXPECT_LT(glm::distance(transformPoint(u.movingFromFixed, dvec3(1, 0, 0)), dvec3(0, 1, 0)), 1e-9);
}

TEST(ItkTransform, VersorRigidMatchesAxisAngle) {
    // Versor of 90 degrees about x: (sin 45, 0, 0); translation (1,2,3).
    const auto t = io::parseItkTransform(Head + "Transform: VersorRigid3DTransform_double_3_3\nParameters: 0.7071067811865476 0 0 1 2 3\n"
                                                "FixedParameters: 0 0 0\n", "v.tfm");
    EXPECT_LT(glm::distance(transformPoint(t.movingFromFixed, dvec3(0, 1, 0)), dvec3(1, 2, 4)), 1e-9);
}

TEST(ItkTransform, WrittenFileReadsBackExactly) {
    const auto dir = scratchDir("itk-write");
    dmat4 m = glm::translate(dmat4(1.0), dvec3(1.25, -3.5, 7)) * dmat4(rotation(0.2, 0.4, -0.3)) * glm::scale(dmat4(1.0), dvec3(1.1, 0.9, 1.3));
    io::writeItkTransform(m, dir / "out.tfm", io::Overwrite::No);
    const auto back = io::readItkTransform(dir / "out.tfm");
    EXPECT_EQ(back.type, "AffineTransform_double_3_3");
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_DOUBLE_EQ(back.movingFromFixed[c][r], m[c][r]);
    EXPECT_THROW(io::writeItkTransform(m, dir / "out.tfm", io::Overwrite::No), io::OutputError);  // never replaced silently
    EXPECT_THROW(io::writeItkTransform(dmat4(0.0), dir / "zero.tfm", io::Overwrite::Yes), io::InputError);
    EXPECT_FALSE(std::filesystem::exists(dir / "zero.tfm"));
}

TEST(ItkTransform, MalformedAndNonInvertibleAreInputErrors) {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"Parameters", Head + "Transform: AffineTransform_double_3_3\nParameters: 1 0 0 0 1 0 0 0\nFixedParameters: 0 0 0\n"},
        {"Parameters", Head + "Transform: AffineTransform_double_3_3\nParameters: 0 0 0 0 0 0 0 0 0 1 2 3\nFixedParameters: 0 0 0\n"},
        {"Parameters", Head + "Transform: AffineTransform_double_3_3\nParameters: 1 0 0 0 1 0 0 0 nan 0 0 0\n"},
        {"Transform", Head + "Transform: BSplineTransform_double_3_3\nParameters: 1\n"},
        {"Transform", Head + "Parameters: 1 0 0 0 1 0 0 0 1 0 0 0\n"},
        {"Parameters", Head + "Transform: VersorRigid3DTransform_double_3_3\nParameters: 1 1 0 0 0 0\nFixedParameters: 0 0 0\n"},
        {"FixedParameters", Head + "Transform: Euler3DTransform_double_3_3\nParameters: 0 0 0 0 0 0\nFixedParameters: 1 2\n"},
    };
    for (const auto& [field, text] : bad) {
        try {
            io::parseItkTransform(text, "bad.tfm");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const io::InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    }
}

TEST(MatrixFile, RowMajorWithCommentsAndChecks) {
    const auto dir = scratchDir("matrix-file");
    writeBytes(dir / "m.txt", "# referenceFromModality\n1 0 0 10\n0 0 -1 20, 0 1 0 30\n0 0 0 1 # last row\n");
    const dmat4 m = io::readMatrixFile(dir / "m.txt");
    expectPoint(m, dvec3(0, 1, 0), dvec3(10, 20, 31));
    EXPECT_LT(glm::length(dvec3(io::parseMatrix4(io::formatMatrix4(m), "x", "m")[3]) - dvec3(10, 20, 30)), 1e-12);
    writeBytes(dir / "projective.txt", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1\n");
    EXPECT_THROW(io::readMatrixFile(dir / "projective.txt"), io::InputError);
    writeBytes(dir / "short.txt", "1 0 0 0 0 1 0 0\n");
    EXPECT_THROW(io::readMatrixFile(dir / "short.txt"), io::InputError);
}

TEST(PhaseTransformList, ReadsMatricesAndItkFilesIntoARegistration) {
    const auto dir = scratchDir("phase-list");
    // ITK: movingFromFixed translates by +4 in x; as referenceFromModality it is -4.
    writeBytes(dir / "half.tfm", Head + "Transform: AffineTransform_double_3_3\nParameters: 1 0 0 0 1 0 0 0 1 4 0 0\nFixedParameters: 0 0 0\n");
    writeBytes(dir / "list.json", R"({"format": "phasecast-phase-transforms", "version": 1, "transforms": [
        {"phase": 0.0, "referenceFromModality": [[1,0,0,2],[0,1,0,0],[0,0,1,0],[0,0,0,1]]},
        {"phase": 0.5, "itk": "half.tfm"}]})");
    const auto reg = io::readPhaseTransformList(dir / "list.json");
    ASSERT_EQ(reg.phases.size(), 2u);
    expectPoint(reg.referenceFromModality[0], dvec3(0.0), dvec3(2, 0, 0));
    expectPoint(reg.referenceFromModality[1], dvec3(0.0), dvec3(-4, 0, 0));
    io::writePhaseTransformList(reg, dir / "again.json", io::Overwrite::No);
    const auto again = io::readPhaseTransformList(dir / "again.json");
    expectPoint(again.referenceFromModality[1], dvec3(0.0), dvec3(-4, 0, 0));
    writeBytes(dir / "unordered.json", R"({"format": "phasecast-phase-transforms", "version": 1, "transforms": [
        {"phase": 0.5, "itk": "half.tfm"}, {"phase": 0.2, "itk": "half.tfm"}]})");
    try {
        io::readPhaseTransformList(dir / "unordered.json");
        ADD_FAILURE();
    } catch (const io::InputError& e) {
        EXPECT_EQ(e.field(), "transforms[1].phase");
    }
}

TEST(FramePhases, HeartRateAndRPeaks) {
    const std::vector<double> t = {10.0, 10.25, 10.5, 11.0, 11.1};
    const auto hr = io::phasesFromHeartRate(t, 60.0);
    EXPECT_NEAR(hr[1], 0.25, 1e-12);
    EXPECT_NEAR(hr[3], 0.0, 1e-12);  // one full cycle later
    const auto rp = io::phasesFromRPeaks(t, {9.9, 10.9, 11.9});
    EXPECT_NEAR(rp[0], 0.1, 1e-12);
    EXPECT_NEAR(rp[3], 0.1, 1e-12);
    EXPECT_NEAR(rp[4], 0.2, 1e-12);
    const auto before = io::phasesFromRPeaks({9.4}, {9.9, 10.9});  // extended backwards
    EXPECT_NEAR(before[0], 0.5, 1e-12);
    for (double p : hr) EXPECT_TRUE(p >= 0.0 && p < 1.0);
    const auto dir = scratchDir("rpeaks");
    writeBytes(dir / "r.txt", "# R peaks (s)\n9.9\n10.9, 11.9\n");
    EXPECT_EQ(io::readRPeakTimes(dir / "r.txt").size(), 3u);
    writeBytes(dir / "down.txt", "2 1\n");
    EXPECT_THROW(io::readRPeakTimes(dir / "down.txt"), io::InputError);
}
