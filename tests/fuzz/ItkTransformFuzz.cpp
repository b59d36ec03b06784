// Fuzzes the ITK transform file parser.
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/scene/ItkTransformFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::parseItkTransform(fuzz::text(data, size), "fuzz.tfm");
    } catch (const io::InputError&) {
    }
    return 0;
}
