// Fuzzes the NRRD header parser, its decoding into a sample layout, and the whole NRRD read.
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/meta/NrrdHeader.h"
#include "io/meta/NrrdReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        const io::NrrdHeader h = io::parseNrrdHeader(fuzz::text(data, size), "fuzz.nrrd");
        io::decodeNrrdHeader(h, "fuzz.nrrd");
    } catch (const io::InputError&) {
    }
    try {
        io::readNrrd(fuzz::scratchFile("fuzz.nrrd", data, size));
    } catch (const io::InputError&) {
    }
    return 0;
}
