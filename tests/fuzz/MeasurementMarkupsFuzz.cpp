// Fuzzes the reader of 3D Slicer line and angle markups (.mrk.json: `render`/`export --markups`,
// the viewer's measurements): whatever it accepts must be valid measurements whose values can
// be computed, and written back and read again as the same, exactly.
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
    // Written as writeMeasurementMarkups writes (without its fsync: thousands of runs a second).
    const std::string text = io::measurementMarkupsText(read);
    const auto again = fuzz::scratchFile("again.mrk.json", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    if (io::readMeasurementMarkups(again) != read) std::abort();  // the round trip changed a measurement
    return 0;
}
