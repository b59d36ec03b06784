// The phase clock's live time: R peaks and triggers as events, the phase of a timestamp from the
// last beat before it and the predicted RR, on RR sequences whose phases are known by hand.
#include "fusion/PhaseClock.h"
#include "fusion/ecg/LiveBeats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using phasecast::fusion::LiveBeats;
using phasecast::fusion::PhaseClock;

namespace {
// The circular distance between two phases.
double phaseDistance(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 1.0 - d);
}
}  // namespace

TEST(LiveBeats, WithoutBeatsTheSetHeartRateRunsFromTimestampZero) {
    PhaseClock c(75.0);  // 0.8 s
    EXPECT_FALSE(c.hasLiveBeats());
    EXPECT_NEAR(c.phaseAt(0.2), 0.25, 1e-12);
    EXPECT_NEAR(c.phaseAt(1.0), 0.25, 1e-12);
    EXPECT_NEAR(c.liveHeartRate(5.0), 75.0, 1e-9);
}

TEST(LiveBeats, RegularBeatsGiveTheTimeSinceTheLastPeakOverTheRR) {
    PhaseClock c(60.0);
    for (double t : {10.0, 10.8, 11.6, 12.4}) EXPECT_TRUE(c.addRPeak(t));
    EXPECT_NEAR(c.phaseAt(11.8), 0.25, 1e-9);   // a finished beat: between two known peaks
    EXPECT_NEAR(c.phaseAt(12.6), 0.25, 1e-9);   // the running beat: over the predicted 0.8 s
    EXPECT_NEAR(c.phaseAt(13.0), 0.75, 1e-9);
    EXPECT_NEAR(c.liveHeartRate(13.0), 75.0, 1e-6);
    // Past the predicted RR with no peak: a missed beat, the phase goes on at the same rate.
    EXPECT_NEAR(c.phaseAt(13.4), 0.25, 1e-9);
    // Before the first peak: counted back at the rate of the first beats.
    EXPECT_NEAR(c.phaseAt(9.8), 0.75, 1e-9);
    c.addRPeak(13.3);  // the next beat, a little late: phase 0 at it
    EXPECT_NEAR(c.phaseAt(13.3), 0.0, 1e-12);
    EXPECT_NEAR(c.phaseAt(13.2), 0.8 / 0.9, 1e-9);  // the late beat, now finished, was 0.9 s long
}

TEST(LiveBeats, OneBeatUsesTheSetHeartRate) {
    PhaseClock c(120.0);  // 0.5 s
    c.addRPeak(3.0);
    EXPECT_NEAR(c.phaseAt(3.1), 0.2, 1e-12);
    EXPECT_NEAR(c.phaseAt(3.6), 0.2, 1e-12);  // wrapped: one RR on
}

TEST(LiveBeats, AMissedBeatDoesNotMoveThePrediction) {
    LiveBeats b;
    for (double t : {0.0, 1.0, 2.0, 3.0, 4.0, 6.0}) b.add(t);  // the beat at 5 s was missed
    // The gap, now closed, spans two predicted RRs: two beats of 1 s, not one of 2 s.
    EXPECT_NEAR(b.phaseAt(4.5, 0.7), 0.5, 1e-9);
    EXPECT_NEAR(b.phaseAt(5.25, 0.7), 0.25, 1e-9);
    // Intervals 1 1 1 1 2: the median stays 1 s (their mean, 1.2 s, would not).
    EXPECT_NEAR(b.predictedRR(6.5, 0.7), 1.0, 1e-12);
    EXPECT_NEAR(b.phaseAt(6.5, 0.7), 0.5, 1e-9);
}

TEST(LiveBeats, AnExtraBeatDoesNotMoveThePrediction) {
    LiveBeats b;
    for (double t : {0.0, 1.0, 2.0, 3.0, 4.0, 4.5, 5.0, 6.0}) b.add(t);  // a false peak at 4.5 s
    EXPECT_NEAR(b.predictedRR(6.3, 0.7), 1.0, 1e-12);  // intervals 1 1 1 1 .5 .5 1: median 1
    EXPECT_NEAR(b.phaseAt(6.3, 0.7), 0.3, 1e-9);
}

TEST(LiveBeats, AnIrregularRhythmFollowsEveryBeat) {
    // RR intervals drawn between 0.5 and 1.3 s (an atrial-fibrillation-like rhythm), seeded.
    std::mt19937 random(21);
    std::uniform_real_distribution<double> rr(0.5, 1.3);
    std::vector<double> peaks = {100.0};
    for (int i = 0; i < 60; ++i) peaks.push_back(peaks.back() + rr(random));
    LiveBeats live;
    for (std::size_t k = 0; k < peaks.size(); ++k) {
        ASSERT_TRUE(live.add(peaks[k]));
        // The running beat: a third of the predicted RR after the peak reads 1/3, the predicted
        // RR being the median of the last eight intervals (computed here independently).
        std::vector<double> recent;
        for (std::size_t j = k >= 8 ? k - 7 : 1; j <= k && k >= 1; ++j) recent.push_back(peaks[j] - peaks[j - 1]);
        std::sort(recent.begin(), recent.end());
        const double expected = recent.empty() ? 1.0
                                : recent.size() % 2 ? recent[recent.size() / 2]
                                                    : 0.5 * (recent[recent.size() / 2 - 1] + recent[recent.size() / 2]);
        EXPECT_NEAR(live.predictedRR(peaks[k] + 0.01, 1.0), expected, 1e-12) << "beat " << k;
        EXPECT_NEAR(live.phaseAt(peaks[k] + expected / 3.0, 1.0), 1.0 / 3.0, 1e-9) << "beat " << k;
    }
    // Once every beat is known, a moment's phase is its place between its two peaks, exactly;
    // a beat that spans about m >= 2 local RRs (a long pause after short beats) counts as m beats.
    for (std::size_t k = 0; k + 1 < peaks.size(); ++k) {
        const double t = peaks[k] + 0.37 * (peaks[k + 1] - peaks[k]);
        const double length = peaks[k + 1] - peaks[k];
        const double local = live.predictedRR(peaks[k + 1], 1.0);
        const double m = std::max(1.0, std::round(length / local));
        const double exact = 0.37 * m - std::floor(0.37 * m);
        EXPECT_NEAR(live.phaseAt(t, 1.0), exact, 1e-9) << "beat " << k;
    }
}

TEST(LiveBeats, TheSameBeatTwiceIsRefusedAndCounted) {
    PhaseClock c;
    EXPECT_TRUE(c.addRPeak(5.0));
    EXPECT_FALSE(c.addTrigger(5.1));   // the trigger for the same beat
    EXPECT_FALSE(c.addRPeak(4.0));     // out of order
    EXPECT_FALSE(c.addRPeak(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_TRUE(c.addTrigger(5.9));
    EXPECT_EQ(c.liveRPeakCount(), 1);
    EXPECT_EQ(c.triggerCount(), 1);
    EXPECT_EQ(c.refusedBeatCount(), 3);
    // Triggers drive the phase as R peaks do.
    EXPECT_NEAR(c.phaseAt(5.45), 0.5, 1e-9);
    c.clearLive();
    EXPECT_FALSE(c.hasLiveBeats());
    EXPECT_EQ(c.triggerCount(), 0);
}

TEST(LiveBeats, LiveEventsLeaveOfflinePlaybackAlone) {
    PhaseClock with, without;
    for (PhaseClock* c : {&with, &without}) {
        c->setRPeaks({0.0, 1.0, 1.5, 2.5});
        c->play();
    }
    for (double t = 0.0; t < 20.0; t += 0.25) with.addRPeak(t + 0.1);
    for (int i = 0; i < 11; ++i) {
        with.advance(0.37);
        without.advance(0.37);
        EXPECT_EQ(with.phase(), without.phase());
        EXPECT_EQ(with.cycle(), without.cycle());
    }
}

TEST(LiveBeats, MemoryStaysBounded) {
    LiveBeats b;
    for (std::size_t i = 0; i < LiveBeats::MaxBeats + 100; ++i) b.add(double(i));
    EXPECT_EQ(b.size(), LiveBeats::MaxBeats);
    EXPECT_NEAR(b.phaseAt(double(LiveBeats::MaxBeats + 99) + 0.5, 0.7), 0.5, 1e-9);
}
