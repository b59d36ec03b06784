#include "io/dicom/FanSearchBox.h"

#include "io/InputError.h"
#include "io/dicom/DicomReader.h"
#include "io/dicom/DicomUltrasoundRegions.h"

namespace phasecast::io {

fusion::PixelBox fanSearchBox(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec) || !isDicomFile(file)) return {};
    try {
        const UltrasoundCineFields fields = readUltrasoundCineFields(file);
        if (const auto r = imageRegion(fields.regions)) return r->bounds;
    } catch (const InputError&) {
        // Malformed region fields: the whole image (the cine reader says what is wrong).
    }
    return {};
}

bool detectPlaneFan(fusion::PlaneLayer& layer) {
    if (!layer.images) return false;
    fusion::FanDetectionOptions options;
    options.searchBox = fanSearchBox(layer.source);
    const auto fan = fusion::detectFan(*layer.images, options);
    if (!fan) return false;
    layer.sector = fusion::SectorMode::Fan;
    layer.fan = fan->sector;
    layer.fan.tiltDegrees = fan->tiltDegrees;
    return true;
}

}  // namespace phasecast::io
