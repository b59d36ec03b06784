// The MIT annotation format of WFDB (annot.c, "MIT format" in the WFDB Programmer's Guide).
#include "io/ecg/WfdbRecord.h"

#include "io/InputError.h"
#include "io/InputFiles.h"

#include <array>
#include <fstream>
#include <limits>

namespace phasecast::io {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t MaxAnnotationBytes = 256ull << 20;
enum : int { Skip = 59, Num = 60, Sub = 61, Chn = 62, Aux = 63, Note = 22 };

// WFDB's annotation mnemonics (annstr), by code; '?' for codes WFDB leaves undefined.
constexpr std::array<char, 50> Mnemonics = {
    ' ', 'N', 'L', 'R', 'a', 'V', 'F', 'J', 'A', 'S', 'E', 'j', '/', 'Q', '~', '?', '|', '?', 's', 'T', '*',
    'D', '"', '=', 'p', 'B', '^', 't', '+', 'u', '?', '!', '[', ']', 'e', 'n', '@', 'x', 'f', '(', ')', 'r',
    '?', '?', '?', '?', '?', '?', '?', '?'};

// WFDB's isqrs: the codes that mark a QRS complex (a beat).
bool isQrs(int type) {
    switch (type) {
    case 1: case 2: case 3: case 4: case 5: case 6: case 7: case 8: case 9: case 10: case 11: case 12: case 13:
    case 25: case 30: case 34: case 35: case 38: case 41:
        return true;
    default:
        return false;
    }
}

std::vector<unsigned char> readAll(const fs::path& atr) {
    requireRegularFile(atr);
    const std::uintmax_t size = fs::file_size(atr);
    if (size > MaxAnnotationBytes) throw InputError(atr, "", "an annotation file over 256 MiB: not read");
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    std::ifstream in(atr, std::ios::binary);
    if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        throw InputError(atr, "", "cannot be read");
    return bytes;
}

}  // namespace

std::vector<EcgAnnotation> readWfdbAnnotations(const fs::path& atr, double sampleRateHz) {
    if (!(sampleRateHz > 0.0)) throw InputError(atr, "sampling frequency", "expected > 0 Hz");
    const std::vector<unsigned char> bytes = readAll(atr);
    const auto word = [&](std::size_t at, const char* field) {
        if (at + 2 > bytes.size()) throw InputError(atr, field, "truncated at byte " + std::to_string(at));
        return unsigned(bytes[at]) | (unsigned(bytes[at + 1]) << 8);
    };
    std::vector<EcgAnnotation> out;
    long long time = 0;
    for (std::size_t at = 0; at < bytes.size();) {
        const unsigned w = word(at, "annotation word");
        at += 2;
        const int type = int(w >> 10), step = int(w & 0x3FF);
        if (type == 0 && step == 0) break;  // the end of the annotations
        if (type == Skip) {
            // A 32-bit interval follows, its high 16-bit word first (PDP-11 order).
            const long long high = word(at, "SKIP interval"), low = word(at + 2, "SKIP interval");
            at += 4;
            time += std::int32_t(std::uint32_t(high << 16 | low));
        } else if (type == Aux) {
            // A string of `step` bytes, padded to an even length; a time-resolution note would
            // put annotation times in units other than samples.
            const std::size_t length = std::size_t(step) + (step & 1);
            if (at + length > bytes.size()) throw InputError(atr, "AUX string", "truncated at byte " + std::to_string(at));
            const std::string aux(bytes.begin() + long(at), bytes.begin() + long(at + std::size_t(step)));
            if (!out.empty() && out.back().type == Note && aux.rfind("## time resolution", 0) == 0)
                throw InputError(atr, "time resolution", "annotation times not in samples: not supported");
            at += length;
        } else if (type == Num || type == Sub || type == Chn) {
            // Modifiers of the annotation before them: no time step, nothing phasecast uses.
        } else {
            time += step;
            if (time < 0 || time > std::numeric_limits<long>::max())
                throw InputError(atr, "annotation time", "out of range at byte " + std::to_string(at - 2));
            EcgAnnotation a;
            a.sample = long(time);
            a.seconds = double(time) / sampleRateHz;
            a.type = type;
            a.code = type < int(Mnemonics.size()) ? Mnemonics[std::size_t(type)] : '?';
            a.isBeat = isQrs(type);
            out.push_back(a);
        }
        if (time < (out.empty() ? 0 : out.back().sample))
            throw InputError(atr, "annotation time", "goes backwards at byte " + std::to_string(at));
    }
    return out;
}

}  // namespace phasecast::io
