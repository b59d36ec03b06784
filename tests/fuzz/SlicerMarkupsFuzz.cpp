// Fuzzes the 3D Slicer markups reader (.mrk.json) and the pairing of its first two point lists
// by label (phasecast landmarks MR.mrk.json --moving-markups US.mrk.json).
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/scene/SlicerMarkups.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        const auto lists = io::parseSlicerMarkups(std::string(fuzz::text(data, size)), "fuzz.mrk.json");
        if (lists.size() >= 2) io::pairByLabel(lists[0], lists[1], "fuzz.mrk.json");
    } catch (const io::InputError&) {
    }
    return 0;
}
