// The WFDB reader: records written here with known samples (format 212 with an odd sample count
// and an invalid sample, format 16, a byte offset, microvolts, a baseline apart from the ADC
// zero), MIT annotation files with SKIP, AUX, NUM and CHN words, MIT-BIH record 100 itself, and
// broken headers, data and annotation files, each an InputError naming the field.
#include "io/InputError.h"
#include "io/ecg/WfdbRecord.h"
#include "support/TestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace phasecast;

namespace {

void writeBytes(const fs::path& file, const std::vector<unsigned char>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
}

// Format 212: samples (interleaved) packed two in three bytes, the last one alone in two.
std::vector<unsigned char> pack212(const std::vector<int>& samples) {
    std::vector<unsigned char> out;
    for (std::size_t i = 0; i < samples.size(); i += 2) {
        const unsigned a = unsigned(samples[i]) & 0xFFF;
        const unsigned b = i + 1 < samples.size() ? unsigned(samples[i + 1]) & 0xFFF : 0;
        out.push_back(static_cast<unsigned char>(a & 0xFF));
        out.push_back(static_cast<unsigned char>((a >> 8) | ((b >> 8) << 4)));
        if (i + 1 < samples.size()) out.push_back(static_cast<unsigned char>(b & 0xFF));
    }
    return out;
}

// The WFDB checksum of one signal of interleaved samples: the 16-bit sum, as a signed number.
int checksum(const std::vector<int>& samples, std::size_t signal, std::size_t signals) {
    std::uint16_t sum = 0;
    for (std::size_t i = signal; i < samples.size(); i += signals) sum = std::uint16_t(sum + std::uint16_t(samples[i]));
    return std::int16_t(sum);
}

// Two signals, 5 frames: ADC values chosen to cross the 12-bit sign and hold the invalid -2048.
const std::vector<int> TwoLeads = {1024, 1000, 2047, -2047, -1, 0, -2048, 1500, 1224, 824};

fs::path writeTwoLeadRecord(const fs::path& dir, const std::string& samplesLine = "5") {
    writeBytes(dir / "r.dat", pack212(TwoLeads));
    writeText(dir / "r.hea", "# a comment\nr 2 360 " + samplesLine + "\n" +
                                 "r.dat 212 200 12 1024 1024 " + std::to_string(checksum(TwoLeads, 0, 2)) + " 0 MLII\n\n" +
                                 "r.dat 212 400(1000)/uV 12 0 1000 " + std::to_string(checksum(TwoLeads, 1, 2)) + " 0 lead V 5\n");
    return dir / "r.hea";
}

// Expects readWfdbRecord to refuse `hea` with an InputError whose field contains `field`.
void expectRecordError(const fs::path& hea, const std::string& field) {
    try {
        io::readWfdbRecord(hea);
        ADD_FAILURE() << "no error for " << field;
    } catch (const io::InputError& e) {
        EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    }
}

void expectAnnotationError(const fs::path& atr, const std::string& field) {
    try {
        io::readWfdbAnnotations(atr, 360.0);
        ADD_FAILURE() << "no error for " << field;
    } catch (const io::InputError& e) {
        EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    }
}

void putWord(std::vector<unsigned char>& bytes, int type, int step) {
    const unsigned w = unsigned(type) << 10 | unsigned(step);
    bytes.push_back(static_cast<unsigned char>(w & 0xFF));
    bytes.push_back(static_cast<unsigned char>(w >> 8));
}

}  // namespace

TEST(WfdbRecord, ReadsFormat212IntoMillivolts) {
    const auto dir = test::scratchDir("wfdb-212");
    const io::EcgRecord r = io::readWfdbRecord(writeTwoLeadRecord(dir));
    EXPECT_EQ(r.name, "r");
    EXPECT_DOUBLE_EQ(r.sampleRateHz, 360.0);
    ASSERT_EQ(r.leads, (std::vector<std::string>{"MLII", "lead V 5"}));
    ASSERT_EQ(r.sampleCount(), 5u);
    // Lead 1: (adc - 1024) / 200 mV. Lead 2: (adc - 1000) / 400 uV, in mV.
    const std::vector<float> first = {0.0f, 1023.0f / 200.0f, -1025.0f / 200.0f, 0.0f, 200.0f / 200.0f};
    for (std::size_t i = 0; i < 5; ++i) {
        if (i == 3) EXPECT_TRUE(std::isnan(r.millivolts[0][i])) << "-2048 is WFDB's invalid sample";
        else EXPECT_FLOAT_EQ(r.millivolts[0][i], first[i]) << i;
        EXPECT_FLOAT_EQ(r.millivolts[1][i], float((TwoLeads[2 * i + 1] - 1000) / 400.0 * 1e-3)) << i;
    }
    EXPECT_EQ(&r.lead("MLII"), &r.millivolts[0]);
    EXPECT_THROW(r.lead("V1"), std::out_of_range);
    // One signal of 5 samples: the last alone in two bytes (8 bytes in all).
    const std::vector<int> odd = {-5, 2000, -1000, 7, -1};
    writeBytes(dir / "o.dat", pack212(odd));
    writeText(dir / "o.hea", "o 1 250 5\no.dat 212 100 12 0 -5 " + std::to_string(checksum(odd, 0, 1)) + "\n");
    ASSERT_EQ(fs::file_size(dir / "o.dat"), 8u);
    const io::EcgRecord o = io::readWfdbRecord(dir / "o.hea");
    ASSERT_EQ(o.sampleCount(), 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(o.millivolts[0][i], float(odd[i] / 100.0)) << i;
}

TEST(WfdbRecord, ReadsFormat16WithAByteOffsetAndCountsSamplesFromTheFile) {
    const auto dir = test::scratchDir("wfdb-16");
    const std::vector<int> samples = {-300, 0, 32767, -32767, 5};
    std::vector<unsigned char> bytes = {0xAA, 0xBB, 0xCC};  // 3 bytes of prefix
    for (int s : samples) {
        bytes.push_back(static_cast<unsigned char>(unsigned(s) & 0xFF));
        bytes.push_back(static_cast<unsigned char>((unsigned(s) >> 8) & 0xFF));
    }
    writeBytes(dir / "s.dat", bytes);
    writeText(dir / "s.hea", "s 1 500\ns.dat 16+3 1000 16 0\n");  // no sample count: from the file
    const io::EcgRecord r = io::readWfdbRecord(dir / "s.hea");
    EXPECT_DOUBLE_EQ(r.sampleRateHz, 500.0);
    ASSERT_EQ(r.sampleCount(), 5u);
    EXPECT_EQ(r.leads[0], "signal 1");
    for (std::size_t i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(r.millivolts[0][i], float(samples[i] / 1000.0));
}

TEST(WfdbRecord, RefusesBrokenRecordsNamingTheField) {
    const auto dir = test::scratchDir("wfdb-bad");
    const fs::path hea = writeTwoLeadRecord(dir);
    const auto header = [&](const std::string& text) {
        writeText(hea, text);
        return hea;
    };
    expectRecordError(writeTwoLeadRecord(dir, "6"), "number of samples");  // more than the file holds
    expectRecordError(writeTwoLeadRecord(dir, "-1"), "number of samples");
    expectRecordError(header("r 0 360 5\n"), "number of signals");
    expectRecordError(header("r 100000 360 5\n"), "number of signals");
    expectRecordError(header("r 2 360 5\nr.dat 212 200 12 1024\n"), "signal lines");
    expectRecordError(header("r 1 0 5\nr.dat 212\n"), "sampling frequency");
    expectRecordError(header("r 1 nan 5\nr.dat 212\n"), "sampling frequency");
    expectRecordError(header("r/3 1 360\nr.dat 212\n"), "record line");
    expectRecordError(header("r 1 360 5\nr.dat 8\n"), "format");
    expectRecordError(header("r 1 360 5\nr.dat 212x2\n"), "format");
    expectRecordError(header("r 1 360 5\nr.dat 212:3\n"), "format");
    expectRecordError(header("r 1 360 5\nr.dat 212+99999\n"), "byte offset");
    expectRecordError(header("r 1 360 5\nr.dat 212 -200\n"), "gain");
    expectRecordError(header("r 1 360 5\nr.dat 212 200/mmHg\n"), "units");
    expectRecordError(header("r 1 360 5\nr.dat 212 200 12 1024 7\n"), "initial value");
    expectRecordError(header("r 1 360 5\nr.dat 212 200 12 1024 1024 12345\n"), "checksum");
    expectRecordError(header("r 2 360 2\nr.dat 212\nother.dat 212\n"), "signal lines");
    expectRecordError(header("r 1 360 5\n../r.dat 212\n"), "signal 1 file");
    expectRecordError(header("r 1 360 5\nmissing.dat 212\n"), "signal 1 file");
    expectRecordError(header(""), "record line");
    expectRecordError(dir / "none.hea", "");
}

TEST(WfdbAnnotations, ReadsTypesTimesSkipsAndAuxStrings) {
    const auto dir = test::scratchDir("wfdb-atr");
    std::vector<unsigned char> b;
    putWord(b, 28, 18);                         // '+' at 18, with an AUX string "(N"
    putWord(b, 63, 3);
    for (unsigned char c : {'(', 'N', '\0', '\0'}) b.push_back(c);
    putWord(b, 1, 59);                          // 'N' at 77
    putWord(b, 60, 2);                          // NUM and CHN modifiers: no time step
    putWord(b, 62, 1);
    putWord(b, 59, 0);                          // SKIP 100000 samples (high word first)
    for (unsigned char c : {0x01, 0x00, 0xA0, 0x86}) b.push_back(c);
    putWord(b, 5, 3);                           // 'V' at 100080
    putWord(b, 37, 1);                          // 'x' (a blocked P wave, not a beat) at 100081
    putWord(b, 0, 0);                           // the end
    putWord(b, 1, 1);                           // ignored after the end
    writeBytes(dir / "r.atr", b);
    const auto a = io::readWfdbAnnotations(dir / "r.atr", 360.0);
    ASSERT_EQ(a.size(), 4u);
    EXPECT_EQ(a[0].sample, 18);
    EXPECT_EQ(a[0].code, '+');
    EXPECT_FALSE(a[0].isBeat);
    EXPECT_EQ(a[1].sample, 77);
    EXPECT_EQ(a[1].code, 'N');
    EXPECT_TRUE(a[1].isBeat);
    EXPECT_DOUBLE_EQ(a[1].seconds, 77.0 / 360.0);
    EXPECT_EQ(a[2].sample, 77 + 100000 + 3);
    EXPECT_EQ(a[2].code, 'V');
    EXPECT_EQ(a[2].type, 5);
    EXPECT_TRUE(a[2].isBeat);
    EXPECT_EQ(a[3].code, 'x');
    EXPECT_FALSE(a[3].isBeat);
}

TEST(WfdbAnnotations, RefusesTruncatedAndBackwardFiles) {
    const auto dir = test::scratchDir("wfdb-atr-bad");
    const auto file = dir / "bad.atr";
    std::vector<unsigned char> b;
    putWord(b, 1, 10);
    b.push_back(0x01);  // half a word
    writeBytes(file, b);
    expectAnnotationError(file, "annotation word");
    b.clear();
    putWord(b, 59, 0);
    b.push_back(0);  // a SKIP without its interval
    writeBytes(file, b);
    expectAnnotationError(file, "SKIP interval");
    b.clear();
    putWord(b, 63, 200);  // an AUX string longer than the file
    writeBytes(file, b);
    expectAnnotationError(file, "AUX string");
    b.clear();
    putWord(b, 1, 100);
    putWord(b, 59, 0);  // SKIP -1000: back before the last annotation
    for (unsigned char c : {0xFF, 0xFF, 0x18, 0xFC}) b.push_back(c);
    putWord(b, 1, 1);
    writeBytes(file, b);
    expectAnnotationError(file, "annotation time");
    EXPECT_THROW(io::readWfdbAnnotations(file, 0.0), io::InputError);
    EXPECT_THROW(io::readWfdbAnnotations(dir / "none.atr", 360.0), io::InputError);
}

TEST(WfdbRecord, ReadsMitBihRecord100) {
    PHASECAST_REQUIRE_DATA("ecg-mitbih/100.hea");
    const auto dir = test::dataDir() / "ecg-mitbih";
    const io::EcgRecord r = io::readWfdbRecord(dir / "100.hea");  // its checksums and initial values hold
    EXPECT_DOUBLE_EQ(r.sampleRateHz, 360.0);
    ASSERT_EQ(r.leads, (std::vector<std::string>{"MLII", "V5"}));
    ASSERT_EQ(r.sampleCount(), 650000u);
    EXPECT_FLOAT_EQ(r.lead("MLII")[0], (995.0f - 1024.0f) / 200.0f);
    EXPECT_FLOAT_EQ(r.lead("V5")[0], (1011.0f - 1024.0f) / 200.0f);
    const auto a = io::readWfdbAnnotations(dir / "100.atr", r.sampleRateHz);
    // The counts PhysioNet gives for record 100: 2239 normal beats, 33 atrial premature, 1 PVC.
    long normal = 0, atrial = 0, pvc = 0, beats = 0;
    for (const auto& x : a) {
        beats += x.isBeat;
        normal += x.code == 'N';
        atrial += x.code == 'A';
        pvc += x.code == 'V';
    }
    EXPECT_EQ(beats, 2273);
    EXPECT_EQ(normal, 2239);
    EXPECT_EQ(atrial, 33);
    EXPECT_EQ(pvc, 1);
    EXPECT_EQ(a.front().code, '+');  // the rhythm annotation "(N" at sample 18
    EXPECT_EQ(a.front().sample, 18);
    EXPECT_LT(a.back().sample, 650000);
}
