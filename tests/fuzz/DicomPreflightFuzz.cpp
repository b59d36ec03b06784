// Fuzzes the DICOM structure walk that runs before GDCM (io/dicom/DicomPreflight.cpp): GDCM's
// asserts abort on truncated headers, so this walker must refuse every malformed file itself.
#include "FuzzFile.h"

#include "io/dicom/DicomPreflight.h"
#include "io/InputError.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::preflightDicom(fuzz::scratchFile("fuzz.dcm", data, size));
    } catch (const io::InputError&) {
    }
    return 0;
}
