#include "fusion/ecg/QrsDetector.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace phasecast::fusion {

namespace {

constexpr double RefractorySeconds = 0.2;    // no two QRS closer (Pan-Tompkins)
constexpr double TWaveSeconds = 0.36;        // a peak this soon after a QRS may be its T wave
constexpr double WindowSeconds = 0.15;       // the moving-window integration (Pan-Tompkins)
constexpr double LearningSeconds = 2.0;      // thresholds initialised over the first 2 s
constexpr double RefineSeconds = 0.08;       // the R peak is searched this far either side
constexpr double BaselineSeconds = 0.2;      // the local baseline: a median this far either side
constexpr double HistorySeconds = 2.0;       // raw and filtered samples kept (refinement, slopes)
constexpr std::size_t MaxNoisePeaks = 64;
constexpr double EarlyDrop = 0.8;          // a peak is past its top once 20 % below it    // search-back candidates kept since the last QRS

// A second-order section (RBJ cookbook Butterworth, Q = 1/sqrt 2), transposed direct form II.
struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0, s1 = 0, s2 = 0;
    static Biquad design(double cutoffHz, double rate, bool highPass) {
        const double w = 2.0 * std::numbers::pi * cutoffHz / rate, c = std::cos(w);
        const double alpha = std::sin(w) / std::numbers::sqrt2, a0 = 1.0 + alpha;
        Biquad q;
        const double k = highPass ? (1.0 + c) / 2.0 : (1.0 - c) / 2.0;
        q.b0 = k / a0;
        q.b1 = (highPass ? -2.0 * k : 2.0 * k) / a0;
        q.b2 = k / a0;
        q.a1 = -2.0 * c / a0;
        q.a2 = (1.0 - alpha) / a0;
        return q;
    }
    double operator()(double x) {
        const double y = b0 * x + s1;
        s1 = b1 * x - a1 * y + s2;
        s2 = b2 * x - a2 * y;
        return y;
    }
    std::complex<double> response(double w) const {
        const std::complex<double> z1 = std::polar(1.0, -w), z2 = z1 * z1;
        return (b0 + b1 * z1 + b2 * z2) / (1.0 + a1 * z1 + a2 * z2);
    }
};

// Samples by their index from the start, the newest `capacity` of them.
template <typename T>
struct History {
    std::vector<T> values;
    explicit History(std::size_t capacity = 1) : values(capacity) {}
    T& operator[](long n) { return values[std::size_t(n) % values.size()]; }
    const T& operator[](long n) const { return values[std::size_t(n) % values.size()]; }
};

struct Peak {
    long index = 0;        // the integrated signal's peak (sample index)
    double height = 0.0;   // the integrated signal there
    double slope = 0.0;    // the largest |derivative| in its integration window
    long rIndex = 0;       // the R peak, refined on the raw signal
    double rTime = 0.0;    // and its time (kept: a search-back may accept it seconds later)
};

}  // namespace

struct QrsDetector::Impl {
    double rate;
    long refractory, tWave, window, learning, refine, baseline, spacing;
    double latency;
    long bandDelay;  // samples, the band-pass group delay at 10 Hz
    Biquad highPass, lowPass1, lowPass2;
    History<float> raw;
    History<double> band, slope, squared, times;
    double windowSum = 0.0, integrated[3] = {0, 0, 0};
    long n = -1;  // index of the newest sample
    float lastGood = 0.0f, offset = 0.0f;
    bool haveOffset = false;

    // Peak detection and classification (Pan-Tompkins section III).
    bool holding = false;
    Peak held;
    bool learningDone = false;
    std::vector<Peak> learned;
    double learnMax = 0.0, learnSum = 0.0;
    double signalLevel = 0.0, noiseLevel = 0.0;  // SPKI, NPKI
    std::vector<Peak> noisePeaks;                 // since the last QRS, for the search-back
    bool searchedBack = false;                    // nothing to find until a new noise peak
    bool haveQrs = false;
    Peak lastQrs;
    std::vector<double> recentRR, regularRR;      // samples, the last 8 of each
    bool irregular = false;
    int irregularRun = 0;
    std::vector<double> found;
    long beats = 0, searchBacks = 0;

    explicit Impl(double sampleRate);
    void push(double time, float mv);
    void filter(double time, float mv);
    void findPeak();
    void release(const Peak& p);
    void classify(Peak p);
    void accept(const Peak& p, bool bySearchBack);
    void searchBack();
    void refineR(Peak& p) const;
    double threshold() const;
    double rrAverage() const;
    bool tWaveLike(const Peak& p) const;
    bool clearlyQrs(const Peak& p) const;
};

QrsDetector::Impl::Impl(double sampleRate) : rate(sampleRate) {
    const auto samples = [&](double s) { return std::max(1L, long(std::lround(s * rate))); };
    refractory = samples(RefractorySeconds);
    tWave = samples(TWaveSeconds);
    window = samples(WindowSeconds);
    learning = samples(LearningSeconds);
    refine = samples(RefineSeconds);
    baseline = samples(BaselineSeconds);
    spacing = std::max(1L, long(std::lround(rate / 200.0)));  // the five-point derivative at 200 Hz
    highPass = Biquad::design(5.0, rate, true);
    lowPass1 = lowPass2 = Biquad::design(15.0, rate, false);
    const std::size_t keep = std::size_t(samples(HistorySeconds));
    raw = History<float>(keep);
    band = slope = squared = times = History<double>(keep);
    // The band-pass delay at 10 Hz, the middle of the QRS band: -dphase/domega.
    const auto phaseAt = [&](double hz) {
        const double w = 2.0 * std::numbers::pi * hz / rate;
        return std::arg(highPass.response(w) * lowPass1.response(w) * lowPass2.response(w));
    };
    const double delaySeconds = -(phaseAt(10.5) - phaseAt(9.5)) / (2.0 * std::numbers::pi / rate) / rate;
    bandDelay = std::max(0L, long(std::lround(delaySeconds * rate)));
    // An R peak is reported once the integrated signal has peaked (half a window and the
    // derivative's and band-pass's delays after the QRS, give or take the refinement span) and
    // no larger peak came within the refractory period.
    latency = (double(window) / 2.0 + 2.0 * double(spacing) + double(refine) + double(refractory)) / rate +
              double(bandDelay) / rate;
}

void QrsDetector::Impl::push(double time, float mv) {
    if (!std::isfinite(mv)) mv = lastGood;
    lastGood = mv;
    if (!haveOffset) {
        // The filters start from the first sample as if it had always been there: no step.
        offset = mv;
        haveOffset = true;
    }
    filter(time, mv);
    if (!learningDone) {
        learnMax = std::max(learnMax, integrated[0]);
        learnSum += integrated[0];
    }
    findPeak();
    if (holding && (n - held.index >= refractory || clearlyQrs(held))) {
        holding = false;
        release(held);
    }
    if (!learningDone && n + 1 >= learning) {
        // Pan-Tompkins' learning phase: levels from the first 2 s, then its peaks classified.
        learningDone = true;
        signalLevel = learnMax / 3.0;
        noiseLevel = learnSum / double(n + 1) / 2.0;
        std::vector<Peak> peaks;
        peaks.swap(learned);
        for (const Peak& p : peaks) classify(p);
    }
    if (learningDone) searchBack();
}

// Band-pass, five-point derivative, squaring and moving-window integration, one sample.
void QrsDetector::Impl::filter(double time, float mv) {
    ++n;
    times[n] = time;
    raw[n] = mv;
    const double b = lowPass2(lowPass1(highPass(double(mv - offset))));
    band[n] = b;
    const long k = spacing;
    const double d = n >= 4 * k ? (2.0 * b + band[n - k] - band[n - 3 * k] - 2.0 * band[n - 4 * k]) * rate / (8.0 * double(k))
                                : 0.0;
    slope[n] = std::abs(d);
    squared[n] = d * d;
    windowSum += d * d;
    if (n >= window) windowSum -= squared[n - window];
    if (n % window == 0) {
        // Re-summed now and then: a running sum of many additions and subtractions drifts.
        windowSum = 0.0;
        for (long j = std::max(0L, n - window + 1); j <= n; ++j) windowSum += squared[j];
    }
    integrated[2] = integrated[1];
    integrated[1] = integrated[0];
    integrated[0] = std::max(0.0, windowSum) / double(window);
}

// A local maximum of the integrated signal; of peaks within the refractory period of each other
// only the largest is kept (held until none larger can come).
void QrsDetector::Impl::findPeak() {
    if (n < 2 || !(integrated[1] > integrated[0] && integrated[1] >= integrated[2] && integrated[1] > 0.0)) return;
    Peak p;
    p.index = n - 1;
    p.height = integrated[1];
    for (long j = std::max(0L, p.index - window + 1); j <= p.index; ++j) p.slope = std::max(p.slope, slope[j]);
    if (holding && p.index - held.index < refractory) {
        if (p.height > held.height) held = p;
        return;
    }
    if (holding) release(held);
    held = p;
    holding = true;
}

void QrsDetector::Impl::release(const Peak& peak) {
    Peak p = peak;
    refineR(p);
    if (!learningDone) {
        learned.push_back(p);
        return;
    }
    classify(p);
}

// The R peak: the largest deflection of the raw signal from its local baseline (a median, which
// the QRS itself, narrower than half the span, does not move) near the QRS the integrated peak
// stands for: half a window, the derivative's and the band-pass's delays before it.
void QrsDetector::Impl::refineR(Peak& p) const {
    const long oldest = std::max(0L, n - long(raw.values.size()) + 1);
    const long centre = p.index - (window - 1) / 2 - 2 * spacing - bandDelay;
    const long lo = std::clamp(centre - refine, oldest, n), hi = std::clamp(centre + refine, oldest, n);
    const long bLo = std::clamp(centre - baseline, oldest, n), bHi = std::clamp(centre + baseline, oldest, n);
    std::vector<float> span;
    span.reserve(std::size_t(bHi - bLo + 1));
    for (long j = bLo; j <= bHi; ++j) span.push_back(raw[j]);
    std::nth_element(span.begin(), span.begin() + long(span.size() / 2), span.end());
    const float level = span[span.size() / 2];
    p.rIndex = lo;
    for (long j = lo; j <= hi; ++j)
        if (std::abs(raw[j] - level) > std::abs(raw[p.rIndex] - level)) p.rIndex = j;
    p.rTime = times[p.rIndex];
}

double QrsDetector::Impl::threshold() const {
    const double t = noiseLevel + 0.25 * (signalLevel - noiseLevel);
    return irregular ? 0.5 * t : t;  // Pan-Tompkins halve it for an irregular rhythm
}

double QrsDetector::Impl::rrAverage() const {
    const auto& rr = regularRR.empty() ? recentRR : regularRR;
    double sum = 0.0;
    for (double v : rr) sum += v;
    return rr.empty() ? 0.0 : sum / double(rr.size());
}

// Soon after a QRS, a peak with less than half its slope is the T wave (section III-D).
bool QrsDetector::Impl::tWaveLike(const Peak& p) const {
    return haveQrs && p.index - lastQrs.index < tWave && p.slope < 0.5 * lastQrs.slope;
}

// A held peak over the threshold, past its top and no T wave, is a QRS whatever follows: a peak
// within the refractory period after it could only move it, not make another beat. Released at
// once it cuts the detector's delay by most of the refractory period.
bool QrsDetector::Impl::clearlyQrs(const Peak& p) const {
    return learningDone && p.height > threshold() && integrated[0] < EarlyDrop * p.height && !tWaveLike(p);
}

void QrsDetector::Impl::classify(Peak p) {
    if (haveQrs && p.index - lastQrs.index < refractory) return;
    if (p.height > threshold()) {
        if (!tWaveLike(p)) {
            accept(p, false);
            return;
        }
        noiseLevel = 0.125 * p.height + 0.875 * noiseLevel;
        return;
    }
    noiseLevel = 0.125 * p.height + 0.875 * noiseLevel;
    if (!haveQrs) return;
    if (noisePeaks.size() == MaxNoisePeaks) noisePeaks.erase(noisePeaks.begin());
    noisePeaks.push_back(p);
    searchedBack = false;
}

void QrsDetector::Impl::accept(const Peak& p, bool bySearchBack) {
    signalLevel = bySearchBack ? 0.25 * p.height + 0.75 * signalLevel : 0.125 * p.height + 0.875 * signalLevel;
    if (haveQrs) {
        const double rr = double(p.rIndex - lastQrs.rIndex);
        const auto keep8 = [](std::vector<double>& v, double x) {
            if (v.size() == 8) v.erase(v.begin());
            v.push_back(x);
        };
        keep8(recentRR, rr);
        const double average = rrAverage();
        // RR AVERAGE2 of Pan-Tompkins: the recent intervals within 92-116 % of the regular ones;
        // eight irregular ones in a row make a new regular rhythm.
        irregular = !regularRR.empty() && (rr < 0.92 * average || rr > 1.16 * average);
        if (!irregular) keep8(regularRR, rr);
        else if (++irregularRun >= 8) regularRR = recentRR;
        if (!irregular) irregularRun = 0;
    }
    lastQrs = p;
    haveQrs = true;
    std::erase_if(noisePeaks, [&](const Peak& q) { return q.index <= p.index; });
    found.push_back(p.rTime);
    ++beats;
    searchBacks += bySearchBack ? 1 : 0;
}

// No QRS for 166 % of the average RR: the largest noise peak above half the threshold, at least
// the T-wave span after the last QRS, was a beat (section III-E).
void QrsDetector::Impl::searchBack() {
    if (!haveQrs || holding || searchedBack || recentRR.empty()) return;
    if (double(n - lastQrs.index) <= 1.66 * rrAverage()) return;
    const Peak* best = nullptr;
    for (const Peak& q : noisePeaks)
        if (q.index - lastQrs.index >= tWave && q.height > 0.5 * threshold() && (!best || q.height > best->height)) best = &q;
    if (!best) {
        searchedBack = true;
        return;
    }
    accept(Peak(*best), true);
}

QrsDetector::QrsDetector(double sampleRateHz) : rate_(sampleRateHz) {
    if (!(sampleRateHz >= 50.0 && sampleRateHz <= 10000.0))
        throw std::invalid_argument("QRS detector: expected a sample rate of 50 to 10000 Hz");
    impl_.reset(new Impl(sampleRateHz));
}

void QrsDetector::ImplDeleter::operator()(Impl* impl) const { delete impl; }

void QrsDetector::push(double timeSeconds, float millivolts) { impl_->push(timeSeconds, millivolts); }

void QrsDetector::push(double firstSampleSeconds, std::span<const float> millivolts) {
    for (std::size_t i = 0; i < millivolts.size(); ++i) impl_->push(firstSampleSeconds + double(i) / rate_, millivolts[i]);
}

std::vector<double> QrsDetector::takeRPeaks() {
    std::vector<double> out;
    out.swap(impl_->found);
    return out;
}

double QrsDetector::latencySeconds() const { return impl_->latency; }

long QrsDetector::beatCount() const { return impl_->beats; }

long QrsDetector::searchBackCount() const { return impl_->searchBacks; }

}  // namespace phasecast::fusion
