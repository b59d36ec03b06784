// Fuzzes the NIfTI-1/NIfTI-2 header check, then the reader on whatever the check lets through:
// the check exists so that no header makes the reader over-allocate or over-read.
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/nifti/NiftiHeaderCheck.h"
#include "io/nifti/NiftiReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    // gzip magic: name it .nii.gz so the reader decompresses it.
    const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    const auto file = fuzz::scratchFile(gz ? "fuzz.nii.gz" : "fuzz.nii", data, size);
    try {
        io::checkNiftiHeader(file);
        io::readNifti(file);
    } catch (const io::InputError&) {
    }
    return 0;
}
