// `phasecast register` end to end: a plane cine simulated from an ACDC MR at a known oblique
// pose (`simulate-us --poses`), started 6 mm and 5 degrees off through --init, comes back to
// the truth within 1 mm and 1 degree for each phase asked; the ITK files, the phase list and
// the updated scene all say so; bad input exits with 3 and names what was wrong.
#include "scene/SceneTestFiles.h"
#include "support/RunCommand.h"
#include "support/TestData.h"

#include "fusion/registration/PhaseRegistration.h"
#include "fusion/registration/SimulatedTrials.h"
#include "io/scene/ItkTransformFile.h"
#include "io/scene/PhaseTransformList.h"
#include "io/scene/PlanePosesFile.h"
#include "io/scene/SceneFile.h"
#include "io/scene/SlicerMarkups.h"
#include "io/VolumeReader.h"

#include <nlohmann/json.hpp>

#include <fstream>

using namespace phasecast;
using test::quoted;

TEST(RegisterCommand, RecoversASimulatedObliquePlanePerPhaseAndWritesTransformsAndScene) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient030/patient030_4d.nii.gz");
    const auto dir = test::scratchDir("register");
    const auto mrFile = test::dataDir() / "mr-4d-acdc/patient030/patient030_4d.nii.gz";
    const fusion::VolumeSequence mr = io::readVolumeSequence(mrFile);
    const fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1);
    io::writePlanePoses({{"oblique", sim.pose, sim.sector}}, dir / "poses.json");
    const auto simulated = test::runPhasecast("simulate-us " + quoted(mrFile.string()) + " --out " + quoted((dir / "sim").string()) +
                                              " --poses " + quoted((dir / "poses.json").string()));
    ASSERT_EQ(simulated.exitCode, 0) << simulated.output;

    // The start: the truth (identity) moved 6 mm and rotated 5 degrees about the plane centre.
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 6.0;
    offset.minDegrees = offset.maxDegrees = 5.0;
    const dvec3 centre = sim.pose.pixelCentre(sim.pose.size.x / 2, sim.pose.size.y / 2);
    const dmat4 start = fusion::randomRigidOffset(3, centre, offset);
    io::writeItkTransform(glm::inverse(start), dir / "init.tfm", io::Overwrite::Yes);

    const auto scene = dir / "sim" / "scene.json";
    const auto r = test::runPhasecast("register " + quoted(scene.string()) + " --moving oblique --phases 0,9 --init " +
                                      quoted((dir / "init.tfm").string()) + " --out " + quoted((dir / "T.tfm").string()) +
                                      " --metric nmi --json --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    ASSERT_EQ(j["phases"].size(), 2u);
    // Points of the fan, in the plane's own world (where the simulation put them).
    std::vector<dvec3> fan;
    for (int y = 0; y < sim.pose.size.y; y += 8)
        for (int x = 0; x < sim.pose.size.x; x += 8)
            if (sim.sector.contains(sim.pose, x, y)) fan.push_back(sim.pose.pixelCentre(x, y));
    for (const auto& phase : j["phases"]) {
        EXPECT_GT(phase["metricAfter"].get<double>(), phase["metricBefore"].get<double>());
        const io::ItkTransform t = io::readItkTransform(phase["transform"].get<std::string>());
        const fusion::PoseDifference e = fusion::poseDifference(t.fixedFromMoving(), dmat4(1.0), fan);
        EXPECT_LT(e.rmsMm, 1.0) << "key " << phase["key"];
        EXPECT_LT(e.degrees, 1.0) << "key " << phase["key"];
    }
    // The first key moved by about the start offset; the second started from the first's result.
    EXPECT_NEAR(j["phases"][0]["rotationDegrees"].get<double>(), 5.0, 1.0);
    EXPECT_LT(j["phases"][1]["translationMm"].get<double>(), 1.5);
    EXPECT_EQ(j["phases"][1]["referenceFrame"].get<int>(), 9);

    // The updated scene and the phase list carry the registered keys; the other keys keep the
    // scene's own pose (the identity here).
    const fusion::Scene updated = io::readScene(dir / "T.scene.json");
    const fusion::Registration& reg = updated.planes.at(0).registration;
    const fusion::Registration list = io::readPhaseTransformList(dir / "T.phases.json");
    ASSERT_EQ(reg.referenceFromModality.size(), mr.frameCount());
    ASSERT_EQ(list.referenceFromModality.size(), mr.frameCount());
    const dmat4 key0 = io::readItkTransform(dir / "T_0.tfm").fixedFromMoving();
    EXPECT_LT(fusion::poseDifference(reg.referenceFromModality[0], key0, fan).rmsMm, 1e-4);  // text precision
    EXPECT_LT(fusion::poseDifference(list.referenceFromModality[0], key0, fan).rmsMm, 1e-4);  // text precision
    EXPECT_EQ(reg.referenceFromModality[1], dmat4(1.0));

    // Again without --overwrite: refused before any work, naming the file (exit 5, as every
    // command's refused output).
    const auto again = test::runPhasecast("register " + quoted(scene.string()) + " --moving oblique --phases 0,9 --out " +
                                          quoted((dir / "T.tfm").string()) + " --quiet");
    EXPECT_EQ(again.exitCode, 5) << again.output;
    EXPECT_NE(again.output.find("T_0.tfm"), std::string::npos) << again.output;
    const auto unknown = test::runPhasecast("register " + quoted(scene.string()) + " --moving nothing --out " +
                                            quoted((dir / "U.tfm").string()) + " --quiet");
    EXPECT_EQ(unknown.exitCode, 3) << unknown.output;
    EXPECT_NE(unknown.output.find("nothing"), std::string::npos) << unknown.output;
    EXPECT_NE(unknown.output.find("the scene has "), std::string::npos) << "the names that exist (issue 22)\n" << unknown.output;
    EXPECT_NE(unknown.output.find("'oblique'"), std::string::npos) << unknown.output;
    EXPECT_EQ(test::runPhasecast("register " + quoted(scene.string()) + " --moving oblique --phases 99 --out " +
                                 quoted((dir / "U.tfm").string()))
                  .exitCode,
              2);
}

TEST(RegisterCommand, StartsFromTheScenesLandmarkPairs) {
    // Landmarks picked 6 mm / 5 degrees off (the moving points are where the anatomy would be
    // under that wrong pose) start the registration there; it comes back to the truth. Too few
    // pairs are bad input naming /landmarks.
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient030/patient030_4d.nii.gz");
    const auto dir = test::scratchDir("register-landmarks");
    const auto mrFile = test::dataDir() / "mr-4d-acdc/patient030/patient030_4d.nii.gz";
    const fusion::VolumeSequence mr = io::readVolumeSequence(mrFile);
    const fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1);
    io::writePlanePoses({{"oblique", sim.pose, sim.sector}}, dir / "poses.json");
    ASSERT_EQ(test::runPhasecast("simulate-us " + quoted(mrFile.string()) + " --out " + quoted((dir / "sim").string()) +
                                 " --poses " + quoted((dir / "poses.json").string()))
                  .exitCode,
              0);
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 6.0;
    offset.minDegrees = offset.maxDegrees = 5.0;
    const dvec3 centre = sim.pose.pixelCentre(sim.pose.size.x / 2, sim.pose.size.y / 2);
    const dmat4 wrong = fusion::randomRigidOffset(4, centre, offset);
    fusion::Scene scene = io::readScene(dir / "sim" / "scene.json");
    for (const ivec2 px : {ivec2(48, 10), ivec2(20, 70), ivec2(76, 70), ivec2(48, 50)}) {
        const dvec3 reference = sim.pose.pixelCentre(px.x, px.y) + dvec3(0.0, 0.0, 2.0 * px.x / 48.0);
        scene.landmarks.push_back({"oblique", 0.0, reference, transformPoint(glm::inverse(wrong), reference), false});
    }
    io::writeScene(scene, dir / "with-landmarks.json");
    const auto r = test::runPhasecast("register " + quoted((dir / "with-landmarks.json").string()) +
                                      " --moving oblique --phases 0 --from-landmarks --out " + quoted((dir / "T.tfm").string()) +
                                      " --metric nmi --json --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    EXPECT_NEAR(j["phases"][0]["rotationDegrees"].get<double>(), 5.0, 1.0) << "it started from the landmark fit";
    std::vector<dvec3> fan;
    for (int y = 0; y < sim.pose.size.y; y += 8)
        for (int x = 0; x < sim.pose.size.x; x += 8)
            if (sim.sector.contains(sim.pose, x, y)) fan.push_back(sim.pose.pixelCentre(x, y));
    const fusion::PoseDifference e = fusion::poseDifference(io::readItkTransform(dir / "T.tfm").fixedFromMoving(), dmat4(1.0), fan);
    EXPECT_LT(e.rmsMm, 1.0);
    EXPECT_LT(e.degrees, 1.0);
    scene.landmarks.resize(2);
    io::writeScene(scene, dir / "two.json");
    const auto bad = test::runPhasecast("register " + quoted((dir / "two.json").string()) +
                                        " --moving oblique --phases 0 --from-landmarks --out " + quoted((dir / "U.tfm").string()) + " --quiet");
    EXPECT_EQ(bad.exitCode, 3) << bad.output;
    EXPECT_NE(bad.output.find("/landmarks"), std::string::npos) << bad.output;
}

// A result that contradicts the scene's held-out target landmarks is poor: `register` prints the
// verdict, writes nothing and exits 6; with --accept-poor it writes it and says so. The targets
// here were picked under a wrong pose (6 mm / 5 degrees off) and the registration starts there:
// it goes back to the truth, so the TRE grows from 0 to about 6 mm.
TEST(RegisterCommand, APoorResultIsRefusedWithExitSixAndNothingWrittenUnlessAccepted) {
    PHASECAST_REQUIRE_DATA("mr-4d-acdc/patient030/patient030_4d.nii.gz");
    const auto dir = test::scratchDir("register-poor");
    const auto mrFile = test::dataDir() / "mr-4d-acdc/patient030/patient030_4d.nii.gz";
    const fusion::VolumeSequence mr = io::readVolumeSequence(mrFile);
    const fusion::UltrasoundSimulation sim = fusion::obliqueTrialPlane(mr, 96.0, 1.0, 1);
    io::writePlanePoses({{"oblique", sim.pose, sim.sector}}, dir / "poses.json");
    ASSERT_EQ(test::runPhasecast("simulate-us " + quoted(mrFile.string()) + " --out " + quoted((dir / "sim").string()) +
                                 " --poses " + quoted((dir / "poses.json").string()))
                  .exitCode,
              0);
    fusion::TrialOptions offset;
    offset.minMm = offset.maxMm = 6.0;
    offset.minDegrees = offset.maxDegrees = 5.0;
    const dvec3 centre = sim.pose.pixelCentre(sim.pose.size.x / 2, sim.pose.size.y / 2);
    const dmat4 wrong = fusion::randomRigidOffset(4, centre, offset);
    io::writeItkTransform(glm::inverse(wrong), dir / "wrong.tfm", io::Overwrite::Yes);
    fusion::Scene scene = io::readScene(dir / "sim" / "scene.json");
    for (const ivec2 px : {ivec2(48, 10), ivec2(20, 70), ivec2(76, 70), ivec2(48, 50)}) {
        const dvec3 reference = sim.pose.pixelCentre(px.x, px.y);
        scene.landmarks.push_back({"oblique", 0.0, reference, transformPoint(glm::inverse(wrong), reference), true});
    }
    io::writeScene(scene, dir / "targets.json");
    const std::string command = "register " + quoted((dir / "targets.json").string()) + " --moving oblique --phases 0 --init " +
                                quoted((dir / "wrong.tfm").string()) + " --out " + quoted((dir / "T.tfm").string()) + " --metric nmi --json --quiet";
    const auto jsonOf = [](const std::string& output) {
        return nlohmann::json::parse(output.substr(output.find('{'), output.rfind('}') - output.find('{') + 1));
    };
    const auto refused = test::runPhasecast(command);
    ASSERT_EQ(refused.exitCode, 6) << refused.output;
    EXPECT_NE(refused.output.find("--accept-poor"), std::string::npos) << refused.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "T.tfm"));
    EXPECT_FALSE(std::filesystem::exists(dir / "T.scene.json"));
    const nlohmann::json j = jsonOf(refused.output);
    EXPECT_TRUE(j["refused"].get<bool>());
    const auto& verdict = j["phases"][0]["verdict"];
    EXPECT_TRUE(verdict["poor"].get<bool>());
    EXPECT_TRUE(verdict["landmarksWorse"].get<bool>());
    EXPECT_FALSE(verdict["applied"].get<bool>());
    EXPECT_NEAR(verdict["treBeforeMm"].get<double>(), 0.0, 1e-6);
    EXPECT_GT(verdict["treAfterMm"].get<double>(), 4.0);

    const auto accepted = test::runPhasecast(command + " --accept-poor");
    ASSERT_EQ(accepted.exitCode, 0) << accepted.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "T.tfm"));
    EXPECT_TRUE(std::filesystem::exists(dir / "T.scene.json"));
    const nlohmann::json k = jsonOf(accepted.output);
    EXPECT_FALSE(k["refused"].get<bool>());
    EXPECT_TRUE(k["phases"][0]["verdict"]["poor"].get<bool>());
    EXPECT_TRUE(k["phases"][0]["verdict"]["applied"].get<bool>());
}

// Outputs go through the output module's checks before the registration starts: a file that
// exists (without --overwrite) or a missing folder is exit 5, "output not written", as for every
// other command (README, exit codes), and nothing is written.
TEST(RegisterCommand, RefusedOutputsExitFiveBeforeTheWork) {
    const auto dir = test::scratchDir("register-refused");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 24 --phases 3").exitCode, 0);
    const std::string start = "register " + quoted((dir / "ph" / "scene.json").string()) + " --moving 'short axis' --phases 0 --quiet --out ";
    test::writeText(dir / "T.tfm", "mine\n");
    const auto exists = test::runPhasecast(start + quoted((dir / "T.tfm").string()));
    EXPECT_EQ(exists.exitCode, 5) << exists.output;
    EXPECT_NE(exists.output.find("output not written"), std::string::npos) << exists.output;
    EXPECT_NE(exists.output.find("T.tfm"), std::string::npos) << exists.output;
    std::ifstream kept(dir / "T.tfm");
    std::string line;
    std::getline(kept, line);
    EXPECT_EQ(line, "mine") << "the file is as it was";
    EXPECT_FALSE(std::filesystem::exists(dir / "T.scene.json"));
    const auto missing = test::runPhasecast(start + quoted((dir / "nowhere" / "T.tfm").string()));
    EXPECT_EQ(missing.exitCode, 5) << missing.output;
    EXPECT_NE(missing.output.find("output not written"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("nowhere"), std::string::npos) << missing.output;
}

TEST(RegisterCommand, ANonRigidStartIsRefusedWithExitThree) {
    // Issue 24: a mirrored or anisotropically scaled --init was registered from and written out
    // as a rigid result. It is refused, naming the file, before any work.
    const auto dir = test::scratchDir("register-non-rigid-init");
    ASSERT_EQ(test::runPhasecast("phantom --out " + quoted((dir / "ph").string()) + " --size 24 --phases 3").exitCode, 0);
    const std::string start = "register " + quoted((dir / "ph" / "scene.json").string()) + " --moving 'short axis' --phases 0 --quiet --out " +
                              quoted((dir / "T.tfm").string()) + " --init " + quoted((dir / "init.tfm").string());
    struct Case {
        dmat4 movingFromFixed;
        const char* why;
        const char* flags;
    };
    dmat4 mirror(1.0), stretch(1.0), scaled(1.0);
    mirror[0][0] = -1.0;
    stretch[0][0] = 1.2;
    scaled[0][0] = scaled[1][1] = scaled[2][2] = 1.1;
    for (const Case& c : {Case{mirror, "mirrors", ""}, Case{stretch, "unequally", ""}, Case{stretch, "unequally", " --similarity"},
                          Case{scaled, "scales by", ""}}) {
        SCOPED_TRACE(std::string(c.why) + c.flags);
        io::writeItkTransform(c.movingFromFixed, dir / "init.tfm", io::Overwrite::Yes);
        const auto r = test::runPhasecast(start + c.flags);
        EXPECT_EQ(r.exitCode, 3) << r.output;
        EXPECT_NE(r.output.find("init.tfm"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(c.why), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(dir / "T.tfm")) << "no result written";
    }
    // One uniform scale is a similarity's start.
    EXPECT_NO_THROW(io::requireRigid(io::ItkTransform{"", scaled}, dir / "init.tfm", true));
    EXPECT_NO_THROW(io::requireRigid(io::ItkTransform{"", glm::rotate(dmat4(1.0), 0.7, dvec3(1.0, 2.0, 3.0))}, dir / "init.tfm", false));
}

TEST(LandmarkCommand, CollinearPairsAreRefusedWithExitThreeNamingTheFile) {
    const auto dir = test::scratchDir("landmarks-collinear");
    // Four pairs on one line in the MR: the rotation about that line is undetermined.
    std::ofstream(dir / "line.txt") << "0 0 0  1 2 3\n10 10 10  5 2 1\n20 20 20  4 4 9\n-5 -5 -5  0 7 1\n";
    const auto r = test::runPhasecast("landmarks " + quoted((dir / "line.txt").string()));
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("line.txt"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("collinear"), std::string::npos) << r.output;
    std::ofstream(dir / "two.txt") << "0 0 0  1 2 3\n10 0 0  5 2 1\n";
    EXPECT_EQ(test::runPhasecast("landmarks " + quoted((dir / "two.txt").string())).exitCode, 3);
}

TEST(LandmarkCommand, SlicerMarkupsInAndOut) {
    // MR and US fiducials as Slicer saves them, labels in different orders; the US points are
    // the MR points moved by a known rigid transform, so the fit is exact.
    const auto dir = test::scratchDir("landmarks-mrk");
    const dmat4 usFromMr = glm::translate(dmat4(1.0), dvec3(5, -3, 2)) * glm::rotate(dmat4(1.0), 0.3, dvec3(0, 0, 1));
    const std::vector<dvec3> mr = {{0, 0, 0}, {40, 0, 0}, {0, 30, 0}, {0, 0, 20}, {25, 25, 10}};
    std::vector<io::MarkupList> a{{"mr", {}}}, b{{"us", {}}};
    for (std::size_t i = 0; i < mr.size(); ++i) a[0].points.push_back({"P" + std::to_string(i), mr[i]});
    for (std::size_t i = mr.size(); i-- > 0;) b[0].points.push_back({"P" + std::to_string(i), transformPoint(usFromMr, mr[i])});
    io::writeSlicerMarkups(a, dir / "mr.mrk.json", io::Overwrite::Yes);
    io::writeSlicerMarkups(b, dir / "us.mrk.json", io::Overwrite::Yes);
    const auto r = test::runPhasecast("landmarks " + quoted((dir / "mr.mrk.json").string()) + " --moving-markups " +
                                      quoted((dir / "us.mrk.json").string()) + " --out " + quoted((dir / "t.tfm").string()) +
                                      " --export-markups " + quoted((dir / "pairs").string()));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("fitted 5 pairs (rigid): FRE 0.000 mm"), std::string::npos) << r.output;
    // The transform file maps MR (fixed) points to US (moving) points.
    const dmat4 movingFromFixed = io::readItkTransform(dir / "t.tfm").movingFromFixed;
    EXPECT_LT(glm::length(transformPoint(movingFromFixed, mr[4]) - transformPoint(usFromMr, mr[4])), 1e-6);
    const auto back = io::readSlicerMarkups(dir / "pairs-us.mrk.json");
    ASSERT_EQ(back.at(0).points.size(), 5u);
    EXPECT_LT(glm::length(back[0].points[1].lps - transformPoint(usFromMr, mr[1])), 1e-9);
    // Without the partner file: a usage error.
    EXPECT_EQ(test::runPhasecast("landmarks " + quoted((dir / "mr.mrk.json").string())).exitCode, 2);
}

// --export-markups writes every pair: the held-out target too, marked so, so that reading the
// files back fits the same pairs and measures the same TRE on the same target.
TEST(LandmarkCommand, ExportedMarkupsKeepTheHeldOutPair) {
    const auto dir = test::scratchDir("landmarks-held-out");
    test::writeText(dir / "pairs.txt", "# mr x y z   us x y z\n"
                                       "10 20 0 9.762 19.867 5.020 fit\n"
                                       "-30 5 10 -27.642 -2.613 15.009 fit\n"
                                       "25 -15 -20 29.918 -12.862 -14.940 fit\n"
                                       "0 0 25 3.040 -1.836 29.726 fit\n"
                                       "-15 -25 5 -7.429 -29.244 9.548 fit\n"
                                       "40 30 -10 37.344 34.586 -4.283 fit\n"
                                       "5 -35 15 14.063 -35.643 20.370 test\n");
    const auto text = test::runPhasecast("landmarks " + quoted((dir / "pairs.txt").string()) + " --export-markups " +
                                         quoted((dir / "m").string()));
    ASSERT_EQ(text.exitCode, 0) << text.output;
    const auto summary = [](const std::string& output) { return output.substr(0, output.find('\n')); };
    EXPECT_NE(summary(text.output).find("fitted 6 pairs"), std::string::npos) << text.output;
    EXPECT_NE(summary(text.output).find("over 1 held-out pairs"), std::string::npos) << text.output;
    const auto mr = io::readSlicerMarkups(dir / "m-mr.mrk.json"), us = io::readSlicerMarkups(dir / "m-us.mrk.json");
    ASSERT_EQ(mr.at(0).points.size(), 7u);
    ASSERT_EQ(us.at(0).points.size(), 7u);
    EXPECT_TRUE(mr[0].points[6].target);
    EXPECT_EQ(mr[0].points[6].lps, dvec3(5, -35, 15));
    EXPECT_LT(glm::distance(us[0].points[6].lps, dvec3(14.063, -35.643, 20.370)), 1e-12);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_FALSE(mr[0].points[i].target) << i;
    const auto back = test::runPhasecast("landmarks " + quoted((dir / "m-mr.mrk.json").string()) + " --moving-markups " +
                                         quoted((dir / "m-us.mrk.json").string()));
    ASSERT_EQ(back.exitCode, 0) << back.output;
    EXPECT_EQ(summary(back.output), summary(text.output)) << "the same fit, FRE and TRE";
}
