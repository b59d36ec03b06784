// The live ECG path on a real ECG: MIT-BIH record 100 (30 min, lead MLII) streamed through the
// QRS detector against its cardiologists' 2273 beat annotations, scored as ANSI/AAMI EC57 does
// (a detection within 150 ms of an annotated beat matches it, one to one); and the phase the
// clock gives to frames of a replayed stream at known timestamps, against the phase the
// annotations give them.
#include "fusion/PhaseClock.h"
#include "fusion/ecg/QrsDetector.h"
#include "io/ecg/WfdbRecord.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace phasecast;

namespace {

constexpr double MatchWindow = 0.150;  // EC57

struct Record100 {
    io::EcgRecord record;
    std::vector<double> beats;  // annotated QRS times, seconds
};

Record100 readRecord100() {
    const auto dir = test::dataDir() / "ecg-mitbih";
    Record100 r{io::readWfdbRecord(dir / "100.hea"), {}};
    for (const auto& a : io::readWfdbAnnotations(dir / "100.atr", r.record.sampleRateHz))
        if (a.isBeat) r.beats.push_back(a.seconds);
    return r;
}

struct Score {
    long truePositives = 0, falseNegatives = 0, falsePositives = 0;
    std::vector<double> errors;  // |detected - annotated|, seconds, of the matches
    double sensitivity() const { return double(truePositives) / double(truePositives + falseNegatives); }
    double predictivity() const { return double(truePositives) / double(truePositives + falsePositives); }
};

// One-to-one matching in time order: each annotated beat takes the nearest unused detection
// within the window.
Score score(const std::vector<double>& annotated, const std::vector<double>& detected) {
    Score s;
    std::vector<bool> used(detected.size(), false);
    std::size_t from = 0;
    for (double beat : annotated) {
        while (from < detected.size() && detected[from] < beat - MatchWindow) ++from;
        std::size_t best = detected.size();
        for (std::size_t k = from; k < detected.size() && detected[k] <= beat + MatchWindow; ++k)
            if (!used[k] && (best == detected.size() || std::abs(detected[k] - beat) < std::abs(detected[best] - beat))) best = k;
        if (best == detected.size()) {
            ++s.falseNegatives;
            continue;
        }
        used[best] = true;
        ++s.truePositives;
        s.errors.push_back(std::abs(detected[best] - beat));
    }
    s.falsePositives = long(std::count(used.begin(), used.end(), false));
    return s;
}

double circularDistance(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 1.0 - d);
}

// The phase the annotations give a moment: its place between the annotated beats around it.
double annotatedPhase(const std::vector<double>& beats, double t) {
    const auto after = std::upper_bound(beats.begin(), beats.end(), t);
    const double start = *(after - 1), end = *after;
    return (t - start) / (end - start);
}

}  // namespace

TEST(QrsRecord100, DetectsTheAnnotatedBeatsOfLeadMLII) {
    PHASECAST_REQUIRE_DATA("ecg-mitbih/100.hea");
    const Record100 r = readRecord100();
    const auto& mlii = r.record.lead("MLII");
    const double rate = r.record.sampleRateHz;
    fusion::QrsDetector detector(rate);
    std::vector<double> detected, latencies;
    for (std::size_t i = 0; i < mlii.size(); ++i) {
        const double now = double(i) / rate;
        detector.push(now, mlii[i]);
        for (double peak : detector.takeRPeaks()) {
            detected.push_back(peak);
            if (peak > 2.0) latencies.push_back(now - peak);  // after the 2 s learning phase
        }
    }
    // A beat within the detector's latency of the record's end is not reported yet (it would
    // be, with more samples): it is left out of the reference rather than counted as missed.
    const double end = double(mlii.size()) / rate;
    std::vector<double> reference;
    for (double b : r.beats)
        if (b <= end - detector.latencySeconds()) reference.push_back(b);
    EXPECT_GE(reference.size(), r.beats.size() - 1);

    const Score s = score(reference, detected);
    std::vector<double> errors = s.errors;
    std::sort(errors.begin(), errors.end());
    double mean = 0.0;
    for (double e : errors) mean += e / double(errors.size());
    const double p95 = errors[std::size_t(0.95 * double(errors.size()))], worst = errors.back();
    std::sort(latencies.begin(), latencies.end());
    std::printf("record 100 MLII: %zu beats, TP %ld FN %ld FP %ld, Se %.3f %%, +P %.3f %%; R-peak error mean %.2f ms, "
                "95th %.2f ms, max %.2f ms; latency median %.0f ms, max %.0f ms (stated %.0f ms); %ld search-back\n",
                reference.size(), s.truePositives, s.falseNegatives, s.falsePositives, 100.0 * s.sensitivity(),
                100.0 * s.predictivity(), 1e3 * mean, 1e3 * p95, 1e3 * worst, 1e3 * latencies[latencies.size() / 2],
                1e3 * latencies.back(), 1e3 * detector.latencySeconds(), detector.searchBackCount());
    EXPECT_GE(s.sensitivity(), 0.995);
    EXPECT_GE(s.predictivity(), 0.995);
    EXPECT_LE(worst, 0.020);
    EXPECT_LE(mean, 0.005);
    EXPECT_LE(latencies.back(), detector.latencySeconds());
}

namespace {
struct Spread {
    double median, p95, worst;
};
Spread spreadOf(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v[std::size_t(0.95 * double(v.size()))], v.back()};
}
}  // namespace

// A stream of frames at 30 Hz, replayed with the ECG: each frame's phase is taken when it
// arrives, from the R peaks the detector has reported by then, as the live viewer does; and from
// the annotated beats given as they pass (a perfect, instant detector). The truth is the phase the
// annotations give the frame afterwards, knowing when its beat ended. A premature beat (record 100
// has 33) ends before any prediction can know: there the running phase is wrong by up to the
// prematurity, and the error's tail is that, not the detector.
TEST(QrsRecord100, FramesOfAReplayedStreamFollowTheEcg) {
    PHASECAST_REQUIRE_DATA("ecg-mitbih/100.hea");
    const Record100 r = readRecord100();
    const auto& mlii = r.record.lead("MLII");
    const double rate = r.record.sampleRateHz;
    fusion::QrsDetector detector(rate);
    fusion::PhaseClock live(60.0), instant(60.0);
    std::vector<double> liveErrors, instantErrors, frames;
    std::size_t nextBeat = 0, sample = 0;
    for (double frame = 10.0; frame < r.beats.back() - 1.0; frame += 1.0 / 30.0) {
        for (; sample < mlii.size() && double(sample) / rate <= frame; ++sample) detector.push(double(sample) / rate, mlii[sample]);
        for (double peak : detector.takeRPeaks()) live.addRPeak(peak);
        for (; nextBeat < r.beats.size() && r.beats[nextBeat] <= frame; ++nextBeat) instant.addRPeak(r.beats[nextBeat]);
        const double truth = annotatedPhase(r.beats, frame);
        liveErrors.push_back(circularDistance(live.phaseAt(frame), truth));
        instantErrors.push_back(circularDistance(instant.phaseAt(frame), truth));
        frames.push_back(frame);
    }
    const Spread l = spreadOf(liveErrors), i = spreadOf(instantErrors);
    std::printf("record 100, %zu frames at 30 Hz, phase error against the annotated phase: live (detector, at most %.0f ms "
                "behind) median %.4f, 95th %.4f, max %.4f; annotations as they pass: median %.4f, 95th %.4f, max %.4f\n",
                frames.size(), 1e3 * detector.latencySeconds(), l.median, l.p95, l.worst, i.median, i.p95, i.worst);
    // The rhythm's own variation from beat to beat: what no prediction from past beats removes.
    EXPECT_LT(i.median, 0.015);
    EXPECT_LT(i.p95, 0.06);
    // The detector's delay costs the frames just after each R peak: the clock still runs the
    // old beat on the predicted RR, off by that beat's departure from the prediction.
    EXPECT_LT(l.median, 0.02);
    EXPECT_LT(l.p95, 0.08);
    // Afterwards, with every R peak known, each frame's phase is its place between the detected
    // peaks: within the R-peak timing error of the annotated phase.
    for (double peak : detector.takeRPeaks()) live.addRPeak(peak);
    std::vector<double> after;
    for (double t : frames) after.push_back(circularDistance(live.phaseAt(t), annotatedPhase(r.beats, t)));
    const Spread a = spreadOf(after);
    std::printf("  every peak known: median %.4f, max %.4f\n", a.median, a.worst);
    EXPECT_LT(a.worst, 0.025);
}
