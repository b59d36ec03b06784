// Fuzzes the WFDB record reader: the input up to its first NUL byte is the header (r.hea), the
// rest the data file (r.dat, the name the seeds' headers give).
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/ecg/WfdbRecord.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    const std::uint8_t* split = std::find(data, data + size, std::uint8_t(0));
    const std::size_t headerSize = std::size_t(split - data);
    const std::size_t rest = split == data + size ? 0 : size - headerSize - 1;
    fuzz::scratchFile("r.dat", split == data + size ? data : split + 1, rest);
    try {
        io::readWfdbRecord(fuzz::scratchFile("r.hea", data, headerSize));
    } catch (const io::InputError&) {
    }
    return 0;
}
