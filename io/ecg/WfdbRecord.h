// PhysioNet WFDB records (the MIT-BIH databases): the header (.hea), the samples of format 212
// (two 12-bit samples in three bytes) or 16 (little-endian 16-bit), and the MIT annotation file
// (.atr). Hand-written because Debian ships no WFDB library (no libwfdb-dev in Debian 12); the
// subset read here is the one PhysioNet's ECG databases use: one record, every signal in one data
// file, one sample per signal per frame, no skew. Every size comes from the header and is checked
// against the data file before anything is allocated; a record or annotation file that breaks a
// rule is an InputError naming the file and the field.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phasecast::io {

struct EcgRecord {
    std::string name;                               // the record name of the header's first line
    double sampleRateHz = 0.0;                      // samples per second per signal
    std::vector<std::string> leads;                 // signal descriptions ("MLII", "V5"), one per signal
    std::vector<std::vector<float>> millivolts;     // [signal][sample]; an invalid sample is NaN

    std::size_t sampleCount() const { return millivolts.empty() ? 0 : millivolts.front().size(); }
    // The samples of the lead with this description; throws std::out_of_range when absent.
    const std::vector<float>& lead(std::string_view description) const;
};

// Reads the header `hea` and the data file it names (in the header's folder). Throws InputError
// (exit 3) on a malformed header, an unsupported format, a data file shorter than the header
// says, or a checksum that does not match.
EcgRecord readWfdbRecord(const std::filesystem::path& hea);

struct EcgAnnotation {
    long sample = 0;        // sample number from the record's start
    double seconds = 0.0;   // sample / sampleRateHz
    int type = 0;           // the WFDB annotation code (1 NORMAL, 5 PVC, 28 RHYTHM, ...)
    char code = '?';        // its mnemonic: 'N', 'V', 'A', '+', ... ('?' only for LEARN or an unknown type)
    bool isBeat = false;    // a QRS complex (WFDB's isqrs: N L R B A a J S V r F e j n E / f Q ?)
};

// Reads an MIT-format annotation file (16-bit little-endian words: 6 bits of type, 10 bits of
// time step; SKIP, NUM, SUB, CHN and AUX words handled). Annotations come out in file order,
// which WFDB keeps in ascending time. Throws InputError on truncation or a time going backwards.
std::vector<EcgAnnotation> readWfdbAnnotations(const std::filesystem::path& atr, double sampleRateHz);

}  // namespace phasecast::io
