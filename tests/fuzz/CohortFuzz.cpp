// Fuzzes the cohort manifest reader of `phasecast batch` (apps/batch/Cohort.cpp, CsvTable.cpp):
// JSON manifests with defaults and items, and CSV manifests (the first byte of the input picks
// which). Only InputError is an expected outcome.
#include "FuzzFile.h"

#include "batch/Cohort.h"
#include "io/InputError.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    if (size == 0) return 0;
    const bool csv = data[0] & 1;
    try {
        app::batch::readCohort(fuzz::scratchFile(csv ? "fuzz.csv" : "fuzz.json", data + 1, size - 1));
    } catch (const io::InputError&) {
    }
    return 0;
}
