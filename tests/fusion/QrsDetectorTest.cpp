// The streaming QRS detector on synthetic ECGs whose R peaks are known to the sample: several
// sample rates, baseline wander, mains hum and noise, a varying rhythm, a weak beat that only the
// search-back finds, inverted complexes, and dropped samples. Record 100 of the MIT-BIH database,
// against its cardiologists' annotations, is in tests/io/QrsRecord100Test.cpp.
#include "fusion/ecg/QrsDetector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

using phasecast::fusion::QrsDetector;

namespace {

struct Ecg {
    std::vector<double> rPeaks;  // seconds
    std::vector<float> samples;  // mV
};

double gauss(double t, double centre, double sigma) { return std::exp(-0.5 * (t - centre) * (t - centre) / (sigma * sigma)); }

// P, Q, R, S and T waves as Gaussians around each R peak (R 1 mV, T 0.35 mV 0.3 s after it),
// with a 0.3 Hz baseline wander of 0.4 mV, 50 Hz hum of 0.05 mV and white noise of 0.02 mV.
struct Shape {
    double polarity = 1.0;              // -1: QS complexes
    int weakBeat = -1;                  // this beat's QRS at 40 % amplitude
    double rrMin = 0.7, rrMax = 1.1;    // seconds
};

Ecg syntheticEcg(double rate, double seconds, unsigned seed, Shape shape = {}) {
    const double polarity = shape.polarity;
    const int weakBeat = shape.weakBeat;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> rr(shape.rrMin, shape.rrMax);
    std::normal_distribution<double> noise(0.0, 0.02);
    Ecg ecg;
    for (double t = 0.6; t < seconds - 0.5; t += rr(random)) ecg.rPeaks.push_back(t);
    const auto n = std::size_t(seconds * rate);
    ecg.samples.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) / rate;
        double v = 0.4 * std::sin(2.0 * std::numbers::pi * 0.3 * t) + 0.05 * std::sin(2.0 * std::numbers::pi * 50.0 * t) +
                   noise(random);
        for (std::size_t k = 0; k < ecg.rPeaks.size(); ++k) {
            const double r = ecg.rPeaks[k];
            if (std::abs(t - r) > 0.6) continue;
            const double scale = int(k) == weakBeat ? 0.4 : 1.0;
            v += polarity * scale *
                 (0.15 * gauss(t, r - 0.18, 0.025) - 0.12 * gauss(t, r - 0.03, 0.008) + 1.0 * gauss(t, r, 0.01) -
                  0.25 * gauss(t, r + 0.035, 0.009)) +
                 0.35 * gauss(t, r + 0.3, 0.05);
        }
        ecg.samples[i] = float(v);
    }
    return ecg;
}

std::vector<double> detect(QrsDetector& detector, const std::vector<float>& samples, double rate) {
    std::vector<double> found;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        detector.push(double(i) / rate, samples[i]);
        for (double r : detector.takeRPeaks()) found.push_back(r);
    }
    return found;
}

// Noise of 0.02 mV on an R wave of 1 mV and 10 ms sigma moves its highest sample by up to
// sigma * sqrt(2 * 0.02 / 1) = 2 ms, then a sample more for the sampling.
double peakTolerance(double rate) { return 0.003 + 1.0 / rate; }

// Every R peak not within the detector's latency of the end is found once, within `tolerance`.
void expectAllFound(const Ecg& ecg, const std::vector<double>& found, double rate, double latency, double tolerance) {
    const double end = double(ecg.samples.size()) / rate;
    std::size_t expected = 0;
    for (double r : ecg.rPeaks) {
        if (r > end - latency) continue;
        ++expected;
        double nearest = 1e9;
        for (double f : found) nearest = std::min(nearest, std::abs(f - r));
        EXPECT_LE(nearest, tolerance) << "R peak at " << r << " s";
    }
    EXPECT_EQ(found.size(), expected);
    for (std::size_t i = 1; i < found.size(); ++i) EXPECT_GT(found[i], found[i - 1]);
}

}  // namespace

TEST(QrsDetector, FindsEveryBeatAtSeveralSampleRates) {
    for (double rate : {250.0, 360.0, 1000.0}) {
        SCOPED_TRACE(rate);
        const Ecg ecg = syntheticEcg(rate, 60.0, 7);
        QrsDetector detector(rate);
        const auto found = detect(detector, ecg.samples, rate);
        // The R peak to within a sample and a half (the noise may move the maximum by one).
        expectAllFound(ecg, found, rate, detector.latencySeconds(), peakTolerance(rate));
        EXPECT_EQ(detector.searchBackCount(), 0);
        EXPECT_LT(detector.latencySeconds(), 0.5);
    }
}

TEST(QrsDetector, BeatsComeOutWithinTheStatedLatency) {
    const double rate = 360.0;
    const Ecg ecg = syntheticEcg(rate, 30.0, 3);
    QrsDetector detector(rate);
    for (std::size_t i = 0; i < ecg.samples.size(); ++i) {
        const double now = double(i) / rate;
        detector.push(now, ecg.samples[i]);
        for (double r : detector.takeRPeaks()) {
            if (r > 2.0) {  // after the learning phase
                EXPECT_LE(now - r, detector.latencySeconds() + 1e-9) << "beat at " << r;
            }
        }
    }
}

TEST(QrsDetector, TheSearchBackFindsAWeakBeat) {
    const double rate = 360.0;
    // Beat 20 at 40 % amplitude: its integrated peak (16 %) is under the threshold (a quarter of
    // the way from noise to signal) but over half of it. The rhythm is regular enough that the
    // gap it leaves (2 RR) passes 166 % of the RR average before the next beat comes.
    const Ecg ecg = syntheticEcg(rate, 40.0, 11, {.weakBeat = 20, .rrMin = 0.85, .rrMax = 0.95});
    QrsDetector detector(rate);
    const auto found = detect(detector, ecg.samples, rate);
    expectAllFound(ecg, found, rate, detector.latencySeconds(), peakTolerance(rate));
    EXPECT_EQ(detector.searchBackCount(), 1);
}

TEST(QrsDetector, InvertedComplexesArePlacedAtTheirNegativePeak) {
    const double rate = 500.0;
    const Ecg ecg = syntheticEcg(rate, 30.0, 5, {.polarity = -1.0});
    QrsDetector detector(rate);
    expectAllFound(ecg, detect(detector, ecg.samples, rate), rate, detector.latencySeconds(), peakTolerance(rate));
}

TEST(QrsDetector, BlocksAndSingleSamplesAgreeAndDroppedSamplesAreBridged) {
    const double rate = 360.0;
    Ecg ecg = syntheticEcg(rate, 30.0, 9);
    QrsDetector single(rate), blocks(rate);
    std::vector<double> fromBlocks;
    const std::size_t block = 36;  // a SENSOR message of 0.1 s
    for (std::size_t i = 0; i < ecg.samples.size(); i += block) {
        const std::size_t n = std::min(block, ecg.samples.size() - i);
        blocks.push(double(i) / rate, std::span<const float>(ecg.samples.data() + i, n));
        for (double r : blocks.takeRPeaks()) fromBlocks.push_back(r);
    }
    const auto fromSingles = detect(single, ecg.samples, rate);
    ASSERT_EQ(fromBlocks.size(), fromSingles.size());
    for (std::size_t i = 0; i < fromBlocks.size(); ++i) EXPECT_NEAR(fromBlocks[i], fromSingles[i], 1e-9);
    // A lead off for 20 ms between beats (NaN samples) changes nothing.
    for (std::size_t i = 0; i < ecg.rPeaks.size(); ++i) {
        const auto at = std::size_t((ecg.rPeaks[i] + 0.5) * rate);
        for (std::size_t j = at; j < at + 7 && j < ecg.samples.size(); ++j) ecg.samples[j] = std::numeric_limits<float>::quiet_NaN();
    }
    QrsDetector gaps(rate);
    expectAllFound(ecg, detect(gaps, ecg.samples, rate), rate, gaps.latencySeconds(), peakTolerance(rate));
}

TEST(QrsDetector, RefusesAnImpossibleSampleRate) {
    EXPECT_THROW(QrsDetector{10.0}, std::invalid_argument);
    EXPECT_THROW(QrsDetector{std::numeric_limits<double>::quiet_NaN()}, std::invalid_argument);
}
