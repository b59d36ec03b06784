// Fuzzes the DICOMDIR reader (io/dicom/DicomDir.cpp): the walk before GDCM with its record
// bound, GDCM's parse, the records and their Referenced File IDs (which must stay below the
// DICOMDIR's folder; the files they name are absent, so a well-formed one ends in InputError).
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/dicom/DicomReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::readDicomDir(fuzz::scratchFile("DICOMDIR", data, size));
    } catch (const io::InputError&) {
    }
    return 0;
}
