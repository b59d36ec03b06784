// The phase clock: bpm and R-peak timing, play/pause/step/scrub/loop.
#include "fusion/PhaseClock.h"

#include <gtest/gtest.h>

using phasecast::fusion::PhaseClock;

TEST(PhaseClock, HeartRateSetsThePeriod) {
    PhaseClock c(75.0);  // 0.8 s per beat
    c.play();
    c.advance(0.2);
    EXPECT_NEAR(c.phase(), 0.25, 1e-12);
    c.advance(0.7);
    EXPECT_NEAR(c.phase(), 0.125, 1e-12);
    EXPECT_EQ(c.cycle(), 1);
}

TEST(PhaseClock, PausedClockDoesNotMoveAndSpeedScales) {
    PhaseClock c(60.0);
    c.advance(0.3);
    EXPECT_EQ(c.phase(), 0.0);
    c.play();
    c.setSpeed(0.5);
    c.advance(0.5);
    EXPECT_NEAR(c.phase(), 0.25, 1e-12);
}

TEST(PhaseClock, StepSnapsToPhasesAndWraps) {
    PhaseClock c(60.0);
    c.step(+1, 20);
    EXPECT_NEAR(c.phase(), 0.05, 1e-12);
    c.step(-1, 20);
    c.step(-1, 20);
    EXPECT_NEAR(c.phase(), 0.95, 1e-12);
}

TEST(PhaseClock, ChangingHeartRateKeepsThePhase) {
    PhaseClock c(60.0);
    c.play();
    c.advance(1.3);
    c.setHeartRate(120.0);
    EXPECT_NEAR(c.phase(), 0.3, 1e-9);
    c.advance(0.1);
    EXPECT_NEAR(c.phase(), 0.5, 1e-9);
}

TEST(PhaseClock, RPeaksGiveIrregularBeats) {
    PhaseClock c;
    c.setRPeaks({0.0, 1.0, 1.5, 2.5});  // beats of 1.0, 0.5 and 1.0 s, looping
    c.play();
    c.advance(0.5);
    EXPECT_NEAR(c.phase(), 0.5, 1e-12);
    c.advance(0.75);  // t = 1.25: half-way through the short beat
    EXPECT_NEAR(c.phase(), 0.5, 1e-12);
    EXPECT_EQ(c.cycle(), 1);
    c.advance(1.5);  // t = 2.75: loops to 0.25 of the first beat
    EXPECT_NEAR(c.phase(), 0.25, 1e-12);
    EXPECT_EQ(c.cycle(), 3);
    c.scrub(0.75);
    EXPECT_NEAR(c.phase(), 0.75, 1e-12);
    EXPECT_EQ(c.cycle(), 3);
}

TEST(PhaseClock, WithoutLoopPlaybackStopsAtTheEndOfTheBeat) {
    PhaseClock c(60.0);
    c.setLoop(false);
    c.play();
    c.advance(1.7);
    EXPECT_FALSE(c.playing());
    EXPECT_GT(c.phase(), 0.999);
}

TEST(PhaseClock, RejectsNonsense) {
    PhaseClock c;
    EXPECT_THROW(c.setHeartRate(0.0), std::invalid_argument);
    EXPECT_THROW(c.setHeartRate(-5.0), std::invalid_argument);
    EXPECT_THROW(c.setRPeaks({1.0, 0.5}), std::invalid_argument);
}

TEST(PhaseClock, StepFramesWalksUnevenPhasesFrameByFrame) {
    PhaseClock c(60.0);
    const std::vector<double> phases = {0.0, 0.05, 0.1, 0.45, 0.9};  // trigger-time-like
    c.stepFrames(+1, phases);
    EXPECT_NEAR(c.phase(), 0.05, 1e-12);
    c.stepFrames(+1, phases);
    EXPECT_NEAR(c.phase(), 0.1, 1e-12);
    c.stepFrames(+1, phases);
    EXPECT_NEAR(c.phase(), 0.45, 1e-12);
    c.stepFrames(+1, phases);
    EXPECT_NEAR(c.phase(), 0.9, 1e-12);
    c.stepFrames(+1, phases);
    EXPECT_NEAR(c.phase(), 0.0, 1e-12);
    c.stepFrames(-1, phases);
    EXPECT_NEAR(c.phase(), 0.9, 1e-12);
}
