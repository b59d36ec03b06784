// Fuzzes the landmark-pairs text parser (phasecast landmarks).
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/scene/LandmarkFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::parseLandmarkPairs(std::string(fuzz::text(data, size)), "fuzz.txt");
    } catch (const io::InputError&) {
    }
    return 0;
}
