// Fuzzes the MetaImage header parser, the PLUS per-frame fields and the whole MetaImage read
// (sizes checked against the data before allocating).
#include "FuzzFile.h"

#include "fusion/TrackedSequence.h"
#include "io/InputError.h"
#include "io/meta/MetaHeader.h"
#include "io/meta/MetaImageReader.h"
#include "io/tracked/TrackedSequenceReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        const io::MetaHeader h = io::parseMetaHeader(fuzz::text(data, size), "fuzz.mha");
        fusion::TrackedSequence t;
        io::parseTrackedFields(h.fields, 4, "fuzz.mha", t);
    } catch (const io::InputError&) {
    }
    try {
        io::readMetaImage(fuzz::scratchFile("fuzz.mha", data, size));
    } catch (const io::InputError&) {
    }
    return 0;
}
