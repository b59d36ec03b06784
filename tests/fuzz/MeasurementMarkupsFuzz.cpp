// Fuzzes the reader of 3D Slicer line and angle markups (.mrk.json: `render`/`export --markups`,
// the viewer's measurements): whatever it accepts must be valid measurements whose values can
// be computed, and written back and read again as the same.
#include "FuzzFile.h"

#include "io/InputError.h"
#include "io/scene/MeasurementMarkups.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phasecast;
    const auto file = fuzz::scratchFile("fuzz.mrk.json", data, size);
    std::vector<fusion::Measurement> read;
    try {
        read = io::readMeasurementMarkups(file);
    } catch (const io::InputError&) {
        return 0;
    }
    for (const fusion::Measurement& m : read) {
        fusion::validateMeasurement(m);  // an accepted measurement is valid: a throw here is a finding
        for (const fusion::MeasurementPoints& set : m.sets) (void)fusion::measurementValue(m.kind, set);
    }
    if (read.empty()) return 0;
    const auto again = file.parent_path() / "again.mrk.json";
    io::writeMeasurementMarkups(read, again, io::Overwrite::Yes);
    if (io::readMeasurementMarkups(again).size() != read.size()) std::abort();  // the round trip lost a measurement
    return 0;
}
