// Fuzzes the MNI tag point file parser (.tag: phasecast landmarks, the viewer).
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/scene/MniTagFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        const io::MniTagPoints tag = io::parseMniTagFile(std::string(fuzz::text(data, size)), "fuzz.tag");
        io::parseMniTagFile(io::formatMniTagFile(tag), "fuzz.tag");  // what we write, we read
    } catch (const io::InputError&) {
    }
    return 0;
}
