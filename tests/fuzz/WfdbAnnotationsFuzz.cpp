// Fuzzes the WFDB (MIT format) annotation reader.
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/ecg/WfdbRecord.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::readWfdbAnnotations(fuzz::scratchFile("r.atr", data, size), 360.0);
    } catch (const io::InputError&) {
    }
    return 0;
}
