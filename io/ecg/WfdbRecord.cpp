#include "io/ecg/WfdbRecord.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/TextFields.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace phasecast::io {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t MaxHeaderBytes = 1 << 20;
constexpr long long MaxSignals = 64;
constexpr double DefaultGain = 200.0;       // WFDB's default: ADC units per millivolt
constexpr double DefaultSampleRate = 250.0; // WFDB's default when the record line has none

struct SignalSpec {
    std::string file;
    int format = 0;
    long long byteOffset = 0;
    double gain = DefaultGain;      // ADC units per physical unit
    double toMillivolts = 1.0;      // physical unit -> mV
    long long baseline = 0;         // ADC value of 0 physical units
    bool haveInitial = false, haveChecksum = false;
    long long initial = 0, checksum = 0;
    std::string description;
};

struct Header {
    std::string name;
    long long signals = 0;
    double rate = DefaultSampleRate;
    long long samples = -1;  // per signal; -1: from the data file's size
    std::vector<SignalSpec> specs;
};

// The header's lines that carry fields: comments ('#') and blank lines are not among them.
std::vector<std::string> fieldLines(const fs::path& hea) {
    requireRegularFile(hea);
    if (fs::file_size(hea) > MaxHeaderBytes) throw InputError(hea, "", "a WFDB header over 1 MiB: not a header");
    std::ifstream in(hea, std::ios::binary);
    if (!in) throw InputError(hea, "", "cannot be opened");
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) {
        const std::string t = trimmed(line);
        if (t.empty() || t[0] == '#') continue;
        if (t.find('\0') != std::string::npos) throw InputError(hea, "", "a NUL byte: not a text header");
        lines.push_back(t);
    }
    return lines;
}

// "name[/segments] signals [rate[/counter[(base)]] [samples [time [date]]]]"
void parseRecordLine(const std::string& line, const fs::path& hea, Header& h) {
    const auto words = tokens(line);
    if (words.size() < 2) throw InputError(hea, "record line", "expected 'name signals [rate [samples]]'");
    h.name = words[0];
    if (h.name.find('/') != std::string::npos)
        throw InputError(hea, "record line", "a multi-segment record ('" + h.name + "'): not supported");
    h.signals = parseInteger(words[1], hea, "record line: number of signals", 1, MaxSignals);
    if (words.size() > 2) {
        const std::string rate = words[2].substr(0, words[2].find_first_of("/("));
        h.rate = parseNumber(rate, hea, "record line: sampling frequency");
        if (!(h.rate > 0.0 && h.rate <= 1e6)) throw InputError(hea, "record line: sampling frequency", "expected 0 < Hz <= 1e6");
    }
    if (words.size() > 3) {
        h.samples = parseInteger(words[3], hea, "record line: number of samples", 0, std::numeric_limits<int>::max());
        if (h.samples == 0) h.samples = -1;  // WFDB: 0 means "not stated"
    }
}

// "format[xframes][:skew][+offset]"
void parseFormat(const std::string& word, const fs::path& hea, const std::string& field, SignalSpec& s) {
    std::string rest = word;
    if (const auto plus = rest.find('+'); plus != std::string::npos) {
        s.byteOffset = parseInteger(rest.substr(plus + 1), hea, field + " byte offset", 0, std::numeric_limits<int>::max());
        rest.resize(plus);
    }
    if (const auto colon = rest.find(':'); colon != std::string::npos) {
        if (parseInteger(rest.substr(colon + 1), hea, field + " skew", -1000000, 1000000) != 0)
            throw InputError(hea, field, "a skew between signals: not supported");
        rest.resize(colon);
    }
    if (const auto x = rest.find('x'); x != std::string::npos) {
        if (parseInteger(rest.substr(x + 1), hea, field + " samples per frame", 1, 1000) != 1)
            throw InputError(hea, field, "several samples per frame: not supported");
        rest.resize(x);
    }
    s.format = int(parseInteger(rest, hea, field, 0, 1000));
    if (s.format != 212 && s.format != 16)
        throw InputError(hea, field, "format " + rest + ": expected 212 or 16 (the formats read here)");
}

// "gain[(baseline)][/units]"
void parseGain(const std::string& word, const fs::path& hea, const std::string& field, SignalSpec& s, bool& haveBaseline) {
    std::string rest = word;
    if (const auto slash = rest.find('/'); slash != std::string::npos) {
        const std::string units = rest.substr(slash + 1);
        if (units == "mV") s.toMillivolts = 1.0;
        else if (units == "uV") s.toMillivolts = 1e-3;
        else if (units == "V") s.toMillivolts = 1e3;
        else throw InputError(hea, field + " units", "'" + units.substr(0, 20) + "': expected mV, uV or V (an ECG)");
        rest.resize(slash);
    }
    if (const auto open = rest.find('('); open != std::string::npos) {
        const auto close = rest.find(')', open);
        if (close == std::string::npos) throw InputError(hea, field + " baseline", "expected '(baseline)'");
        s.baseline = parseInteger(rest.substr(open + 1, close - open - 1), hea, field + " baseline", -(1LL << 31), 1LL << 31);
        haveBaseline = true;
        rest.resize(open);
    }
    const double gain = parseNumber(rest, hea, field);
    if (gain < 0.0) throw InputError(hea, field, "expected a gain >= 0 (ADC units per physical unit)");
    s.gain = gain == 0.0 ? DefaultGain : gain;  // WFDB: 0 means "not stated"
}

// "file format [gain [resolution [zero [initial [checksum [block [description]]]]]]]"
SignalSpec parseSignalLine(const std::string& line, const fs::path& hea, int index) {
    const std::string field = "signal " + std::to_string(index + 1);
    const auto words = tokens(line, "");
    if (words.size() < 2) throw InputError(hea, field, "expected 'file format [gain ...]'");
    SignalSpec s;
    s.file = words[0];
    parseFormat(words[1], hea, field + " format", s);
    bool haveBaseline = false;
    if (words.size() > 2) parseGain(words[2], hea, field + " gain", s, haveBaseline);
    if (words.size() > 3) parseInteger(words[3], hea, field + " ADC resolution", 0, 32);
    long long zero = 0;
    if (words.size() > 4) zero = parseInteger(words[4], hea, field + " ADC zero", -(1LL << 31), 1LL << 31);
    if (!haveBaseline) s.baseline = zero;  // WFDB: the baseline defaults to the ADC zero
    if (words.size() > 5) {
        s.initial = parseInteger(words[5], hea, field + " initial value", -(1LL << 31), 1LL << 31);
        s.haveInitial = true;
    }
    if (words.size() > 6) {
        s.checksum = parseInteger(words[6], hea, field + " checksum", -32768, 65535);
        s.haveChecksum = true;
    }
    if (words.size() > 7) parseInteger(words[7], hea, field + " block size", 0, std::numeric_limits<int>::max());
    if (words.size() > 8) {
        // The description is the rest of the line, spaces included.
        std::size_t at = 0;
        for (int w = 0; w < 8; ++w) {
            at = line.find(words[std::size_t(w)], at) + words[std::size_t(w)].size();
        }
        s.description = trimmed(line.substr(at));
    }
    if (s.description.empty()) s.description = "signal " + std::to_string(index + 1);
    return s;
}

Header parseHeader(const fs::path& hea) {
    const auto lines = fieldLines(hea);
    if (lines.empty()) throw InputError(hea, "record line", "missing: an empty header");
    Header h;
    parseRecordLine(lines[0], hea, h);
    if (static_cast<long long>(lines.size()) - 1 < h.signals)
        throw InputError(hea, "signal lines", "the record line says " + std::to_string(h.signals) + " signals, found " +
                                                  std::to_string(lines.size() - 1));
    for (int i = 0; i < int(h.signals); ++i) h.specs.push_back(parseSignalLine(lines[std::size_t(i) + 1], hea, i));
    for (const SignalSpec& s : h.specs) {
        const SignalSpec& first = h.specs.front();
        if (s.file != first.file || s.format != first.format || s.byteOffset != first.byteOffset)
            throw InputError(hea, "signal lines", "signals in several data files or formats: not supported (one file, "
                                                  "one format, every signal)");
    }
    if (h.specs.front().file == "~") throw InputError(hea, "signal 1", "a null signal file ('~'): no samples");
    return h;
}

// Samples per signal the data file holds past the byte offset, and how many bytes that many take.
long long samplesInFile(std::uintmax_t bytes, const SignalSpec& s, long long signals) {
    return s.format == 212 ? (long long)(bytes * 2 / 3) / signals : (long long)(bytes / 2) / signals;
}
std::uintmax_t bytesFor(long long samples, const SignalSpec& s, long long signals) {
    const auto total = std::uintmax_t(samples) * std::uintmax_t(signals);
    return s.format == 212 ? (total * 3 + 1) / 2 : total * 2;
}

// Decodes the interleaved samples (frame by frame, signal by signal) into millivolts, checking
// each signal's initial value and checksum (the 16-bit sum of its samples) against the header.
class SampleDecoder {
public:
    SampleDecoder(const Header& h, EcgRecord& out, const fs::path& hea) : h_(h), out_(out), hea_(hea), sums_(h.specs.size()) {}
    void add(long long adc) {
        const std::size_t signal = std::size_t(count_ % h_.signals);
        const SignalSpec& s = h_.specs[signal];
        const bool invalid = adc == (s.format == 212 ? -2048 : -32768);
        out_.millivolts[signal].push_back(invalid ? std::numeric_limits<float>::quiet_NaN()
                                                  : float(double(adc - s.baseline) / s.gain * s.toMillivolts));
        if (count_ < h_.signals && s.haveInitial && adc != s.initial)
            throw InputError(hea_, "signal " + std::to_string(signal + 1) + " initial value",
                             "the header says " + std::to_string(s.initial) + ", the first sample is " + std::to_string(adc));
        sums_[signal] += std::uint16_t(adc);
        ++count_;
    }
    void checkSums() const {
        for (std::size_t i = 0; i < sums_.size(); ++i) {
            const SignalSpec& s = h_.specs[i];
            if (s.haveChecksum && sums_[i] != std::uint16_t(s.checksum))
                throw InputError(hea_, "signal " + std::to_string(i + 1) + " checksum",
                                 "the samples sum to " + std::to_string(std::int16_t(sums_[i])) + ", the header says " +
                                     std::to_string(s.checksum) + ": a damaged data file");
        }
    }

private:
    const Header& h_;
    EcgRecord& out_;
    const fs::path& hea_;
    std::vector<std::uint16_t> sums_;
    long long count_ = 0;
};

int twelveBit(int v) { return v >= 2048 ? v - 4096 : v; }

void decodeSamples(std::ifstream& in, const fs::path& dat, long long total, int format, SampleDecoder& decoder) {
    constexpr long long ChunkSamples = 16384;  // even: a 212 pair never straddles two chunks
    std::vector<unsigned char> chunk(2 * ChunkSamples);
    for (long long done = 0; done < total;) {
        const long long n = std::min(ChunkSamples, total - done);
        const std::size_t bytes = std::size_t(format == 212 ? (n * 3 + 1) / 2 : n * 2);
        in.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(bytes));
        if (std::size_t(in.gcount()) != bytes) throw InputError(dat, "samples", "the data file ends early");
        for (long long j = 0; j < n; ++j) {
            if (format == 16) {
                const std::size_t i = std::size_t(2 * j);
                decoder.add(std::int16_t(std::uint16_t(chunk[i] | (chunk[i + 1] << 8))));
                continue;
            }
            // Format 212: two 12-bit samples in three bytes; byte 1 holds the first's high
            // nibble in its low half and the second's in its high half.
            const std::size_t i = std::size_t(j / 2 * 3);
            decoder.add(j % 2 == 0 ? twelveBit(chunk[i] | ((chunk[i + 1] & 0x0F) << 8))
                                   : twelveBit(chunk[i + 2] | ((chunk[i + 1] & 0xF0) << 4)));
        }
        done += n;
    }
}

}  // namespace

EcgRecord readWfdbRecord(const fs::path& hea) {
    const Header h = parseHeader(hea);
    const SignalSpec& first = h.specs.front();
    const fs::path dat = resolveDetachedData(hea, hea.parent_path() / first.file, "signal 1 file");
    const std::uintmax_t size = fs::file_size(dat);
    if (std::uintmax_t(first.byteOffset) > size)
        throw InputError(hea, "signal 1 format byte offset", "past the end of the data file");
    const std::uintmax_t available = size - std::uintmax_t(first.byteOffset);
    const long long inFile = samplesInFile(available, first, h.signals);
    const long long samples = h.samples < 0 ? inFile : h.samples;
    if (bytesFor(samples, first, h.signals) > available)
        throw InputError(hea, "record line: number of samples", "the header says " + std::to_string(samples) +
                                                                    " per signal, " + dat.filename().string() + " holds " +
                                                                    std::to_string(inFile));
    if (std::uintmax_t(samples) * std::uintmax_t(h.signals) * sizeof(float) > MaxImageBytes)
        throw InputError(hea, "record line: number of samples", "over the memory limit for a record");
    EcgRecord record;
    record.name = h.name;
    record.sampleRateHz = h.rate;
    record.millivolts.resize(std::size_t(h.signals));
    for (const SignalSpec& s : h.specs) record.leads.push_back(s.description);
    for (auto& lead : record.millivolts) lead.reserve(std::size_t(samples));
    std::ifstream in(dat, std::ios::binary);
    if (!in) throw InputError(dat, "", "cannot be opened");
    in.seekg(std::streamoff(first.byteOffset));
    SampleDecoder decoder(h, record, hea);
    decodeSamples(in, dat, samples * h.signals, first.format, decoder);
    decoder.checkSums();
    return record;
}

const std::vector<float>& EcgRecord::lead(std::string_view description) const {
    for (std::size_t i = 0; i < leads.size(); ++i)
        if (leads[i] == description) return millivolts[i];
    throw std::out_of_range("ECG record " + name + ": no lead '" + std::string(description) + "'");
}

}  // namespace phasecast::io
