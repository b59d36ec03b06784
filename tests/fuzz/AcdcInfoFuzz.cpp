// Fuzzes the ACDC Info.cfg reader.
#include "FuzzFile.h"

#include "io/AcdcInfo.h"
#include "io/InputError.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::readAcdcInfo(fuzz::scratchFile("Info.cfg", data, size));
    } catch (const io::InputError&) {
    }
    return 0;
}
