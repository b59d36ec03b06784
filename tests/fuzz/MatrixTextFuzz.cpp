// Fuzzes the 4x4 matrix text parser (PLUS per-frame and XML matrices, matrix files) and the
// R-peak list reader.
#include "FuzzFile.h"

#include "io/FramePhases.h"
#include "io/InputError.h"
#include "io/MatrixText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    try {
        io::parseMatrix4(fuzz::text(data, size), "fuzz.txt", "matrix");
    } catch (const io::InputError&) {
    }
    try {
        io::readRPeakTimes(fuzz::scratchFile("rpeaks.txt", data, size));
    } catch (const io::InputError&) {
    }
    return 0;
}
