// ED/ES of a scene: the data's frames (ACDC Info.cfg), the user's phases over them, ECG gating
// for ED; the tag shows on exactly the reference frame that is ED or ES. Plane-only scenes have
// their first plane as the reference modality.
#include "fusion/CardiacEvents.h"

#include <gtest/gtest.h>

using namespace phasecast::fusion;

namespace {
std::shared_ptr<VolumeSequence> sequence(int frames, int dimsZ = 2) {
    auto s = std::make_shared<VolumeSequence>();
    s->geometry.dims = {2, 2, dimsZ};
    for (int k = 0; k < frames; ++k)
        s->frames.push_back(std::make_shared<std::vector<std::byte>>(std::size_t(4 * dimsZ)));
    s->setEvenPhases();
    return s;
}

Scene sceneWith(std::shared_ptr<VolumeSequence> s) {
    Scene scene;
    scene.volumes.push_back({});
    scene.volumes[0].sequence = std::move(s);
    return scene;
}
}  // namespace

TEST(CardiacEvents, TheDataFramesAreTaggedAndNoOther) {
    auto s = sequence(30);
    s->endDiastoleFrame = 0;
    s->endSystoleFrame = 11;
    const Scene scene = sceneWith(s);
    for (int k = 0; k < 30; ++k) {
        const CardiacEvent e = cardiacEventAt(scene, s->framePhases[k]);
        EXPECT_EQ(e, k == 0 ? CardiacEvent::EndDiastole : k == 11 ? CardiacEvent::EndSystole : CardiacEvent::None) << k;
    }
    // Between frames the frame shown (the nearest) decides.
    EXPECT_EQ(cardiacEventAt(scene, 11.4 / 30.0), CardiacEvent::EndSystole);
    EXPECT_EQ(cardiacEventAt(scene, 11.6 / 30.0), CardiacEvent::None);
    EXPECT_EQ(cardiacEventPhases(scene).endSystoleSource, EventSource::Data);
    EXPECT_STREQ(cardiacEventTag(CardiacEvent::EndDiastole), "ED");
}

TEST(CardiacEvents, TheUsersPhasesOverrideTheData) {
    auto s = sequence(20);
    s->endDiastoleFrame = 0;
    s->endSystoleFrame = 8;
    Scene scene = sceneWith(s);
    scene.playback.endSystolePhase = 7.0 / 20.0;
    EXPECT_EQ(cardiacEventAt(scene, 7.0 / 20.0), CardiacEvent::EndSystole);
    EXPECT_EQ(cardiacEventAt(scene, 8.0 / 20.0), CardiacEvent::None);
    EXPECT_EQ(cardiacEventAt(scene, 0.0), CardiacEvent::EndDiastole) << "ED still from the data";
    EXPECT_EQ(cardiacEventPhases(scene).endSystoleSource, EventSource::User);
}

TEST(CardiacEvents, GatedTimingGivesEndDiastoleOnly) {
    auto s = sequence(16);
    for (double& phi : s->framePhases) phi = 0.03 + phi * 0.9;  // trigger delays after the R wave
    s->phaseSource = PhaseSource::TriggerTime;
    const Scene scene = sceneWith(s);
    EXPECT_EQ(cardiacEventAt(scene, s->framePhases[0]), CardiacEvent::EndDiastole);
    EXPECT_EQ(cardiacEventPhases(scene).endDiastoleSource, EventSource::Gating);
    EXPECT_FALSE(cardiacEventPhases(scene).endSystole);
    auto even = sequence(16);  // no timing at all: no ED claimed
    EXPECT_EQ(cardiacEventAt(sceneWith(even), 0.0), CardiacEvent::None);
}

TEST(CardiacEvents, PlaneOnlyScenesUseTheirFirstPlane) {
    auto plane = sequence(43, 1);
    plane->endDiastoleFrame = 5;
    Scene scene;
    scene.planes.push_back({});
    scene.planes[0].images = plane;
    ASSERT_EQ(scene.referenceSequence(), plane.get());
    EXPECT_EQ(scene.referenceFrameCount(), 43u);
    EXPECT_EQ(cardiacEventAt(scene, plane->framePhases[5]), CardiacEvent::EndDiastole);
    EXPECT_EQ(cardiacEventAt(scene, plane->framePhases[6]), CardiacEvent::None);
}
